// Validation of the synthesised sea against the spectrum it comes from and
// against oceanographic observations. Every statistic is measured on the
// generated fields (variance of the height texels, forward FFT of the height
// field); the references are numerical integrals of the spectrum or the
// published empirical relations, never the synthesis formula itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "marea/fft.hpp"
#include "marea/ocean.hpp"
#include "marea/spectrum.hpp"

namespace {

using marea::Ocean;
using marea::OceanDesc;
using marea::SpectrumDesc;
using marea::SpectrumType;
constexpr double g = 9.81;

double variance(const std::vector<float>& v) {
  double s = 0, s2 = 0;
  for (float x : v) {
    s += static_cast<double>(x);
    s2 += static_cast<double>(x) * static_cast<double>(x);
  }
  const double n = static_cast<double>(v.size());
  return s2 / n - (s / n) * (s / n);
}

// Reference: integral of F(kx, kz) over the annulus k_lo <= |k| < k_hi by
// polar quadrature (trapezoid in log k, midpoint in theta).
double band_integral(const SpectrumDesc& s, double k_lo, double k_hi) {
  const double lo = std::max(k_lo, 1e-4);
  const int nk = 3000, nt = 360;
  const double a = std::log(lo), b = std::log(k_hi);
  double sum = 0;
  for (int i = 0; i <= nk; ++i) {
    const double k = std::exp(a + (b - a) * i / nk);
    double ring = 0;
    for (int j = 0; j < nt; ++j) {
      const double th = -std::numbers::pi + 2.0 * std::numbers::pi * (j + 0.5) / nt;
      ring += marea::directional_spectrum_k(s, k * std::cos(th), k * std::sin(th));
    }
    ring *= 2.0 * std::numbers::pi / nt * k;  // integral over theta, times the Jacobian k
    const double w = (i == 0 || i == nk) ? 0.5 : 1.0;
    sum += w * ring * k * (b - a) / nk;  // dk = k d(ln k)
  }
  return sum;
}

// Sum over the cascades of the measured height variance, averaged over seeds.
double measured_variance(OceanDesc d, int seeds, double t) {
  double total = 0;
  for (int s = 0; s < seeds; ++s) {
    d.seed = 1000 + static_cast<uint64_t>(s);
    auto ocean = Ocean::create(d);
    EXPECT_TRUE(ocean.ok());
    if (!ocean) return 0;
    ocean->update(t);
    for (int c = 0; c < ocean->cascade_count(); ++c) total += variance(ocean->fields(c).height);
  }
  return total / seeds;
}

TEST(OceanParseval, VarianceOfOneCascadeMatchesTheSpectrumOverItsBand) {
  const OceanDesc d{.spectrum = {.type = SpectrumType::jonswap, .wind_speed_mps = 10, .fetch_km = 100},
                    .resolution = 256,
                    .cascade_count = 1,
                    .patch_sizes_m = {1200.0},
                    .velocity = false};
  const double measured = measured_variance(d, 6, 12.5);
  const auto bands = marea::cascade_bands(d);
  const double reference = band_integral(d.spectrum, bands[0].k_min_rad_per_m, bands[0].k_max_rad_per_m);
  RecordProperty("var_measured_m2", std::to_string(measured));
  RecordProperty("var_reference_m2", std::to_string(reference));
  EXPECT_NEAR(measured / reference, 1.0, 0.04) << "measured " << measured << " m^2, integral " << reference << " m^2";
}

TEST(OceanParseval, CascadeVariancesSumToTheSpectrumOverTheUnionOfBands) {
  // Four default cascades: no double-counted energy at the band boundaries
  // (that would show as an excess) and no gaps (a deficit).
  const OceanDesc d{.spectrum = {.type = SpectrumType::jonswap, .wind_speed_mps = 10, .fetch_km = 100},
                    .resolution = 128,
                    .cascade_count = 4,
                    .velocity = false};
  const double measured = measured_variance(d, 6, 3.0);
  const auto bands = marea::cascade_bands(d);
  const double reference = band_integral(d.spectrum, 0.0, bands.back().k_max_rad_per_m);
  RecordProperty("var_measured_m2", std::to_string(measured));
  RecordProperty("var_reference_m2", std::to_string(reference));
  EXPECT_NEAR(measured / reference, 1.0, 0.05) << "measured " << measured << " m^2, integral " << reference << " m^2";
}

TEST(OceanSeaState, FullyDevelopedPiersonMoskowitzHsMatchesTheWindRelation) {
  // Pierson & Moskowitz (1964): fully developed sea, Hs = 0.21 U19.5^2 / g,
  // with U19.5 = 1.026 U10 (the wind at 19.5 m from the 10 m wind, log
  // profile). Measured Hs = 4 std(h) of the generated height fields, summed
  // over the four default cascades (1000 m down to 6.7 m patches, 128^2:
  // 0.3 to 60 rad/m, the peak at 0.072 rad/m).
  const double u10 = 10.0;
  const OceanDesc d{.spectrum = {.type = SpectrumType::pierson_moskowitz, .wind_speed_mps = u10},
                    .resolution = 128,
                    .cascade_count = 4,
                    .velocity = false};
  const double hs = 4.0 * std::sqrt(measured_variance(d, 6, 20.0));
  const double u195 = 1.026 * u10;
  const double hs_pm = 0.21 * u195 * u195 / g;
  RecordProperty("hs_measured_m", std::to_string(hs));
  RecordProperty("hs_pm1964_m", std::to_string(hs_pm));
  EXPECT_NEAR(hs / hs_pm, 1.0, 0.10) << "Hs measured " << hs << " m, PM relation " << hs_pm << " m";
}

// Omnidirectional frequency spectrum of a generated height field: forward FFT,
// |H(k)|^2 per bin, each bin put at omega(|k|) (deep water) in log-spaced
// omega bins; returns the omega of the maximum after a parabolic fit in
// log-log around the largest bin.
double measured_peak_omega(const Ocean& ocean, int cascade, const std::vector<double>& edges,
                           std::vector<double>& accum) {
  const int n = ocean.resolution();
  auto fft = marea::Fft2d::create(n);
  EXPECT_TRUE(fft.ok());
  const auto& h = ocean.fields(cascade).height;
  std::vector<std::complex<float>> H(h.begin(), h.end());
  fft->forward(H.data());
  const double dk = 2.0 * std::numbers::pi / ocean.band(cascade).patch_size_m;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int si = i < n / 2 ? i : i - n, sj = j < n / 2 ? j : j - n;
      const double k = dk * std::hypot(si, sj);
      if (k == 0) continue;
      const double w = std::sqrt(g * k);
      const auto it = std::upper_bound(edges.begin(), edges.end(), w);
      if (it == edges.begin() || it == edges.end()) continue;
      accum[static_cast<size_t>(it - edges.begin() - 1)] +=
          std::norm(std::complex<double>(H[static_cast<size_t>(j * n + i)]));
    }
  }
  return 0;
}

TEST(OceanSeaState, JonswapPeakPeriodMatchesTheFetchRelation) {
  // Hasselmann et al. (1973), JONSWAP: omega_p = 22 (g^2 / (U10 F))^(1/3).
  // U10 = 10 m/s, F = 100 km: omega_p = 1.008 rad/s, Tp = 6.23 s. Measured:
  // the peak of the omnidirectional spectrum of the generated height.
  const double u10 = 10.0, fetch_m = 100e3;
  const OceanDesc d{.spectrum = {.type = SpectrumType::jonswap, .wind_speed_mps = u10, .fetch_km = fetch_m / 1000},
                    .resolution = 256,
                    .cascade_count = 1,
                    .patch_sizes_m = {1200.0},
                    .velocity = false};
  const int nb = 48;
  std::vector<double> edges(nb + 1), accum(nb, 0.0);
  for (int i = 0; i <= nb; ++i) edges[static_cast<size_t>(i)] = 0.5 * std::pow(4.0, static_cast<double>(i) / nb);
  for (int s = 0; s < 6; ++s) {
    OceanDesc ds = d;
    ds.seed = 77 + static_cast<uint64_t>(s);
    auto ocean = Ocean::create(ds);
    ASSERT_TRUE(ocean.ok());
    ocean->update(5.0);
    measured_peak_omega(*ocean, 0, edges, accum);
  }
  // Density per unit omega; the bins are log-spaced, so divide by the width.
  std::vector<double> S(nb);
  for (int i = 0; i < nb; ++i)
    S[static_cast<size_t>(i)] =
        accum[static_cast<size_t>(i)] / (edges[static_cast<size_t>(i) + 1] - edges[static_cast<size_t>(i)]);
  const auto imax = static_cast<int>(std::max_element(S.begin(), S.end()) - S.begin());
  ASSERT_GT(imax, 0);
  ASSERT_LT(imax, nb - 1);
  // Parabola through log S at the three bins around the maximum (in bin index).
  const double l0 = std::log(S[static_cast<size_t>(imax - 1)]), l1 = std::log(S[static_cast<size_t>(imax)]),
               l2 = std::log(S[static_cast<size_t>(imax + 1)]);
  const double offset = 0.5 * (l0 - l2) / (l0 - 2 * l1 + l2);
  const double centre = imax + 0.5 + offset;  // in bin units (bin centres at i + 0.5)
  const double omega_peak = 0.5 * std::pow(4.0, centre / nb);
  const double tp = 2.0 * std::numbers::pi / omega_peak;
  const double omega_ref = 22.0 * std::cbrt(g * g / (u10 * fetch_m));
  const double tp_ref = 2.0 * std::numbers::pi / omega_ref;
  RecordProperty("tp_measured_s", std::to_string(tp));
  RecordProperty("tp_jonswap1973_s", std::to_string(tp_ref));
  EXPECT_NEAR(tp / tp_ref, 1.0, 0.10) << "Tp measured " << tp << " s, fetch relation " << tp_ref << " s";
}

// Phase speed of the most energetic down-wind components, measured from the
// phase advance of their FFT bins between two times.
void check_phase_speed(double depth_m) {
  const int n = 64;
  const double L = 400.0, dt = 0.5;
  OceanDesc d{.spectrum = {.type = SpectrumType::jonswap,
                           .wind_speed_mps = 10,
                           .fetch_km = 100,
                           .depth_m = depth_m,
                           .spreading = marea::Spreading::cos2s,
                           .spreading_s = 20},
              .resolution = n,
              .cascade_count = 1,
              .patch_sizes_m = {L},
              .seed = 9,
              .velocity = false};
  auto ocean = Ocean::create(d);
  ASSERT_TRUE(ocean.ok());
  auto fft = marea::Fft2d::create(n);
  ASSERT_TRUE(fft.ok());
  auto spectrum_at = [&](double t) {
    ocean->update(t);
    const auto& h = ocean->fields(0).height;
    std::vector<std::complex<float>> H(h.begin(), h.end());
    fft->forward(H.data());
    return H;
  };
  const auto H1 = spectrum_at(100.0), H2 = spectrum_at(100.0 + dt);
  // The 5 strongest bins travelling down-wind (+x): kx > 0.
  std::vector<std::pair<double, int>> strongest;
  for (int j = 0; j < n; ++j)
    for (int i = 1; i < n / 2; ++i) strongest.emplace_back(std::norm(H1[static_cast<size_t>(j * n + i)]), j * n + i);
  std::sort(strongest.rbegin(), strongest.rend());
  const double dk = 2.0 * std::numbers::pi / L;
  for (int m = 0; m < 5; ++m) {
    const int idx = strongest[static_cast<size_t>(m)].second;
    const int i = idx % n, j = idx / n;
    const int sj = j < n / 2 ? j : j - n;
    const double k = dk * std::hypot(i, sj);
    // H(t) ~ a e^{-i w t}: the phase falls by w dt for a wave moving toward +k.
    const std::complex<double> r =
        std::complex<double>(H2[static_cast<size_t>(idx)]) / std::complex<double>(H1[static_cast<size_t>(idx)]);
    const double dphi = -std::arg(r);  // w dt, < pi for these bins
    const double c_measured = dphi / (k * dt);
    const double c_theory = std::sqrt(g * std::tanh(k * depth_m) / k);  // Airy: w^2 = g k tanh(k d)
    EXPECT_NEAR(c_measured / c_theory, 1.0, 0.01)
        << "depth " << depth_m << " m, k = " << k << " rad/m: measured " << c_measured << " m/s, theory " << c_theory;
    if (depth_m < 10) {
      // Shallow enough that deep-water speed would be clearly wrong.
      EXPECT_LT(c_measured, 0.9 * std::sqrt(g / k));
    }
  }
}

TEST(OceanDispersion, ComponentsTravelAtThePhaseSpeedDeepWater) { check_phase_speed(1000.0); }
TEST(OceanDispersion, ComponentsTravelAtThePhaseSpeedFiniteDepth) { check_phase_speed(5.0); }

}  // namespace
