// Surface queries: the point found above (x, z) is the displaced surface's
// (brute force over a dense displaced grid), the normal matches finite
// differences of the queried heights, the velocity matches finite
// differences in time, and the batch API agrees with single queries.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "marea/ocean.hpp"
#include "sim/cascade.hpp"
#include "sim/random.hpp"

namespace {

using marea::Ocean;
using marea::OceanDesc;

OceanDesc choppy_desc(int cascades) {
  OceanDesc d{.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 100},
              .resolution = 64,
              .cascade_count = cascades,
              .choppiness = 1.0,
              .seed = 21};
  if (cascades == 1) d.patch_sizes_m = {120.0};
  if (cascades == 2) d.patch_sizes_m = {200.0, 37.8};
  return d;
}

// The test's own evaluation of the surface definition: P(x0) =
// (x0 + sum Dx, sum h, z0 + sum Dz), every field Catmull-Rom interpolated
// on its periodic texel grid (written independently of src/sim/query.cpp).
struct Point {
  double x, y, z;
};
double cubic(double p0, double p1, double p2, double p3, double t) {
  return p1 + 0.5 * t * (p2 - p0 + t * (2 * p0 - 5 * p1 + 4 * p2 - p3 + t * (3 * (p1 - p2) + p3 - p0)));
}
double sample(const std::vector<float>& f, int n, double u, double v) {
  const double fu = std::floor(u), fv = std::floor(v);
  auto at = [&](long long i, long long j) {
    i = ((i % n) + n) % n;
    j = ((j % n) + n) % n;
    return static_cast<double>(f[static_cast<size_t>(j * n + i)]);
  };
  const auto i0 = static_cast<long long>(fu), j0 = static_cast<long long>(fv);
  double rows[4];
  for (int b = 0; b < 4; ++b)
    rows[b] = cubic(at(i0 - 1, j0 - 1 + b), at(i0, j0 - 1 + b), at(i0 + 1, j0 - 1 + b), at(i0 + 2, j0 - 1 + b), u - fu);
  return cubic(rows[0], rows[1], rows[2], rows[3], v - fv);
}
Point surface_point(const Ocean& o, double x0, double z0) {
  Point p{x0, 0, z0};
  for (int c = 0; c < o.cascade_count(); ++c) {
    const auto& f = o.fields(c);
    const int n = o.resolution();
    const double s = n / o.band(c).patch_size_m;
    p.x += sample(f.displacement_x, n, x0 * s, z0 * s);
    p.y += sample(f.height, n, x0 * s, z0 * s);
    p.z += sample(f.displacement_z, n, x0 * s, z0 * s);
  }
  return p;
}

TEST(OceanQuery, AtDisplacedTexelsReturnsTheTexelHeight) {
  // One cascade: the displaced grid vertex of texel (i, j) is exactly a
  // surface point, so querying there must give its height and rest position.
  auto ocean = Ocean::create(choppy_desc(1));
  ASSERT_TRUE(ocean.ok());
  ocean->update(4.0);
  const auto& f = ocean->fields(0);
  const int n = ocean->resolution();
  const double texel = 120.0 / n;
  int checked = 0;
  double worst = 0;
  for (int j = 0; j < n; j += 5) {
    for (int i = 0; i < n; i += 3) {
      const size_t idx = static_cast<size_t>(j * n + i);
      if (f.jacobian[idx] < 0.3f) continue;  // near folds the inverse is not unique
      const double x0 = i * texel, z0 = j * texel;
      const auto s = ocean->query(x0 + static_cast<double>(f.displacement_x[idx]),
                                  z0 + static_cast<double>(f.displacement_z[idx]));
      EXPECT_LT(s.residual_m, 1e-5);
      EXPECT_NEAR(s.rest_x_m, x0, 1e-3) << i << "," << j;
      EXPECT_NEAR(s.rest_z_m, z0, 1e-3) << i << "," << j;
      const double err = std::abs(s.height_m - static_cast<double>(f.height[idx]));
      worst = std::max(worst, err);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_LT(worst, 1e-4) << "max height error at displaced texels (m)";
}

TEST(OceanQuery, AgreesWithBruteForceOverTheDenseDisplacedGrid) {
  // Two cascades (200 m and 37.8 m, 64^2: texels 3.1 m and 0.59 m), lambda = 1.
  // Brute force: displace a dense rest grid (spacing 0.04 m over 16 m x 16 m)
  // and take the displaced point nearest to each query point. Tolerance:
  // 1 cm in height, 0.1 m in rest position (a few dense-grid spacings).
  auto ocean = Ocean::create(choppy_desc(2));
  ASSERT_TRUE(ocean.ok());
  ocean->update(7.5);
  const double x_begin = 50.0, z_begin = 30.0, span = 16.0, h = 0.04;
  const int m = static_cast<int>(span / h);
  std::vector<Point> grid(static_cast<size_t>(m * m));
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i)
      grid[static_cast<size_t>(j * m + i)] = surface_point(*ocean, x_begin + i * h, z_begin + j * h);
  double worst_h = 0, worst_rest = 0;
  int checked = 0;
  for (int q = 0; q < 40; ++q) {
    // Query points well inside the window (the displacement is < 2 m here).
    const double x = x_begin + 4.0 + 8.0 * ((q * 7) % 40) / 40.0;
    const double z = z_begin + 4.0 + 8.0 * ((q * 13) % 40) / 40.0;
    const auto s = ocean->query(x, z);
    if (s.jacobian < 0.3) continue;
    size_t best = 0;
    double best_d = 1e30;
    for (size_t k = 0; k < grid.size(); ++k) {
      const double d = std::hypot(grid[k].x - x, grid[k].z - z);
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    ASSERT_LT(best_d, 2 * h) << "the window must cover the displaced point";
    const double rx = x_begin + static_cast<double>(best % static_cast<size_t>(m)) * h;
    const double rz = z_begin + static_cast<double>(best / static_cast<size_t>(m)) * h;
    worst_h = std::max(worst_h, std::abs(s.height_m - grid[best].y));
    worst_rest = std::max(worst_rest, std::hypot(s.rest_x_m - rx, s.rest_z_m - rz));
    ++checked;
  }
  EXPECT_GT(checked, 30);
  RecordProperty("max_height_error_m", std::to_string(worst_h));
  EXPECT_LT(worst_h, 0.01);
  EXPECT_LT(worst_rest, 0.1);
}

TEST(OceanQuery, NormalMatchesFiniteDifferencesOfTheQueriedHeight) {
  auto ocean = Ocean::create(choppy_desc(2));
  ASSERT_TRUE(ocean.ok());
  ocean->update(3.0);
  const double eps = 0.005;  // m, well below the 0.59 m finest texel
  double worst_deg = 0, sum_deg = 0;
  int checked = 0;
  for (int q = 0; q < 60; ++q) {
    const double x = 3.7 * q, z = 11.0 + 2.3 * q;
    const auto s = ocean->query(x, z);
    if (s.jacobian < 0.3) continue;
    const double dydx = (ocean->query(x + eps, z).height_m - ocean->query(x - eps, z).height_m) / (2 * eps);
    const double dydz = (ocean->query(x, z + eps).height_m - ocean->query(x, z - eps).height_m) / (2 * eps);
    const double len = std::sqrt(dydx * dydx + 1 + dydz * dydz);
    const double dot = (-dydx * s.normal[0] + s.normal[1] - dydz * s.normal[2]) / len;
    const double deg = std::acos(std::min(1.0, dot)) * 180.0 / std::numbers::pi;
    worst_deg = std::max(worst_deg, deg);
    sum_deg += deg;
    ++checked;
    EXPECT_NEAR(std::hypot(std::hypot(s.normal[0], s.normal[1]), s.normal[2]), 1.0, 1e-9);
  }
  ASSERT_GT(checked, 40);
  RecordProperty("normal_max_error_deg", std::to_string(worst_deg));
  RecordProperty("normal_mean_error_deg", std::to_string(sum_deg / checked));
  // The analytic normal comes from the interpolated slope fields (what a
  // renderer shades with), the finite difference from the interpolated
  // heights and displacements: the two differ by the interpolation error of
  // the shortest resolved waves (2 to 3 texels per wavelength at the top of
  // each band). Measured at this setup: mean 1.7 deg, max 4.4 deg.
  EXPECT_LT(worst_deg, 6.0);
  EXPECT_LT(sum_deg / checked, 2.5);
}

TEST(OceanQuery, VelocityMatchesFiniteDifferencesInTime) {
  auto ocean = Ocean::create(choppy_desc(2));
  ASSERT_TRUE(ocean.ok());
  const double t = 12.0, dt = 0.002;
  std::vector<marea::SurfaceSample> now;
  std::vector<std::array<double, 2>> where;
  ocean->update(t);
  for (int q = 0; q < 30; ++q) {
    where.push_back({5.1 * q, 40.0 - 1.7 * q});
    now.push_back(ocean->query(where.back()[0], where.back()[1]));
  }
  // Particle velocity: the surface point of the same rest position x0.
  std::vector<Point> before, after;
  std::vector<double> h_before, h_after;
  ocean->update(t - dt);
  for (int q = 0; q < 30; ++q) {
    before.push_back(surface_point(*ocean, now[static_cast<size_t>(q)].rest_x_m, now[static_cast<size_t>(q)].rest_z_m));
    h_before.push_back(ocean->query(where[static_cast<size_t>(q)][0], where[static_cast<size_t>(q)][1]).height_m);
  }
  ocean->update(t + dt);
  for (int q = 0; q < 30; ++q) {
    after.push_back(surface_point(*ocean, now[static_cast<size_t>(q)].rest_x_m, now[static_cast<size_t>(q)].rest_z_m));
    h_after.push_back(ocean->query(where[static_cast<size_t>(q)][0], where[static_cast<size_t>(q)][1]).height_m);
  }
  double worst = 0, worst_rate = 0, speed = 0;
  for (size_t q = 0; q < 30; ++q) {
    const auto& s = now[q];
    const double vx = (after[q].x - before[q].x) / (2 * dt), vy = (after[q].y - before[q].y) / (2 * dt),
                 vz = (after[q].z - before[q].z) / (2 * dt);
    worst =
        std::max(worst, std::hypot(std::hypot(vx - s.velocity_mps[0], vy - s.velocity_mps[1]), vz - s.velocity_mps[2]));
    speed = std::max(speed, std::hypot(vx, vy, vz));
    if (s.jacobian > 0.3) {
      const double rate = (h_after[q] - h_before[q]) / (2 * dt);
      worst_rate = std::max(worst_rate, std::abs(rate - s.height_rate_mps));
    }
  }
  EXPECT_GT(speed, 0.3) << "a 12 m/s sea moves";
  RecordProperty("velocity_max_error_mps", std::to_string(worst));
  RecordProperty("height_rate_max_error_mps", std::to_string(worst_rate));
  EXPECT_LT(worst, 5e-3) << "particle velocity vs finite difference (m/s)";
  // height_rate uses the analytic normal, hence the same interpolation
  // mismatch as the normal test (measured 0.053 m/s at ~1 m/s speeds).
  EXPECT_LT(worst_rate, 0.08) << "d height/dt at fixed (x, z) vs finite difference (m/s)";
}

TEST(OceanQuery, InterpolationErrorAgainstTheExactFourierSum) {
  // lambda = 0, one cascade: the exact surface is the Fourier sum
  // h(x) = sum_k h~(k) e^{ik.x} (and slopes sum i k h~ e^{ik.x}), evaluated
  // here directly from the cascade's spectrum at off-grid points. It measures
  // what Catmull-Rom interpolation of the texels costs, and whether the
  // normal from the slope fields or the finite difference of heights is
  // closer to the truth.
  const int n = 64;
  const double L = 120.0;
  OceanDesc d = choppy_desc(1);
  d.choppiness = 0;
  auto ocean = Ocean::create(d);
  ASSERT_TRUE(ocean.ok());
  const double t = 4.0;
  ocean->update(t);
  const auto band = ocean->band(0);
  marea::detail::CascadeSetup setup{.spectrum = d.spectrum,
                                    .n = n,
                                    .patch_m = L,
                                    .k_lo = band.k_min_rad_per_m,
                                    .k_hi = band.k_max_rad_per_m,
                                    .lambda = 0,
                                    .key = marea::detail::stream_key(d.seed, 0),
                                    .velocity = false};
  auto cascade = marea::detail::Cascade::create(setup, {});
  ASSERT_TRUE(cascade.ok());
  std::vector<std::complex<float>> spec(static_cast<size_t>(n * n));
  cascade->height_spectrum(t, spec.data());
  const double dk = 2.0 * std::numbers::pi / L;
  double h_err = 0, h_rms = 0, n_err_query = 0, n_err_fd = 0;
  const int points = 40;
  for (int q = 0; q < points; ++q) {
    const double x = 1.37 + 2.93 * q, z = 0.71 + 1.61 * q;
    double h = 0, sx = 0, sz = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::complex<double> a(spec[static_cast<size_t>(j * n + i)]);
        if (a == 0.0) continue;
        const double kx = dk * (i < n / 2 ? i : i - n), kz = dk * (j < n / 2 ? j : j - n);
        const std::complex<double> term = a * std::polar(1.0, kx * x + kz * z);
        h += term.real();
        sx += (std::complex<double>(0, kx) * term).real();
        sz += (std::complex<double>(0, kz) * term).real();
      }
    const auto s = ocean->query(x, z);
    h_err = std::max(h_err, std::abs(s.height_m - h));
    h_rms += h * h;
    const double len = std::sqrt(sx * sx + 1 + sz * sz);
    const std::array<double, 3> exact{-sx / len, 1 / len, -sz / len};
    auto angle = [&](const std::array<double, 3>& v) {
      const double dot = v[0] * exact[0] + v[1] * exact[1] + v[2] * exact[2];
      return std::acos(std::min(1.0, dot / std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))) * 180 /
             std::numbers::pi;
    };
    n_err_query += angle(s.normal) / points;
    const double eps = 0.005;
    const double fx = (ocean->query(x + eps, z).height_m - ocean->query(x - eps, z).height_m) / (2 * eps);
    const double fz = (ocean->query(x, z + eps).height_m - ocean->query(x, z - eps).height_m) / (2 * eps);
    n_err_fd += angle({-fx, 1, -fz}) / points;
  }
  h_rms = std::sqrt(h_rms / points);
  RecordProperty("height_max_error_m", std::to_string(h_err));
  RecordProperty("height_rms_m", std::to_string(h_rms));
  RecordProperty("normal_query_mean_error_deg", std::to_string(n_err_query));
  RecordProperty("normal_fd_mean_error_deg", std::to_string(n_err_fd));
  // Measured: max 3.1 cm at an RMS height of 0.38 m; the error comes from
  // the waves near the Nyquist limit (2-3 texels per wavelength).
  EXPECT_LT(h_err, 0.12 * h_rms) << "bicubic height vs exact Fourier sum";
  EXPECT_LT(n_err_query, n_err_fd) << "the slope-field normal should be the more accurate one";
  EXPECT_LT(n_err_query, 2.0);
}

TEST(OceanQuery, BatchEqualsSingleQueriesAndNoChoppinessNeedsNoInversion) {
  OceanDesc d = choppy_desc(2);
  d.threads = 2;
  auto ocean = Ocean::create(d);
  ASSERT_TRUE(ocean.ok());
  ocean->update(1.0);
  std::vector<marea::QueryPoint> pts;
  for (int q = 0; q < 257; ++q) pts.push_back({-300.0 + 2.9 * q, 17.0 * std::sin(q)});
  std::vector<marea::SurfaceSample> out(pts.size());
  ASSERT_TRUE(ocean->query(pts, out).ok());
  for (size_t q = 0; q < pts.size(); ++q) {
    const auto s = ocean->query(pts[q].x_m, pts[q].z_m);
    EXPECT_EQ(s.height_m, out[q].height_m);
    EXPECT_EQ(s.normal, out[q].normal);
    EXPECT_EQ(s.velocity_mps, out[q].velocity_mps);
  }
  d.choppiness = 0;
  auto flat = Ocean::create(d);
  ASSERT_TRUE(flat.ok());
  const auto s = flat->query(10.3, -4.2);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(s.rest_x_m, 10.3);
  EXPECT_NEAR(s.velocity_mps[0], 0.0, 1e-6);  // round-off of the packed transform
  EXPECT_NEAR(s.height_m, surface_point(*flat, 10.3, -4.2).y, 1e-9);
}

}  // namespace
