// wave_field_impl.hpp (internal) -- the state of a WaveField, shared by
// wave_field.cpp (step, refresh, queries) and wave_field_sources.cpp
// (sources, obstacles, the moving window).
//
// Buffers (n*n elements each unless said otherwise, row-major [j * n + i]):
//   state           complex eta + i w in space, m and m/s
//   spec            FFT(state), unscaled; valid only while spec_valid
//   pressure_x/z    FFT(s) of the pressure head s of the current step (s in m),
//                   built analytically: per source, separable factors along
//                   kx and kz (n each; the amplitude in z), summed per row by
//                   the rotation (pressure_count sources)
//   pending_height  volume queued for the next step, as height, m
//   rate            height rate of the current frame's sources, m/s
//   band_out[b]     the state evolved at depth band b + 1 (band 0 is state)
//   coef[b]         3 planes of (n/2 + 1) * n: D cos, D sin / omega, D omega sin
//                   (rows 0 .. n/2: row j of the spectrum uses row min(j, n - j))
//   atten           per-step factor: mask x exp(-sigma dt) of the margin
#pragma once

#include <complex>
#include <cstdint>
#include <memory>
#include <vector>

#include "marea/fft.hpp"
#include "marea/spectrum.hpp"
#include "marea/waves.hpp"
#include "marea/worker_pool.hpp"

namespace marea {

inline constexpr int kMaxWaveDepthBands = 8;
inline constexpr double kWavePi = 3.14159265358979323846;
// sigma / rho of the capillary term, m^3/s^2, as in dispersion_omega().
inline constexpr double kWaveCapillaryCoeff = kSurfaceTension / kWaterDensity;

struct detail::WaveFieldState {
  using cf = std::complex<float>;

  explicit WaveFieldState(Fft2d f) : fft(std::move(f)) {}

  Fft2d fft;
  std::unique_ptr<WorkerPool> pool;
  Logger log;
  WaveFieldDesc desc;
  int n = 0;
  double texel = 0;                     // m
  int64_t origin_ix = 0, origin_iz = 0; // window origin in whole texels
  int64_t steps = 0;
  double caller_time_s = 0;  // sum of advance() dts (less any dropped time)

  std::vector<cf> state, spec, scratch_a, scratch_b;
  std::vector<std::vector<cf>> band_out;
  std::vector<cf> pressure_x, pressure_z;
  size_t pressure_count = 0;
  std::vector<float> pending_height, rate;
  bool spec_valid = false;
  bool pending_nonzero = false, rate_nonzero = false;

  std::vector<std::vector<float>> coef;
  std::vector<float> equilibrium;  // (n/2 + 1) * n, as coef
  size_t coef_rows() const { return static_cast<size_t>(n) / 2 + 1; }
  std::vector<float> kx_table;     // wavenumber of FFT index i, rad/m (n; the same for z)
  std::vector<float> inv_k_table;  // 1 / |k| (0 at k = 0), n*n
  bool heights_current = true;     // fields.height / vertical_velocity hold the state
  std::vector<float> sponge_1d;  // margin absorption rate by texel index, 1/s
  std::vector<float> sponge_factor;  // exp(-sigma dt) of the margin, n*n
  std::vector<float> world_mask, atten, band_t;
  std::vector<uint8_t> band_lo;
  bool spatial_identity = false;

  struct Disturbance {
    WaveDisturbanceId id = 0;
    WaveDisturbance d;
  };
  std::vector<Disturbance> disturbances;
  WaveDisturbanceId next_id = 1;
  std::vector<WaveImpulse> impulses;  // queued, in the order added
  std::vector<WavePointSource> pressure_sources;
  std::vector<WaveObstacle> obstacles;

  WaveFields fields;

  // The uniform current (wave_field_current.cpp): the per-step phase
  // factor exp(-i k.U dt) = az(kz) ax(kx), separable (n each), applied by
  // the rotation kernel.
  double current_x = 0, current_z = 0;
  bool current_on = false;
  std::vector<cf> current_ax, current_az;
  void build_current_tables();

  WaveWindow window() const;
  double wavenumber(int i) const;
  void build_mode_tables();
  void build_sponge();
  void update_attenuation();
  void update_world_texels(int i0, int j0, int i1, int j1);
  void rotate_rows(size_t p_begin, size_t p_end, bool has_pressure);  // row pairs (p, n - p), every band, from spec
  void run_step();
  void refresh();
  void finite_difference_slopes();  // fields.slope_* from fields.height
  void odd_products_row(int n_side, size_t j, size_t jm, float lambda, float* rev);

  // wave_field_sources.cpp
  bool apply_due_sources(double t_step_start_s);
  bool fill_pressure(double t_s);
  void queue_rates(double dt_s);
  // Adds amp * exp(-r^2 / radius^2) around world (x, z) to `field` (texels
  // within 4 radii, clipped to the window); returns the sum of the weights.
  double splat_gaussian(std::vector<float>& field, double x_m, double z_m, double radius_m, double amp,
                        bool normalise_volume);
};

}  // namespace marea
