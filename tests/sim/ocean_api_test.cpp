// Ocean API: parameter validation, band layout, determinism, realness of
// the synthesis and phase accuracy at large t.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "marea/fft.hpp"
#include "marea/ocean.hpp"
#include "sim/cascade.hpp"
#include "sim/cascade_evolve.hpp"
#include "sim/random.hpp"

namespace {

using marea::Ocean;
using marea::OceanDesc;

struct Captured {
  std::vector<std::string> ids;
  marea::Logger logger() {
    return marea::Logger{[this](const marea::LogMessage& m) { ids.emplace_back(m.id); }};
  }
};

void expect_bad(const OceanDesc& d, const char* id, const char* what) {
  Captured cap;
  auto ocean = Ocean::create(d, cap.logger());
  ASSERT_FALSE(ocean.ok()) << what;
  EXPECT_EQ(ocean.error().id, id) << what << ": " << ocean.error().message;
  EXPECT_FALSE(ocean.error().message.empty());
  ASSERT_FALSE(cap.ids.empty()) << what << ": the error must also be logged";
  EXPECT_EQ(cap.ids.back(), id);
}

OceanDesc small_desc() {
  return OceanDesc{.resolution = 32, .cascade_count = 2, .patch_sizes_m = {200.0, 37.0}, .seed = 11};
}

TEST(OceanValidate, RejectsAbsurdParameters) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int res : {0, -1, 15, 100, 8, 4096, 3000}) {
    OceanDesc d = small_desc();
    d.resolution = res;
    expect_bad(d, "ocean.bad_parameter", ("resolution " + std::to_string(res)).c_str());
  }
  for (int count : {0, -2, 9}) {
    OceanDesc d;
    d.cascade_count = count;
    expect_bad(d, "ocean.bad_parameter", "cascade_count");
  }
  {
    OceanDesc d = small_desc();
    d.patch_sizes_m = {200.0, nan};
    expect_bad(d, "ocean.bad_parameter", "NaN patch");
    d.patch_sizes_m = {-200.0, 37.0};
    expect_bad(d, "ocean.bad_parameter", "negative patch");
    d.patch_sizes_m = {37.0, 200.0};
    expect_bad(d, "ocean.bad_parameter", "increasing patches");
    d.patch_sizes_m = {200.0};
    expect_bad(d, "ocean.bad_parameter", "patch count != cascade_count");
    d.patch_sizes_m = {2000.0, 37.0};  // ratio 54 >= n/2 = 16: the bands would leave a gap
    expect_bad(d, "ocean.bad_parameter", "patch ratio too large");
  }
  for (double chop : {nan, -0.5, 100.0}) {
    OceanDesc d = small_desc();
    d.choppiness = chop;
    expect_bad(d, "ocean.bad_parameter", "choppiness");
  }
  {
    OceanDesc d = small_desc();
    d.spectrum.wind_speed_mps = nan;
    expect_bad(d, "spectrum.bad_parameter", "NaN wind");
  }
  {
    // A non-finite time is reported and leaves the fields as they were.
    Captured cap;
    auto ocean = Ocean::create(small_desc(), cap.logger());
    ASSERT_TRUE(ocean.ok());
    ocean->update(2.0);
    const std::vector<float> before = ocean->fields(0).height;
    ocean->update(nan);
    ASSERT_FALSE(cap.ids.empty());
    EXPECT_EQ(cap.ids.back(), "ocean.bad_time");
    EXPECT_EQ(ocean->time_s(), 2.0);
    EXPECT_EQ(ocean->fields(0).height, before);
  }
  EXPECT_TRUE(marea::validate(small_desc()).ok());
  EXPECT_TRUE(marea::validate(OceanDesc{}).ok()) << "the defaults must be valid";
}

TEST(OceanBands, TileWithoutOverlapOrGap) {
  const OceanDesc d{.resolution = 64, .cascade_count = 4};
  const auto bands = marea::cascade_bands(d);
  ASSERT_EQ(bands.size(), 4u);
  EXPECT_EQ(bands[0].k_min_rad_per_m, 0.0);
  for (size_t c = 0; c + 1 < bands.size(); ++c) {
    // Exactly the same boundary value: no gap, no overlap.
    EXPECT_EQ(bands[c].k_max_rad_per_m, bands[c + 1].k_min_rad_per_m) << c;
    EXPECT_LT(bands[c].k_min_rad_per_m, bands[c].k_max_rad_per_m);
    // The boundary is resolved by both grids: below c's Nyquist, above
    // (c+1)'s first bin.
    EXPECT_LT(bands[c].k_max_rad_per_m, std::numbers::pi * 64 / bands[c].patch_size_m);
    EXPECT_GT(bands[c].k_max_rad_per_m, bands[c + 1].dk_rad_per_m);
  }
  // The default patch ratio is far from any small rational p/q.
  const auto p = marea::default_patch_sizes_m();
  for (int c = 0; c + 1 < 4; ++c) {
    const double r = p[c] / p[c + 1];
    for (int q = 1; q <= 12; ++q) EXPECT_GT(std::abs(r * q - std::round(r * q)), 0.01) << "ratio " << r << " ~ p/" << q;
  }
  // The Ocean reports the same bands and counts bins inside them.
  auto ocean = Ocean::create(d);
  ASSERT_TRUE(ocean.ok());
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(ocean->band(c).k_max_rad_per_m, bands[static_cast<size_t>(c)].k_max_rad_per_m);
    EXPECT_GT(ocean->band(c).bins, 0);
  }
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

void expect_same_fields(const Ocean& a, const Ocean& b) {
  ASSERT_EQ(a.cascade_count(), b.cascade_count());
  for (int c = 0; c < a.cascade_count(); ++c) {
    const auto &fa = a.fields(c), &fb = b.fields(c);
    EXPECT_TRUE(same_bits(fa.height, fb.height)) << c;
    EXPECT_TRUE(same_bits(fa.displacement_x, fb.displacement_x)) << c;
    EXPECT_TRUE(same_bits(fa.displacement_z, fb.displacement_z)) << c;
    EXPECT_TRUE(same_bits(fa.slope_x, fb.slope_x)) << c;
    EXPECT_TRUE(same_bits(fa.slope_z, fb.slope_z)) << c;
    EXPECT_TRUE(same_bits(fa.jacobian, fb.jacobian)) << c;
    EXPECT_TRUE(same_bits(fa.velocity_x, fb.velocity_x)) << c;
    EXPECT_TRUE(same_bits(fa.velocity_z, fb.velocity_z)) << c;
  }
}

TEST(OceanDeterminism, SameSeedSameBitsAcrossThreadCounts) {
  OceanDesc d{.resolution = 64, .cascade_count = 3, .seed = 1234};
  d.threads = 1;
  auto a = Ocean::create(d);
  d.threads = 2;
  auto b = Ocean::create(d);
  d.threads = 3;
  auto c = Ocean::create(d);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  for (double t : {0.0, 3.7, 1234.5}) {
    a->update(t);
    b->update(t);
    c->update(t);
    expect_same_fields(*a, *b);
    expect_same_fields(*a, *c);
  }
  // A different seed gives a different sea.
  d.seed = 1235;
  auto other = Ocean::create(d);
  ASSERT_TRUE(other.ok());
  other->update(1234.5);
  EXPECT_FALSE(same_bits(other->fields(0).height, a->fields(0).height));
}

TEST(OceanSynthesis, OutputIsRealByConstruction) {
  // Unpacked: one complex inverse FFT of h~(k, t) alone. A Hermitian
  // spectrum gives an imaginary part of round-off size only.
  const int n = 128;
  marea::detail::CascadeSetup setup{.n = n,
                                    .patch_m = 300.0,
                                    .k_lo = 0.0,
                                    .k_hi = std::numbers::pi * n / 300.0,
                                    .key = marea::detail::stream_key(5, 0)};
  auto cascade = marea::detail::Cascade::create(setup, {});
  ASSERT_TRUE(cascade.ok());
  auto fft = marea::Fft2d::create(n);
  ASSERT_TRUE(fft.ok());
  std::vector<std::complex<float>> h(static_cast<size_t>(n * n));
  for (double t : {0.0, 17.25, 1e6}) {
    cascade->height_spectrum(t, h.data());
    fft->inverse(h.data());
    double re2 = 0, im2 = 0;
    for (auto v : h) {
      re2 += static_cast<double>(v.real()) * static_cast<double>(v.real());
      im2 += static_cast<double>(v.imag()) * static_cast<double>(v.imag());
    }
    const double ratio = std::sqrt(im2 / re2);
    EXPECT_GT(re2, 0.0);
    EXPECT_LT(ratio, 1e-6) << "imaginary RMS / real RMS at t = " << t;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", ratio);
    RecordProperty("imag_over_real_rms_t" + std::to_string(static_cast<long long>(t)), buf);
  }
}

TEST(OceanSynthesis, PackedFieldsEqualSeparateTransformsOfTheHeightSpectrum) {
  // The production path packs 8 (11) fields into 4 (5 + c2r) transforms and
  // evolves rows k and -k together; here each field is its own complex
  // inverse FFT of (factor(k) * h~(k, t)), built from height_spectrum().
  // The displacement is D~ = +i lambda (k/|k|) h~ (src/sim/cascade.cpp:
  // crests sharpen), so its gradient is -lambda k k^T/|k| h~.
  const int n = 64;
  const double L = 250.0, lambda = 0.8, t = 33.3;
  marea::detail::CascadeSetup setup{.spectrum = {.wind_speed_mps = 14},
                                    .n = n,
                                    .patch_m = L,
                                    .k_lo = 0.0,
                                    .k_hi = std::numbers::pi * n / L,
                                    .lambda = lambda,
                                    .key = marea::detail::stream_key(8, 1),
                                    .velocity = true};
  auto cascade = marea::detail::Cascade::create(setup, {});
  ASSERT_TRUE(cascade.ok());
  cascade->update(t, nullptr);
  auto fft = marea::Fft2d::create(n);
  ASSERT_TRUE(fft.ok());
  const size_t nn = static_cast<size_t>(n * n);
  std::vector<std::complex<float>> h(nn), hp(nn), hm(nn);
  cascade->height_spectrum(t, h.data());
  const double dt = 1e-3;
  cascade->height_spectrum(t + dt, hp.data());
  cascade->height_spectrum(t - dt, hm.data());
  const double dk = 2.0 * std::numbers::pi / L;
  using F = std::complex<double>;
  auto field_of = [&](const std::vector<std::complex<float>>& spec, auto factor) {
    std::vector<std::complex<float>> z(nn);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double kx = dk * (i < n / 2 ? i : i - n), kz = dk * (j < n / 2 ? j : j - n);
        const double k = std::hypot(kx, kz);
        const size_t idx = static_cast<size_t>(j * n + i);
        z[idx] = std::complex<float>(factor(kx, kz, k) * F(spec[idx]));
      }
    fft->inverse(z.data());
    std::vector<double> re(nn);
    for (size_t i = 0; i < nn; ++i) re[i] = static_cast<double>(z[i].real());
    return re;
  };
  auto compare = [&](const std::vector<float>& got, const std::vector<double>& want, double tol, const char* what) {
    double err = 0, rms = 0;
    for (size_t i = 0; i < nn; ++i) {
      err = std::max(err, std::abs(static_cast<double>(got[i]) - want[i]));
      rms += want[i] * want[i];
    }
    rms = std::sqrt(rms / static_cast<double>(nn));
    EXPECT_GT(rms, 0.0) << what;
    EXPECT_LT(err / rms, tol) << what << ": max error " << err << ", field RMS " << rms;
  };
  const auto& f = cascade->fields();
  const F I(0, 1);
  auto safe = [](double k) { return k > 0 ? 1.0 / k : 0.0; };
  compare(f.height, field_of(h, [](double, double, double) { return F(1); }), 1e-5, "height");
  compare(f.displacement_x, field_of(h, [&](double kx, double, double k) { return I * lambda * kx * safe(k); }), 1e-5,
          "displacement_x");
  compare(f.displacement_z, field_of(h, [&](double, double kz, double k) { return I * lambda * kz * safe(k); }), 1e-5,
          "displacement_z");
  compare(f.slope_x, field_of(h, [&](double kx, double, double) { return I * kx; }), 1e-5, "slope_x");
  compare(f.slope_z, field_of(h, [&](double, double kz, double) { return I * kz; }), 1e-5, "slope_z");
  compare(f.ddx_dx, field_of(h, [&](double kx, double, double k) { return F(-lambda * kx * kx * safe(k)); }), 1e-5,
          "ddx_dx");
  compare(f.ddz_dz, field_of(h, [&](double, double kz, double k) { return F(-lambda * kz * kz * safe(k)); }), 1e-5,
          "ddz_dz");
  compare(f.ddx_dz, field_of(h, [&](double kx, double kz, double k) { return F(-lambda * kx * kz * safe(k)); }), 1e-5,
          "ddx_dz");
  // Velocity against a central difference in time of the spectrum.
  std::vector<std::complex<float>> dh(nn);
  for (size_t i = 0; i < nn; ++i) dh[i] = std::complex<float>((F(hp[i]) - F(hm[i])) / (2 * dt));
  compare(f.velocity_y, field_of(dh, [](double, double, double) { return F(1); }), 2e-3, "velocity_y");
  compare(f.velocity_x, field_of(dh, [&](double kx, double, double k) { return I * lambda * kx * safe(k); }), 2e-3,
          "velocity_x");
  compare(f.velocity_z, field_of(dh, [&](double, double kz, double k) { return I * lambda * kz * safe(k); }), 2e-3,
          "velocity_z");
  // Jacobian (Tessendorf 2001, Eq. 44) from the separately transformed terms.
  for (size_t i = 0; i < nn; i += 7) {
    const double J = (1 + static_cast<double>(f.ddx_dx[i])) * (1 + static_cast<double>(f.ddz_dz[i])) -
                     static_cast<double>(f.ddx_dz[i]) * static_cast<double>(f.ddx_dz[i]);
    EXPECT_NEAR(static_cast<double>(f.jacobian[i]), J, 1e-5);
  }
}

// Choppy waves sharpen their crests, as the Gerstner trochoid's do: where
// the surface is high the displaced grid is compressed (J < 1), where it is
// low stretched -- the height and J - 1 are anticorrelated.
TEST(OceanSynthesis, ChoppinessSharpensTheCrestsNotTheTroughs) {
  marea::OceanDesc d;
  d.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 100};
  d.resolution = 128;
  d.cascade_count = 1;
  d.choppiness = 1.0;
  d.threads = 1;
  auto o = marea::Ocean::create(d);
  ASSERT_TRUE(o.ok());
  o->update(10.0);
  const marea::CascadeFields& f = o->fields(0);
  double hj = 0, h2 = 0, j2 = 0;
  for (size_t i = 0; i < f.height.size(); ++i) {
    const double h = f.height[i], j = static_cast<double>(f.jacobian[i]) - 1.0;
    hj += h * j;
    h2 += h * h;
    j2 += j * j;
  }
  const double corr = hj / std::sqrt(h2 * j2);
  RecordProperty("corr_height_jacobian", std::to_string(corr));
  EXPECT_LT(corr, -0.5) << "crests compressed (J < 1), troughs stretched";
}

TEST(OceanTime, PhaseWrappedAccuratelyAtLargeTimes) {
  // Reference: the phase 2 pi frac(f t) in long double (64-bit mantissa on
  // x86) for the same double f; the float phasor must be within float
  // round-off of it at t = 1e6 s as at t = 1 s.
  const double freqs[] = {0.0123456789, 0.15915494, 0.7777, 1.98765, 7.3};
  for (double t : {1.0, 1e3, 1e6, 1.0e7}) {
    double worst = 0;
    for (double f : freqs) {
      const long double cycles = static_cast<long double>(f) * static_cast<long double>(t);
      const long double frac = cycles - std::floor(cycles);
      const long double phase = 2.0L * std::numbers::pi_v<long double> * frac;
      float ec = 0, es = 0;
      marea::detail::phasor(f, t, ec, es);
      const double err = std::abs(std::arg(std::complex<double>(static_cast<double>(ec), static_cast<double>(es)) *
                                           std::polar(1.0, static_cast<double>(phase))));
      worst = std::max(worst, err);
    }
    EXPECT_LT(worst, 1e-6) << "phase error (rad) at t = " << t;
  }
  // The polynomial sin/cos agree with libm over the whole circle.
  double worst_abs = 0;
  for (int i = 0; i < 20000; ++i) {
    const double frac = (i + 0.37) / 20000.0;
    float ec = 0, es = 0;
    marea::detail::phasor(frac, 1.0, ec, es);
    const double phi = 2.0 * std::numbers::pi * frac;
    worst_abs = std::max({worst_abs, std::abs(static_cast<double>(ec) - std::cos(phi)),
                          std::abs(static_cast<double>(es) + std::sin(phi))});
  }
  EXPECT_LT(worst_abs, 2e-7) << "phasor vs cos/sin";
  // And the naive float product w t really would be wrong there.
  const float naive = static_cast<float>(2.0 * std::numbers::pi * 1.98765) * 1e6f;
  const double exact = 2.0 * std::numbers::pi * 1.98765 * 1e6;
  EXPECT_GT(std::abs(static_cast<double>(naive) - exact), 0.01);
}

TEST(OceanRandom, GaussianPairsHaveUnitMomentsAndPortableBits) {
  const uint64_t key = marea::detail::stream_key(42, 3);
  double s = 0, s2 = 0, s4 = 0, sab = 0;
  const int count = 200000;
  for (int i = 0; i < count; ++i) {
    const auto g = marea::detail::gaussian_pair(key, static_cast<uint64_t>(i));
    s += g.a + g.b;
    s2 += g.a * g.a + g.b * g.b;
    s4 += g.a * g.a * g.a * g.a + g.b * g.b * g.b * g.b;
    sab += g.a * g.b;
  }
  const double m = 2.0 * count;
  EXPECT_NEAR(s / m, 0.0, 0.01);
  EXPECT_NEAR(s2 / m, 1.0, 0.01);
  EXPECT_NEAR(s4 / m, 3.0, 0.05);  // Gaussian kurtosis
  EXPECT_NEAR(sab / count, 0.0, 0.01);
  // The integer stream is fixed by its definition (SplitMix64's published
  // first output for seed 0 is 0xe220a8397b1dcdaf).
  EXPECT_EQ(marea::detail::splitmix64(0), 0xe220a8397b1dcdafull);
}

}  // namespace
