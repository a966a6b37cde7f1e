// marea/ocean.hpp -- the FFT ocean of the thesis (ch. 2.6, 3.1) after
// Tessendorf (2001), "Simulating Ocean Water": several cascades of random
// Gaussian wave amplitudes drawn from a measured spectrum (marea/spectrum.hpp),
// evolved in time with the dispersion relation and synthesised by inverse
// FFTs into height, choppy displacement, slopes and the Jacobian of the
// displaced surface; plus camera-independent height/normal/velocity queries
// of that displaced surface for buoyancy and gameplay.
//
// What it does NOT do: no GPU, no rendering, no meshes, no foam
// accumulation over time, no interaction with objects (the 2D fluid does
// that). Queries answer at the time of the last update(); to ask about
// another time, update() to it first.
//
// Model (docs/ocean.md has the details and the measured numbers):
//   * cascade c has a square periodic patch of side L_c metres sampled by
//     n x n texels; texel (i, j) lies at rest position (i, j) * L_c / n;
//   * it keeps only the wavenumbers |k| in its band [k_lo_c, k_hi_c); the
//     bands of consecutive cascades meet exactly, so energy is neither
//     double counted nor missing;
//   * amplitudes a(k) = (xi_r + i xi_i)/2 * sqrt(F(k) dk^2) with
//     F = directional_spectrum_k and dk = 2 pi / L_c, so Var(h) = m0 of the
//     band (the 1/2 inside the root is what the Hermitian evolution needs:
//     each bin's energy appears at k and at -k);
//   * evolution (the brief's corrected Eq. 12, Hermitian by construction):
//     h~(k,t) = a(k) e^{-i w t} + conj(a(-k)) e^{+i w t}, w = w(|k|, depth);
//     with the inverse FFT's e^{+i k.x} this makes the energy F(k) travel
//     toward +k, i.e. the direction the spectrum says (the brief writes the
//     same formula with t -> -t, whose waves run against the wind);
//   * displacement D = sum +i k/|k| h~ e^{ik.x} (the sign that sharpens the
//     crests, as the Gerstner trochoid's: Tessendorf's Eq. 29 with -lambda;
//     src/sim/cascade.cpp), slopes sum i k h~ e^{ik.x};
//     the surface point above rest position x0 is
//     P(x0) = (x0 + lambda Dx, h, z0 + lambda Dz).
//
// Usage:
//   marea::OceanDesc desc{.spectrum = {.type = marea::SpectrumType::jonswap,
//                                      .wind_speed_mps = 12, .fetch_km = 100},
//                         .resolution = 256, .seed = 7};
//   auto ocean = marea::Ocean::create(desc, log);     // Result<Ocean>
//   if (!ocean) return;
//   ocean->update(t_s);                                // all cascades at t
//   const marea::CascadeFields& f = ocean->fields(0);  // n*n floats each
//   marea::SurfaceSample s = ocean->query(x_m, z_m);   // height, normal, velocity
//
// Thread safety: an Ocean is not safe to update() from two threads; after
// update() returns, const member functions (fields, query) may be called
// from several threads at once.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "marea/log.hpp"
#include "marea/result.hpp"
#include "marea/spectrum.hpp"

namespace marea {

inline constexpr int kMaxCascades = 8;
// The finest texel a cascade may have (patch / resolution), m.
inline constexpr double kMinTexelSize_m = 1e-4;

// Default patch sizes: 1000 m divided by successive powers of e^(5/3)
// (about 5.29), a transcendental ratio, so no two cascades ever tile with a
// common short period: 1000, 188.9, 35.7, 6.74, 1.27, 0.24, 0.045, 0.0085 m.
std::array<double, kMaxCascades> default_patch_sizes_m();

struct OceanDesc {
  SpectrumDesc spectrum = {};  // the sea (wind, fetch, depth, spreading, swell)
  int resolution = 256;        // n, texels per cascade side: power of two, 16..2048
  int cascade_count = 4;       // 1..kMaxCascades
  // Patch side of each cascade in metres, largest first, strictly
  // decreasing. Empty = default_patch_sizes_m() (the first cascade_count).
  std::vector<double> patch_sizes_m = {};
  double choppiness = 1.0;  // lambda of x + lambda D; 0 = no horizontal motion, >= 0
  uint64_t seed = 1;        // random amplitudes; same seed -> same sea
  unsigned threads = 1;     // worker threads for the update (counting the caller); 0 = all cores
  bool velocity = true;     // also synthesise dP/dt (2 more FFTs) for velocity queries
};

// Ok, or "ocean.bad_parameter" naming the field, its value and the valid
// range; spectrum problems are reported as "spectrum.bad_parameter".
// @thread_safety any thread.
Result<void> validate(const OceanDesc& desc);

// The band of wavenumbers one cascade keeps.
struct CascadeBand {
  double patch_size_m = 0;     // L
  double dk_rad_per_m = 0;     // bin spacing 2 pi / L
  double k_min_rad_per_m = 0;  // kept: k_min <= |k| < k_max (and k != 0)
  double k_max_rad_per_m = 0;
  int bins = 0;  // number of bins inside the band
};

// The bands of `desc` (without building an Ocean). Boundary between
// cascades c and c+1: k = k_nyq_c^(3/4) dk_{c+1}^(1/4), three quarters of the
// way in log k from c+1's bin spacing 2 pi / L_{c+1} to c's Nyquist
// wavenumber pi n / L_c (the spectral peak stays in the finely sampled large
// patch); the last band ends at its own Nyquist wavenumber (the circle
// inscribed in the square of bins). Requires validate(desc) to succeed.
std::vector<CascadeBand> cascade_bands(const OceanDesc& desc);

// The synthesised fields of one cascade at the time of the last update.
// Each vector holds n*n floats, row-major, texel (i, j) at [j * n + i],
// rest position (i, j) * L / n, periodic. Lengths in metres; lambda applied.
struct CascadeFields {
  std::vector<float> height;          // h
  std::vector<float> displacement_x;  // lambda Dx, horizontal offset of the surface point
  std::vector<float> displacement_z;  // lambda Dz
  std::vector<float> slope_x;         // dh/dx0 (rest coordinates)
  std::vector<float> slope_z;         // dh/dz0
  std::vector<float> ddx_dx;          // lambda dDx/dx0
  std::vector<float> ddz_dz;          // lambda dDz/dz0
  std::vector<float> ddx_dz;          // lambda dDx/dz0 (= lambda dDz/dx0)
  std::vector<float> jacobian;        // (1 + ddx_dx)(1 + ddz_dz) - ddx_dz^2; < 0 where crests fold
  // Only with OceanDesc::velocity, else empty: dP/dt of the surface point, m/s.
  std::vector<float> velocity_x;
  std::vector<float> velocity_y;
  std::vector<float> velocity_z;
};

// One answer of a surface query.
struct SurfaceSample {
  double height_m = 0;                    // surface elevation above world (x, z)
  std::array<double, 3> normal{0, 1, 0};  // unit normal of the displaced surface, y up
  std::array<double, 3> velocity_mps{};   // velocity of the water particle at the surface (dP/dt)
  double height_rate_mps = 0;             // d height / dt at the fixed world (x, z)
  double rest_x_m = 0, rest_z_m = 0;      // x0: the rest position displaced onto (x, z)
  double residual_m = 0;                  // |x0 + lambda D(x0) - x| left by the inversion
  int iterations = 0;                     // Newton steps taken
  double jacobian = 1;                    // of the summed displacement at x0
};

struct QueryPoint {
  double x_m = 0, z_m = 0;
};

// How much of the surface a query sums, and how exactly it inverts the
// choppy displacement. Fewer cascades are cheaper and smoother: cascade c
// carries the waves of band(c), longest first, so max_cascades = 1 gives the
// long swell a large hull feels and leaves out the short chop.
struct QueryOptions {
  int max_cascades = kMaxCascades;  // sum cascades 0 .. min(this, cascade_count) - 1; >= 1
  double tolerance_m = 1e-6;        // Newton tolerance on |x0 + lambda D(x0) - x|, [1e-9, 1] m
};

// The height-only query's defaults: 0.1 mm of horizontal error moves the
// height by at most 0.1 mm times the slope, far below what the fields resolve.
inline constexpr QueryOptions kHeightQueryDefaults{.max_cascades = kMaxCascades, .tolerance_m = 1e-4};

struct CascadeSpectrumData;  // marea/ocean_export.hpp
class WaterSurface;          // marea/water_surface.hpp

namespace detail {
struct OceanState;  // src/sim/ocean_impl.hpp
}  // namespace detail

class Ocean {
 public:
  // Validates `desc`, draws the amplitudes and synthesises t = 0.
  // @errors "ocean.bad_parameter", "spectrum.bad_parameter", "fft.bad_size".
  // @thread_safety any thread; the Ocean it returns is the caller's.
  static Result<Ocean> create(const OceanDesc& desc, const Logger& log = {});
  Ocean(Ocean&&) noexcept;
  Ocean& operator=(Ocean&&) noexcept;
  ~Ocean();

  const OceanDesc& desc() const;  // with patch_sizes_m filled in
  int resolution() const;
  int cascade_count() const;
  const CascadeBand& band(int cascade) const;

  // Synthesises every cascade at time t (s, double precision; phases are
  // reduced modulo 2 pi in double, so t = 1e6 s is as exact as t = 1 s).
  // Deterministic: the same desc gives bit-identical fields for any number
  // of threads. @errors a non-finite time logs "ocean.bad_time" and keeps
  // the previous fields. @thread_safety not concurrent with any other call.
  void update(double time_s);
  double time_s() const;

  const CascadeFields& fields(int cascade) const;

  // The displaced surface above world (x, z) at time_s(): inverts
  // x0 + lambda D(x0) = x by Newton's method on the summed cascades
  // (Catmull-Rom bicubic sampling of the periodic fields), then samples
  // height, normal and velocity at x0. Accuracy and cost: docs/ocean.md
  // (about 4-6 us a query with 4 cascades on one core).
  // Without OceanDesc::velocity, velocity_mps and height_rate_mps are NaN
  // (and "ocean.no_velocity" is logged once): never a silent 0.
  // Bad options (max_cascades < 1, tolerance outside its range) are clamped.
  // @thread_safety concurrent calls are fine (const).
  SurfaceSample query(double x_m, double z_m, const QueryOptions& options = {}) const;
  // Batch form, on the Ocean's worker threads.
  // @errors "ocean.bad_span" when out.size() != points.size() (nothing written).
  // @thread_safety not concurrent with update().
  Result<void> query(std::span<const QueryPoint> points, std::span<SurfaceSample> out,
                     const QueryOptions& options = {}) const;

  // Height only, for buoyancy probes: the same inversion as query() with a
  // looser default tolerance (kHeightQueryDefaults) and a chord Newton step
  // that samples only the displacement after the first iteration; agrees
  // with query().height_m to about 1e-4 m times the slope. Several times
  // cheaper than query() (bench/query_bench: ratio there).
  // @thread_safety concurrent calls are fine (const).
  double query_height(double x_m, double z_m, const QueryOptions& options = kHeightQueryDefaults) const;
  // @errors "ocean.bad_span" when heights_m.size() != points.size().
  Result<void> query_heights(std::span<const QueryPoint> points, std::span<double> heights_m,
                             const QueryOptions& options = kHeightQueryDefaults) const;

  // Reads the cascades' creation-time amplitudes (no recomputation).
  friend CascadeSpectrumData cascade_spectrum(const Ocean& ocean, int cascade);
  // Samples the cascades beside the dynamic waves (marea/water_surface.hpp).
  friend class WaterSurface;

 private:
  explicit Ocean(std::unique_ptr<detail::OceanState> impl);
  std::unique_ptr<detail::OceanState> impl_;
};

}  // namespace marea
