// marea/spectrum.hpp -- wave spectra in physical units: Phillips (the
// thesis's Eq. 7-10), Pierson-Moskowitz, JONSWAP (fetch-limited) and TMA
// (finite depth), with directional spreading, an optional swell, and the
// dispersion relation (deep, finite depth, optional capillary term).
//
// What it does NOT do: no random amplitudes, no FFT, no time evolution
// (that is marea/ocean.hpp). Everything here is a deterministic function of
// a SpectrumDesc.
//
// Conventions: SI units throughout (m, s, rad, m/s). Horizontal plane is
// (x, z), y is up. Wind/wave directions are the direction the wind blows
// TOWARD, measured from +x toward +z, in degrees. g = 9.81 m/s^2.
//
// Usage:
//   marea::SpectrumDesc sea{.type = marea::SpectrumType::jonswap,
//                           .wind_speed_mps = 12, .fetch_km = 100};
//   if (auto ok = marea::validate(sea); !ok) { report(ok.error()); }
//   double S = marea::directional_spectrum_k(sea, kx, kz);  // m^4
//   marea::SeaState st = marea::sea_state(sea);              // Hs, Tp, mss
//
// Thread safety: all functions are pure and thread-safe.
#pragma once

#include <string>

#include "marea/result.hpp"

namespace marea {

inline constexpr double kGravity = 9.81;               // m/s^2
inline constexpr double kWaterDensity = 1025.0;        // kg/m^3 (sea water)
inline constexpr double kSurfaceTension = 0.074;       // N/m (water-air)

enum class SpectrumType { phillips, pierson_moskowitz, jonswap, tma };
enum class Spreading { cos2s, donelan_banner, hasselmann };
const char* to_string(SpectrumType t);
const char* to_string(Spreading s);

// A narrow-band swell from a distant storm, added to the wind sea.
struct SwellDesc {
  bool enabled = false;
  double height_m = 1.0;          // significant wave height of the swell alone
  double period_s = 12.0;         // peak period
  double direction_deg = 30.0;    // direction of travel
  double spreading_s = 40.0;      // cos-2s exponent: large = narrow
};

struct SpectrumDesc {
  SpectrumType type = SpectrumType::jonswap;
  double wind_speed_mps = 10.0;   // U10, wind speed 10 m above the sea
  double wind_direction_deg = 0.0;
  double fetch_km = 100.0;        // JONSWAP/TMA: distance over which the wind blows
  double depth_m = 1000.0;        // water depth (TMA spectrum and dispersion)
  Spreading spreading = Spreading::donelan_banner;
  double spreading_s = 10.0;      // cos-2s exponent when spreading == cos2s
  double jonswap_gamma = 3.3;     // peak enhancement (Hasselmann et al. 1973)
  // Phillips only (thesis Eq. 7-10; Tessendorf 2001 Eq. 40-42):
  double phillips_amplitude = 1e-3;    // A, dimensionless scale (not physical)
  double small_wave_cutoff_m = 0.0;    // l in exp(-k^2 l^2); 0 = 1e-3 * L
  double against_wind_factor = 0.07;   // energy kept for waves against the wind (0..1)
  bool capillary = false;              // add surface tension to the dispersion
  SwellDesc swell;
};

// Ok, or "spectrum.bad_parameter" naming the field, its value and the valid
// range (NaN, negative, zero or absurd values).
Result<void> validate(const SpectrumDesc& desc);

// Dispersion relation: omega(k) = sqrt((g k + sigma/rho k^3) tanh(k d)),
// the capillary term only when `capillary`. k in rad/m, returns rad/s.
double dispersion_omega(double k, double depth_m, bool capillary = false);
// d omega / d k (group velocity), m/s.
double dispersion_group_velocity(double k, double depth_m, bool capillary = false);

// Omnidirectional frequency spectrum S(omega) in m^2 s (variance per rad/s),
// wind sea plus swell. Phillips has no frequency form and is converted from
// its wavenumber form.
double frequency_spectrum(const SpectrumDesc& desc, double omega);

// Directional spreading D(theta; omega), normalised: integral over
// theta in (-pi, pi] of D = 1. theta is relative to the wind direction.
double directional_spreading(const SpectrumDesc& desc, double omega, double theta);

// Directional wavenumber variance spectrum F(kx, kz) in m^4 such that the
// integral over the whole k-plane is the variance of the surface height, m0.
// For measured spectra: F(k) = S(omega) D(theta) (d omega/d k) / k.
double directional_spectrum_k(const SpectrumDesc& desc, double kx, double kz);

// Derived sea state, integrated numerically from the spectrum.
struct SeaState {
  double hs_m = 0;                 // significant wave height, 4 sqrt(m0)
  double peak_period_s = 0;        // Tp = 2 pi / omega_peak
  double peak_wavelength_m = 0;    // from the dispersion relation at omega_peak
  double mean_period_s = 0;        // Tm01 = m0 / m1 * 2 pi
  double mean_square_slope = 0;    // integral of k^2 F(k) over k up to k_max
  double m0_m2 = 0;                // variance of the surface height
};
// `k_max` bounds the slope integral (the resolved band of a simulation);
// 0 uses 2 pi / 0.01 m.
SeaState sea_state(const SpectrumDesc& desc, double k_max_rad_per_m = 0);

}  // namespace marea
