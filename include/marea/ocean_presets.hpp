// marea/ocean_presets.hpp -- named sea states (calm, Beaufort 4, 6, 8) and
// times of day (sunrise, noon, sunset, overcast) for the ocean scene, in
// physical units, GL-free.
//
// What it is for: the viewer's and `marea render --scene ocean`'s preset
// menus, and tests that need "a Beaufort 6 sea" without re-deriving it. A
// sea preset fills a marea::OceanDesc (spectrum, choppiness) and carries the
// foam parameters the GPU simulation takes; a time-of-day preset gives the
// sun, the air (Preetham turbidity), an exposure that keeps the image in
// the tone curve, and how overcast the sky is.
//
// What it does NOT do: no GL, no rendering, no camera. It does not change a
// preset at run time; copy the struct and edit the copy.
//
// Sources: wind speeds are the midpoints of the WMO Beaufort classes (WMO
// No. 8, table 5.1, U10 in m/s): force 1 0.3-1.5, 4 5.5-7.9, 6 10.8-13.8,
// 8 17.2-20.7. Expected whitecap coverage after Monahan & O'Muircheartaigh
// (1980), W = 3.84e-6 U10^3.41 (see whitecap_fraction_monahan()).
//
// Usage:
//   const marea::SeaPreset& sea = marea::sea_preset(marea::SeaPresetId::beaufort6);
//   marea::OceanDesc desc = sea.ocean_desc(256, 4, /*seed=*/7);
//   const marea::TimeOfDayPreset& tod = *marea::find_time_of_day("sunset");
//
// Thread safety: the tables are immutable; every function is thread-safe.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

#include "marea/foam.hpp"
#include "marea/ocean.hpp"

namespace marea {

// `still` is not a sea state of the Beaufort table (sea_presets() lists
// those): no wind and no swell, a mirror-flat sea for optics checks (Snell's
// window from below, reflections); sea_preset() and find_sea_preset("still") give it.
enum class SeaPresetId { calm, beaufort4, beaufort6, beaufort8, still };
enum class TimeOfDayId { sunrise, noon, sunset, overcast };

struct SeaPreset {
  SeaPresetId id = SeaPresetId::calm;
  const char* name = "";          // "calm", "beaufort4", ... (the CLI's --preset)
  const char* description = "";   // one line for menus
  int beaufort = 0;               // Beaufort force the wind speed is the midpoint of
  double wind_speed_mps = 0;      // U10
  double wind_direction_deg = 90;  // blows toward, compass azimuth (marea/azimuth.hpp: 90 = +x)
  double fetch_km = 0;            // JONSWAP fetch
  double choppiness = 1;          // lambda of x + lambda D
  SwellDesc swell{};              // a distant swell (the calm sea is not a mirror)
  // Foam: the presets set none of these; the rule is one for every sea
  // (marea/foam.hpp: kWhitecapJacobianThreshold, kWhitecapDecaySaltS).
  // A user may override either on a copy; foam_desc() applies them.
  std::optional<double> foam_jacobian_threshold = {};  // J_sum below which crests make foam
  std::optional<double> foam_decay_s = {};             // e-folding time of foam left alone, s
  // The wind sea's spectrum: JONSWAP (the fetches above were chosen for it)
  // or Elfouhaily (long and short waves; its Hs at these fetches is lower,
  // docs/spectra.md "Elfouhaily"). Elfouhaily turns the capillary dispersion on.
  SpectrumType spectrum = SpectrumType::jonswap;

  // The OceanDesc of this sea: `spectrum` with Donelan-Banner spreading (not
  // used by Elfouhaily, which has its own) in deep water, the
  // wind/fetch/choppiness/swell above and the given grid.
  OceanDesc ocean_desc(int resolution = 256, int cascade_count = 4, uint64_t seed = 7) const;
  // The foam rule of marea/foam.hpp (FoamDesc's defaults) with this
  // preset's overrides, if a user set any.
  FoamDesc foam_desc() const;
};

struct TimeOfDayPreset {
  TimeOfDayId id = TimeOfDayId::noon;
  const char* name = "";  // "sunrise", "noon", "sunset", "overcast"
  const char* description = "";
  double sun_elevation_deg = 45;  // above the horizon
  double sun_azimuth_deg = 180;   // clockwise from north (-Z) seen from above; 90 = east (+X)
  double turbidity = 3;           // Preetham, 1.7..10
  double exposure = 1;            // multiplier of the renderer's base exposure
  // 0 = clear Preetham sky; 1 = fully overcast: the sky becomes the CIE
  // standard overcast sky (Moon & Spencer 1942, L(theta) = Lz (1 + 2 cos
  // theta) / 3) carrying the daylight, and the sun disc and glitter vanish.
  double overcast = 0;
};

std::span<const SeaPreset> sea_presets();                // calm, beaufort4, beaufort6, beaufort8 (not still)
std::span<const TimeOfDayPreset> time_of_day_presets();  // sunrise, noon, sunset, overcast
const SeaPreset& sea_preset(SeaPresetId id);
const TimeOfDayPreset& time_of_day_preset(TimeOfDayId id);
// By name (exact, lower case; "b6" and "6" are accepted for "beaufort6";
// "still" gives the still sea).
// nullopt for an unknown name.
std::optional<SeaPreset> find_sea_preset(std::string_view name);
std::optional<TimeOfDayPreset> find_time_of_day(std::string_view name);

// Whitecap coverage fraction W(U10) = 3.84e-6 U10^3.41 (Monahan &
// O'Muircheartaigh 1980), 0 for U10 <= 0, capped at 1.
double whitecap_fraction_monahan(double u10_mps);

// A wind sea at any U10: the Beaufort 4/6/8 presets' fetch and choppiness
// interpolated linearly in wind speed between their winds (6.7, 12.3 and
// 19 m/s) and held at the end values outside; no swell; the other fields
// are beaufort6's. For measurements against wind-speed laws (whitecap
// coverage) at winds that are not a preset's. u10 is clamped to [0.1, 40].
SeaPreset sea_preset_for_wind(double u10_mps);

}  // namespace marea
