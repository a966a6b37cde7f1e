// cascade_spectrum(): the exported amplitudes are the Ocean's own. Each
// cascade's height is synthesised from the export (h~ = a e^{-iwt} +
// b e^{+iwt}, inverse FFT) and compared with Ocean::fields() at t = 0 and
// at t = 1e6 s; band bookkeeping must match the Ocean's band exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "marea/fft.hpp"
#include "marea/ocean.hpp"
#include "marea/ocean_export.hpp"

namespace {

using marea::CascadeSpectrumData;

marea::OceanDesc small_desc() {
  marea::OceanDesc d;
  d.spectrum.type = marea::SpectrumType::jonswap;
  d.spectrum.wind_speed_mps = 12;
  d.spectrum.fetch_km = 80;
  d.resolution = 64;
  d.cascade_count = 2;
  d.seed = 42;
  d.velocity = false;
  return d;
}

double max_rel_error(const std::vector<float>& ref, const std::vector<std::complex<float>>& got) {
  double ss = 0, mx = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    ss += static_cast<double>(ref[i]) * static_cast<double>(ref[i]);
    mx = std::max(mx, std::abs(static_cast<double>(ref[i]) - static_cast<double>(got[i].real())));
  }
  const double rms = std::sqrt(ss / static_cast<double>(ref.size()));
  return rms > 0 ? mx / rms : mx;
}

std::vector<std::complex<float>> synth_height(const CascadeSpectrumData& s, double t, double* max_imag_rel) {
  const int n = s.n;
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  std::vector<std::complex<float>> h(nn);
  for (size_t i = 0; i < nn; ++i) {
    const double cyc = s.cycles_per_s[i] * t;
    const double ph = 2.0 * std::numbers::pi * (cyc - std::floor(cyc));
    const std::complex<double> e(std::cos(ph), -std::sin(ph));
    const std::complex<double> v = std::complex<double>(s.a[i]) * e + std::complex<double>(s.b[i]) * std::conj(e);
    h[i] = std::complex<float>(v);
  }
  auto fft = marea::Fft2d::create(n);
  EXPECT_TRUE(fft.ok());
  fft->inverse(h.data());
  double ss = 0, mi = 0;
  for (const auto& v : h) {
    ss += static_cast<double>(v.real()) * static_cast<double>(v.real());
    mi = std::max(mi, std::abs(static_cast<double>(v.imag())));
  }
  *max_imag_rel = mi / std::sqrt(ss / static_cast<double>(nn));
  return h;
}

TEST(OceanExport, AmplitudesReproduceTheOceansHeightAtTwoTimes) {
  auto ocean = marea::Ocean::create(small_desc());
  ASSERT_TRUE(ocean.ok());
  for (double t : {0.0, 1e6}) {
    ocean->update(t);
    for (int c = 0; c < ocean->cascade_count(); ++c) {
      const CascadeSpectrumData s = marea::cascade_spectrum(*ocean, c);
      double imag_rel = 0;
      const auto h = synth_height(s, t, &imag_rel);
      // Hermitian by construction: the synthesis is real.
      EXPECT_LT(imag_rel, 1e-5) << "cascade " << c << " t " << t;
      // Same amplitudes, same phases: only float FFT rounding differs.
      const double err = max_rel_error(ocean->fields(c).height, h);
      EXPECT_LT(err, 1e-5) << "cascade " << c << " t " << t;
    }
  }
}

TEST(OceanExport, BandBookkeepingMatchesTheOcean) {
  auto ocean = marea::Ocean::create(small_desc());
  ASSERT_TRUE(ocean.ok());
  for (int c = 0; c < ocean->cascade_count(); ++c) {
    const CascadeSpectrumData s = marea::cascade_spectrum(*ocean, c);
    const marea::CascadeBand& b = ocean->band(c);
    EXPECT_EQ(s.bins, b.bins);
    EXPECT_EQ(s.n, 64);
    EXPECT_DOUBLE_EQ(s.patch_size_m, b.patch_size_m);
    int in = 0;
    for (size_t i = 0; i < s.in_band.size(); ++i) {
      in += s.in_band[i];
      if (!s.in_band[i]) {
        EXPECT_EQ(s.a[i], std::complex<float>{});
        EXPECT_EQ(s.cycles_per_s[i], 0.0);
      } else {
        EXPECT_GT(s.cycles_per_s[i], 0.0);
      }
    }
    EXPECT_EQ(in, b.bins);
    // b(k) = conj(a(-k)).
    const int n = s.n;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const size_t idx = static_cast<size_t>(j * n + i);
        const size_t mir = static_cast<size_t>(((n - j) % n) * n + (n - i) % n);
        EXPECT_EQ(s.b[idx], std::conj(s.a[mir]));
      }
  }
}

TEST(OceanExport, BandVarianceMatchesTheRealisedAmplitudesOnAverage) {
  // sum |a|^2 + |b|^2 is the realised variance of the field (Parseval) and
  // sum k^2 (|a|^2 + |b|^2) its mean-square slope; their expectations are
  // the band's m0 and slope variance. One realisation scatters (few bins
  // carry the spectral peak), so average over 8 seeds.
  for (int c = 0; c < 2; ++c) {
    double ratio_h = 0, ratio_s = 0;
    for (uint64_t seed = 1; seed <= 8; ++seed) {
      marea::OceanDesc d = small_desc();
      d.seed = seed;
      auto ocean = marea::Ocean::create(d);
      ASSERT_TRUE(ocean.ok());
      const CascadeSpectrumData s = marea::cascade_spectrum(*ocean, c);
      ASSERT_GT(s.height_variance_m2, 0.0);
      ASSERT_GT(s.slope_variance, 0.0);
      double realised = 0, slope = 0;
      const int n = s.n;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const size_t idx = static_cast<size_t>(j * n + i);
          const double e = std::norm(std::complex<double>(s.a[idx])) + std::norm(std::complex<double>(s.b[idx]));
          const int si = i < n / 2 ? i : i - n, sj = j < n / 2 ? j : j - n;
          realised += e;
          slope += e * s.dk_rad_per_m * s.dk_rad_per_m * (si * si + sj * sj);
        }
      ratio_h += realised / s.height_variance_m2 / 8.0;
      ratio_s += slope / s.slope_variance / 8.0;
    }
    EXPECT_NEAR(ratio_h, 1.0, 0.2) << "cascade " << c;
    EXPECT_NEAR(ratio_s, 1.0, 0.2) << "cascade " << c;
  }
}

}  // namespace
