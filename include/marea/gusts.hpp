// marea/gusts.hpp -- wind gusts over the water ("cat's paws"): patches of
// stronger wind that drift with the mean wind, appear and fade, and locally
// roughen the surface (more short-wave slope variance: the patches read
// darker or rougher). Seeded and deterministic.
//
// What it does NOT do: no rendering (a renderer uploads fill_texture() over
// a world rectangle: marea/gl/gust_layer.hpp), no change of the resolved
// FFT waves or of the dynamic wave field (the waves longer than a few
// decimetres take minutes to answer the wind; only the short, unresolved
// roughness follows a gust within seconds), no change of wind direction
// inside a gust, no lulls below the background wind, no vertical profile.
//
// Model (docs/interaction.md, "Gusts", has the figures and citations).
//   Local wind  U(x, z, t) = U * F,  F = 1 + strength * P(x - c t d, t),
// U the background wind (wind_speed_mps, the U10 of the spectrum), d the
// unit direction the wind blows toward (compass azimuth, marea/azimuth.hpp),
// c = drift_ratio * U the speed the patches drift at. P >= 0 is a sum of
// smooth blobs ("sparse convolution noise", Lewis 1989): the blob centres
// are a Poisson process in the plane and in time (density chosen so the
// blobs cover `coverage` of the surface on average), each blob is
//   g(r) = (exp(-(r/R)^2) - e^-9) / (1 - e^-9) for r < 3R, else 0,
// R = size_m / 2 (size_m: the patch's e-folding diameter), times a life
// envelope sin^2(pi (t - t0) / T) over its lifetime T (born, peaks, dies).
// Overlapping patches add (a gust on a gust is stronger). By Campbell's
// theorem (e.g. Rice 1944) the mean and variance of P are exact:
//   <P> = lambda I1 / 2,  Var P = lambda I2 * 3/8,
// lambda the blob centres per m^2 alive at once (on average), I1 = integral
// of g, I2 = integral of g^2 over the plane, 1/2 and 3/8 the time means of
// sin^2 and sin^4 over a life. mean_factor() = 1 + strength <P>. At one
// instant P's spatial autocorrelation is the blobs' own, exp(-r^2 / (2 R^2)).
// The gusts sit on top of the background wind: no lulls below it.
//
// Why these numbers (defaults):
//   * drift: Taylor's (1938) frozen-turbulence hypothesis -- eddies are
//     carried past a point at the mean wind speed at their height; the
//     10 m wind stands for it: drift_ratio 1 (eddies reaching higher
//     travel faster, so > 1 is plausible too). Gust patterns on water
//     were observed and measured by Dorman & Mollo-Christensen (1973).
//   * strength 0.3: a gust patch peaks at 1.3 x the background wind. Over
//     the sea the 3-s gust factor against the 10-min mean is about 1.2-1.3
//     (Harper, Kepert & Ginger 2010, WMO/TD-1555, "at-sea" exposure); over
//     land 1.4-1.5 (Durst 1960). Equivalently 1 + g I_u with a peak factor
//     g ~ 3 and turbulence intensity I_u ~ 0.1 over water.
//   * size 40 m, lifetime auto: a patch lives T = size / (strength U),
//     the turnover time of an eddy of that size and velocity excess.
//   * coverage 0.3 of the surface.
// Roughening. Cox & Munk (1954) measured the clean-surface mean-square
// slope mss(U) = 0.003 + 5.12e-3 U12.5 (cox_munk_mean_square_slope,
// marea/spectrum.hpp, U12.5 from U10 by its log profile); the short waves
// that carry it grow and decay within seconds (capillary-gravity waves
// answer a gust in a few seconds), so inside a gust the unresolved
// roughness is mss(U F) instead of mss(U): a ratio mss(U F) / mss(U) and
// an excess mss(U F) - mss(U) = 5.12e-3 U12.5 (F - 1).
//
// Texture (fill_texture): n x n RGBA float32, row-major [j * n + i], row j
// along +z, column i along +x (the layout of marea/waves.hpp); texel (i, j)
// samples world (x0 + (i + 0.5) w / n, z0 + (j + 0.5) h / n) of the
// rectangle [x0, x0 + w] x [z0, z0 + h] (texel centres, as a GL texture over
// that rectangle samples them). Channels:
//   R  F         wind speed factor, >= 1
//   G  mss ratio mss(U F) / mss(U), >= 1
//   B  mss excess mss(U F) - mss(U), >= 0 (slope variance, both axes)
//   A  P         the patch field, >= 0 (F = 1 + strength P)
//
// Usage:
//   auto gusts = marea::GustField::create({.wind_speed_mps = 6, .wind_direction_deg = 90, .seed = 3}, log);
//   if (!gusts) return;
//   double f = gusts->factor(x, z, t);             // local wind = 6 * f m/s
//   std::vector<float> rgba;
//   if (!gusts->fill_texture({.origin_m = {-128, -128}, .size_m = {256, 256}, .resolution = 128}, t, rgba)) return;
//
// Errors: create() and fill_texture() return Result<> with the stable ids
// "gusts.bad_desc" and "gusts.bad_grid" (the message names the field and
// the reason) and log them through create()'s Logger; nothing throws or
// prints.
// Thread safety: a GustField is immutable after create(); every const
// member function may be called from several threads at once. Results are
// bit-identical for any thread count (no <random>: SplitMix64 hashes of
// the seed and the cell, src/sim/random.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea {

struct GustDesc {
  double wind_speed_mps = 5.0;      // U, the background wind at 10 m, [0, 75] m/s
  double wind_direction_deg = 0.0;  // toward which it blows, compass azimuth (marea/azimuth.hpp), finite
  double strength = 0.3;            // F - 1 at a lone patch's peak, [0, 3]
  double size_m = 40.0;             // e-folding diameter of a patch, [0.1, 1e5] m
  double coverage = 0.3;            // mean number of patches over a point (lambda pi R^2), [0, 10]
  double drift_ratio = 1.0;         // patch drift speed / U, [0, 3]
  double lifetime_s = 0.0;          // a patch's life T, s; 0 = size_m / (strength U) (turnover), else [0.1, 1e6]
  uint64_t seed = 1;                // same seed, same gusts
};

// A world rectangle sampled by an n x n texture (texel centres).
struct GustGrid {
  std::array<double, 2> origin_m = {0.0, 0.0};    // world (x, z) of the rectangle's corner
  std::array<double, 2> size_m = {256.0, 256.0};  // extent along +x and +z, > 0 m
  int resolution = 128;                           // n, [1, 4096]
};

struct GustSample {
  double factor = 1.0;      // F: local wind / background wind
  double wind_mps = 0.0;    // U F
  double mss_ratio = 1.0;   // mss(U F) / mss(U)
  double mss_excess = 0.0;  // mss(U F) - mss(U)
  double patch = 0.0;       // P
};

class GustField {
 public:
  // Validates desc ("gusts.bad_desc": names the field, the value and its
  // range; nothing else is created).
  static Result<GustField> create(const GustDesc& desc, const Logger& log = {});

  // The local wind speed factor F at world (x, z) m and time t s (any
  // finite t; the field is defined for negative times too).
  double factor(double x_m, double z_m, double t_s) const;
  GustSample sample(double x_m, double z_m, double t_s) const;

  // Fills `rgba` (resized to 4 n^2) with the channels documented above over
  // `grid` at time t. Cost: one hash per cell (1.5 size_m square) the
  // rectangle spans plus one exp per texel a live patch reaches.
  // "gusts.bad_grid": non-finite or empty rectangle, resolution out of
  // range, non-finite time, or a rectangle of more than 2^24 cells.
  Result<void> fill_texture(const GustGrid& grid, double t_s, std::vector<float>& rgba) const;

  const GustDesc& desc() const { return desc_; }
  // Drift velocity of the patches (x, z), m/s: drift_ratio U along the wind.
  std::array<double, 2> drift_velocity_mps() const { return {drift_x_, drift_z_}; }
  double lifetime_s() const { return life_s_; }  // T in use (auto resolved); 0 when there are no gusts
  // Campbell's theorem for this desc (see the header): the exact mean and
  // variance of P over space and time, and the mean factor 1 + strength <P>.
  double mean_patch() const;
  double patch_variance() const;
  double mean_factor() const { return 1.0 + desc_.strength * mean_patch(); }

 private:
  GustField() = default;
  double patch(double x_m, double z_m, double t_s) const;

  GustDesc desc_{};
  Logger log_{};            // create()'s, for fill_texture()'s errors
  double radius_m_ = 20.0;  // R
  double cell_m_ = 60.0;    // spatial cell side (3 R: a blob reaches only the 3x3 cells around it)
  double life_s_ = 0.0;     // T
  double per_cell_ = 0.0;   // mean blob births per cell per lifetime
  double drift_x_ = 0.0, drift_z_ = 0.0;
  bool active_ = false;  // strength > 0, coverage > 0 and U > 0
};

}  // namespace marea
