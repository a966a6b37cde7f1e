// Sea-state and time-of-day presets of the ocean scene (see
// marea/ocean_presets.hpp for the sources of the numbers).
#include "marea/ocean_presets.hpp"

#include <algorithm>
#include <cmath>

namespace marea {
namespace {

// Calm: Beaufort 1 (light air, 0.3-1.5 m/s) over a low, long swell: the open
// sea is almost never a mirror. Beaufort 4/6/8: fetches chosen so that the
// JONSWAP Hs of marea::sea_state() lands on the WMO table's "probable" wave
// height of the force (1, 3 and 5.5 m; maxima 1.5, 4 and 7.5 m): 40 km
// (Hs 0.90 m), 130 km (3.0 m) and 200 km (5.6 m).
// Choppiness grows with the steepness of the sea, kept <= 1.2 so crests
// fold (foam) without the surface turning inside out everywhere.
const std::array<SeaPreset, 4> kSeaPresets = {{
    {.id = SeaPresetId::calm,
     .name = "calm",
     .description = "Beaufort 1, light air 0.9 m/s over a 0.6 m, 11 s swell",
     .beaufort = 1,
     .wind_speed_mps = 0.9,
     .wind_direction_deg = 110,
     .fetch_km = 20,
     .choppiness = 0.8,
     .swell =
         {.enabled = true, .height_m = 0.6, .period_s = 11, .direction_deg = 125, .spreading_s = 60, .peak_gamma = 7}},
    {.id = SeaPresetId::beaufort4,
     .name = "beaufort4",
     .description = "Beaufort 4, moderate breeze 6.7 m/s, 40 km fetch: small waves, a few whitecaps",
     .beaufort = 4,
     .wind_speed_mps = 6.7,
     .wind_direction_deg = 110,
     .fetch_km = 40,
     .choppiness = 1.0,
     .swell = {}},
    {.id = SeaPresetId::beaufort6,
     .name = "beaufort6",
     .description = "Beaufort 6, strong breeze 12.3 m/s, 130 km fetch: large waves, white crests everywhere",
     .beaufort = 6,
     .wind_speed_mps = 12.3,
     .wind_direction_deg = 110,
     .fetch_km = 130,
     .choppiness = 1.1,
     .swell = {}},
    {.id = SeaPresetId::beaufort8,
     .name = "beaufort8",
     .description = "Beaufort 8, gale 19.0 m/s, 200 km fetch: high waves, streaks of foam",
     .beaufort = 8,
     .wind_speed_mps = 19.0,
     .wind_direction_deg = 110,
     .fetch_km = 200,
     .choppiness = 1.2,
     .swell = {}},
}};

// Still: Beaufort 0 (calm, U10 < 0.3 m/s: "sea like a mirror", WMO No. 8)
// taken to its limit, no wind and no swell: the spectrum is zero, the
// surface the plane y = 0 -- for optics checks, not a sea one meets.
const SeaPreset kStillSea = {.id = SeaPresetId::still,
                             .name = "still",
                             .description = "no wind, no swell: a mirror-flat sea for optics checks",
                             .beaufort = 0,
                             .wind_speed_mps = 0.0,
                             .wind_direction_deg = 110,
                             .fetch_km = 20,
                             .choppiness = 0.0,
                             .swell = {}};

// Sunrise in the east, sunset in the west, both low: the long air mass
// reddens and dims the sun (Preetham's T = 5 would all but extinguish it at
// 3 deg: 0.35 klux), so clear air and a brighter exposure. Overcast: a grey, diffuse sky
// with the sun behind the cloud deck.
const std::array<TimeOfDayPreset, 4> kTimeOfDayPresets = {{
    {.id = TimeOfDayId::sunrise,
     .name = "sunrise",
     .description = "sun 5 deg above the eastern horizon, clear morning air",
     .sun_elevation_deg = 5,
     .sun_azimuth_deg = 90,
     .turbidity = 2.5,
     .exposure = 1.6,
     .overcast = 0},
    {.id = TimeOfDayId::noon,
     .name = "noon",
     .description = "sun 62 deg high in the south, clear air",
     .sun_elevation_deg = 62,
     .sun_azimuth_deg = 180,
     .turbidity = 2.5,
     .exposure = 0.7,
     .overcast = 0},
    {.id = TimeOfDayId::sunset,
     .name = "sunset",
     .description = "sun 3 deg above the western horizon, clear evening air",
     .sun_elevation_deg = 3,
     .sun_azimuth_deg = 270,
     .turbidity = 2.6,
     .exposure = 1.8,
     .overcast = 0},
    {.id = TimeOfDayId::overcast,
     .name = "overcast",
     .description = "a closed cloud deck, the sun (40 deg high) hidden, diffuse grey light",
     .sun_elevation_deg = 40,
     .sun_azimuth_deg = 200,
     .turbidity = 6,
     .exposure = 1.4,
     .overcast = 1},
}};

}  // namespace

OceanDesc SeaPreset::ocean_desc(int resolution, int cascade_count, uint64_t seed) const {
  OceanDesc d;
  d.spectrum.type = spectrum;
  d.spectrum.capillary = spectrum == SpectrumType::elfouhaily;  // its short waves are gravity-capillary
  d.spectrum.wind_speed_mps = wind_speed_mps;
  d.spectrum.wind_direction_deg = wind_direction_deg;
  d.spectrum.fetch_km = fetch_km;
  d.spectrum.depth_m = 1000.0;
  d.spectrum.spreading = Spreading::donelan_banner;
  d.spectrum.swell = swell;
  d.resolution = resolution;
  d.cascade_count = cascade_count;
  d.choppiness = choppiness;
  d.seed = seed;
  d.velocity = false;
  return d;
}

FoamDesc SeaPreset::foam_desc() const {
  FoamDesc f;
  if (foam_jacobian_threshold) f.jacobian_threshold = *foam_jacobian_threshold;
  if (foam_decay_s) f.decay_s = *foam_decay_s;
  return f;
}

SeaPreset sea_preset_for_wind(double u10_mps) {
  const double u = std::clamp(std::isfinite(u10_mps) ? u10_mps : 0.1, 0.1, 40.0);
  const SeaPreset& b4 = kSeaPresets[1];
  const SeaPreset& b6 = kSeaPresets[2];
  const SeaPreset& b8 = kSeaPresets[3];
  // Piecewise linear in U10 through the three presets, constant outside.
  auto lerp = [u](const SeaPreset& a, const SeaPreset& b, double SeaPreset::*field) {
    const double w = std::clamp((u - a.wind_speed_mps) / (b.wind_speed_mps - a.wind_speed_mps), 0.0, 1.0);
    return a.*field + (b.*field - a.*field) * w;
  };
  SeaPreset p = b6;
  p.description = "a wind sea interpolated between the Beaufort presets";
  p.wind_speed_mps = u;
  const bool low = u < b6.wind_speed_mps;
  p.fetch_km = low ? lerp(b4, b6, &SeaPreset::fetch_km) : lerp(b6, b8, &SeaPreset::fetch_km);
  p.choppiness = low ? lerp(b4, b6, &SeaPreset::choppiness) : lerp(b6, b8, &SeaPreset::choppiness);
  p.swell = {};
  return p;
}

std::span<const SeaPreset> sea_presets() { return kSeaPresets; }
std::span<const TimeOfDayPreset> time_of_day_presets() { return kTimeOfDayPresets; }
const SeaPreset& sea_preset(SeaPresetId id) {
  return id == SeaPresetId::still ? kStillSea : kSeaPresets[static_cast<size_t>(id)];
}
const TimeOfDayPreset& time_of_day_preset(TimeOfDayId id) { return kTimeOfDayPresets[static_cast<size_t>(id)]; }

std::optional<SeaPreset> find_sea_preset(std::string_view name) {
  if (name == kStillSea.name) return kStillSea;
  for (const SeaPreset& p : kSeaPresets) {
    if (name == p.name) return p;
    if (p.beaufort < 4) continue;  // "calm" only by its name
    // Short forms "6" and "b6".
    const std::string_view digits = !name.empty() && name.front() == 'b' ? name.substr(1) : name;
    const char force[2] = {static_cast<char>('0' + p.beaufort), '\0'};
    if (digits == std::string_view(force, 1)) return p;
  }
  return std::nullopt;
}

std::optional<TimeOfDayPreset> find_time_of_day(std::string_view name) {
  for (const TimeOfDayPreset& p : kTimeOfDayPresets)
    if (name == p.name) return p;
  return std::nullopt;
}

double whitecap_fraction_monahan(double u10_mps) {
  if (!(u10_mps > 0)) return 0.0;
  return std::min(1.0, 3.84e-6 * std::pow(u10_mps, 3.41));
}

}  // namespace marea
