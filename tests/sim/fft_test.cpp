// Fft2d against double-precision references, for every instruction set
// this CPU has.
//
// References: a direct double DFT (each output an O(n) sum, applied along
// rows then columns: separable, exact up to double rounding) for n <= 256;
// for n = 1024 a double radix-2 FFT, itself checked against the direct DFT
// here; at n = 2048 the round trip and the consistency of the real
// transforms with our own complex forward transform.
//
// Tolerances (float32 data, twiddles rounded from double):
//   relative RMS error  |y - ref|_2 / |ref|_2        <= 5e-7 up to 256,
//                                                     <= 1e-6 at 1024/2048
//   maximum error       max|y - ref| / max|ref|       <= 3e-6
// Measured on an AVX-512 EPYC (all three paths): rel RMS 1e-7 (n=16) to
// 2.6e-7 (n=2048), rel max <= 8.4e-7. Values are printed and recorded.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "marea/fft.hpp"
#include "marea/worker_pool.hpp"

namespace {

using cf = std::complex<float>;
using cd = std::complex<double>;

// ---- double references ----------------------------------------------------

// One 1D direct DFT along a strided line: out[k] = sum_x in[x] e^{sign 2 pi i k x/n}.
void dft_line(const cd* in, cd* out, int n, size_t stride, int sign) {
  std::vector<cd> w(static_cast<size_t>(n));
  for (int t = 0; t < n; ++t) w[static_cast<size_t>(t)] = std::polar(1.0, sign * 2.0 * std::numbers::pi * t / n);
  for (int k = 0; k < n; ++k) {
    cd s = 0;
    for (int x = 0; x < n; ++x) s += in[static_cast<size_t>(x) * stride] * w[static_cast<size_t>((k * x) % n)];
    out[static_cast<size_t>(k) * stride] = s;
  }
}

// Double radix-2 FFT of one line (iterative, exact twiddles per element).
void fft_line(cd* a, int n, size_t stride, int sign) {
  std::vector<cd> v(static_cast<size_t>(n));
  for (int i = 0, j = 0; i < n; ++i) {
    v[static_cast<size_t>(j)] = a[static_cast<size_t>(i) * stride];
    for (int bit = n >> 1; (j ^= bit) < bit; bit >>= 1) {
    }
  }
  for (int len = 2; len <= n; len <<= 1) {
    for (int i = 0; i < n; i += len) {
      for (int k = 0; k < len / 2; ++k) {
        const cd w = std::polar(1.0, sign * 2.0 * std::numbers::pi * k / len);
        const cd u = v[static_cast<size_t>(i + k)], t = w * v[static_cast<size_t>(i + k + len / 2)];
        v[static_cast<size_t>(i + k)] = u + t;
        v[static_cast<size_t>(i + k + len / 2)] = u - t;
      }
    }
  }
  for (int i = 0; i < n; ++i) a[static_cast<size_t>(i) * stride] = v[static_cast<size_t>(i)];
}

// 2D transform in double: rows then columns; direct DFT or radix-2 FFT.
std::vector<cd> reference2d(std::vector<cd> a, int n, int sign, bool direct) {
  const size_t un = static_cast<size_t>(n);
  std::vector<cd> line(un);
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < un; ++i) {
      cd* base = pass == 0 ? a.data() + i * un : a.data() + i;
      const size_t stride = pass == 0 ? 1 : un;
      if (direct) {
        std::vector<cd> in(un);
        for (size_t x = 0; x < un; ++x) in[x] = base[x * stride];
        dft_line(in.data(), line.data(), n, 1, sign);
        for (size_t x = 0; x < un; ++x) base[x * stride] = line[x];
      } else {
        fft_line(base, n, stride, sign);
      }
    }
  }
  return a;
}

std::vector<cd> random_complex(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<cd> a(static_cast<size_t>(n) * static_cast<size_t>(n));
  for (auto& z : a) z = cd(static_cast<float>(u(rng)), static_cast<float>(u(rng)));  // float-representable
  return a;
}

std::vector<double> random_real(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> a(static_cast<size_t>(n) * static_cast<size_t>(n));
  for (auto& x : a) x = static_cast<float>(u(rng));
  return a;
}

// ---- error measures ---------------------------------------------------------

struct Err {
  double rel_rms = 0;  // |y - ref|_2 / |ref|_2
  double rel_max = 0;  // max|y - ref| / max|ref|
};

cd as_cd(float x) { return cd(static_cast<double>(x), 0.0); }
cd as_cd(double x) { return cd(x, 0.0); }
cd as_cd(cf z) { return cd(z); }
cd as_cd(cd z) { return z; }

// Error of y against scale * ref, all in double.
template <class Y, class R>
Err compare(const std::vector<Y>& y, const std::vector<R>& ref, double scale = 1.0) {
  double num = 0, den = 0, emax = 0, rmax = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    const cd r = as_cd(ref[i]) * scale;
    const double e = std::abs(as_cd(y[i]) - r);
    num += e * e;
    den += std::norm(r);
    emax = std::max(emax, e);
    rmax = std::max(rmax, std::abs(r));
  }
  return Err{std::sqrt(num / den), emax / rmax};
}

std::vector<cf> to_float(const std::vector<cd>& a) {
  std::vector<cf> f(a.size());
  for (size_t i = 0; i < a.size(); ++i) f[i] = cf(static_cast<float>(a[i].real()), static_cast<float>(a[i].imag()));
  return f;
}

// Half spectrum (kx in 0..n/2) of a full n x n spectrum.
std::vector<cf> half_of(const std::vector<cf>& full, int n) {
  const size_t un = static_cast<size_t>(n), hw = un / 2 + 1;
  std::vector<cf> h(un * hw);
  for (size_t y = 0; y < un; ++y)
    for (size_t x = 0; x < hw; ++x) h[y * hw + x] = full[y * un + x];
  return h;
}

std::vector<marea::FftIsa> available_isas() {
  std::vector<marea::FftIsa> isas;
  for (auto isa : {marea::FftIsa::portable, marea::FftIsa::avx2, marea::FftIsa::avx512}) {
    auto fft = marea::Fft2d::create(16, {}, isa);
    if (fft && fft->isa() == isa) isas.push_back(isa);
  }
  return isas;
}

void report(const std::string& what, const Err& e) {
  std::printf("  %-40s rel_rms %.3g  rel_max %.3g\n", what.c_str(), e.rel_rms, e.rel_max);
  ::testing::Test::RecordProperty(what + ".rel_rms", std::to_string(e.rel_rms));
}

constexpr double kRms = 5e-7, kRmsLarge = 1e-6, kMax = 3e-6;

// ---- tests ------------------------------------------------------------------

TEST(Fft, RejectsBadSizesWithAClearError) {
  for (int n : {0, -1, 8, 15, 100, 3000, 4096}) {
    std::vector<std::string> ids, texts;
    marea::Logger log{[&](const marea::LogMessage& m) {
      ids.emplace_back(m.id);
      texts.emplace_back(m.text);
    }};
    auto fft = marea::Fft2d::create(n, log);
    ASSERT_FALSE(fft) << n;
    EXPECT_EQ(fft.error().id, "fft.bad_size");
    EXPECT_NE(fft.error().message.find(std::to_string(n)), std::string::npos) << fft.error().message;
    EXPECT_NE(fft.error().message.find("power of two"), std::string::npos) << fft.error().message;
    ASSERT_EQ(ids.size(), 1u);
    EXPECT_EQ(ids[0], "fft.bad_size");
  }
  for (int n : {16, 32, 2048}) EXPECT_TRUE(marea::Fft2d::create(n)) << n;
}

TEST(Fft, IsaCapIsHonoured) {
  auto p = marea::Fft2d::create(64, {}, marea::FftIsa::portable);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->isa(), marea::FftIsa::portable);
  auto best = marea::Fft2d::create(64);
  ASSERT_TRUE(best);
  std::printf("  best ISA on this CPU: %s\n", marea::to_string(best->isa()));
  EXPECT_EQ(best->isa(), available_isas().back());
}

TEST(Fft, TheDoubleRadix2ReferenceMatchesTheDirectDft) {
  const int n = 64;
  const auto x = random_complex(n, 7);
  const auto a = reference2d(x, n, -1, true);
  const auto b = reference2d(x, n, -1, false);
  EXPECT_LT(compare(b, a).rel_rms, 1e-13);
}

// Complex forward and inverse against the double reference.
void check_complex(int n, bool direct, double tol_rms) {
  const auto x = random_complex(n, static_cast<unsigned>(n));
  const auto ref_f = reference2d(x, n, -1, direct);
  const auto ref_i = reference2d(x, n, +1, direct);
  for (auto isa : available_isas()) {
    auto fft = marea::Fft2d::create(n, {}, isa);
    ASSERT_TRUE(fft);
    auto f = to_float(x);
    fft->forward(f.data());
    auto i = to_float(x);
    fft->inverse(i.data());
    const Err ef = compare(f, ref_f), ei = compare(i, ref_i);
    report(std::string("forward n=") + std::to_string(n) + " " + marea::to_string(isa), ef);
    report(std::string("inverse n=") + std::to_string(n) + " " + marea::to_string(isa), ei);
    EXPECT_LT(ef.rel_rms, tol_rms);
    EXPECT_LT(ef.rel_max, kMax);
    EXPECT_LT(ei.rel_rms, tol_rms);
    EXPECT_LT(ei.rel_max, kMax);
  }
}

TEST(Fft, ComplexMatchesDirectDft16) { check_complex(16, true, kRms); }
TEST(Fft, ComplexMatchesDirectDft32) { check_complex(32, true, kRms); }
TEST(Fft, ComplexMatchesDirectDft64) { check_complex(64, true, kRms); }
TEST(Fft, ComplexMatchesDirectDft256) { check_complex(256, true, kRms); }
TEST(Fft, ComplexMatchesDoubleFft1024) { check_complex(1024, false, kRmsLarge); }

// Real transforms: random real fields fa, fb; their spectra A, B computed
// in double; the inverse transforms must give back n^2 fa and n^2 fb.
void check_real(int n, bool direct, double tol_rms) {
  const size_t un = static_cast<size_t>(n);
  const auto fa = random_real(n, 100u + static_cast<unsigned>(n));
  const auto fb = random_real(n, 200u + static_cast<unsigned>(n));
  std::vector<cd> za(fa.begin(), fa.end()), zb(fb.begin(), fb.end());
  const auto A = to_float(reference2d(za, n, -1, direct));
  const auto B = to_float(reference2d(zb, n, -1, direct));
  const auto H = half_of(A, n);
  const double n2 = static_cast<double>(un * un);
  for (auto isa : available_isas()) {
    auto fft = marea::Fft2d::create(n, {}, isa);
    ASSERT_TRUE(fft);
    std::vector<float> a(un * un), b(un * un), c(un * un);
    const auto A0 = A, B0 = B, H0 = H;
    fft->inverse_two_real(A.data(), B.data(), a.data(), b.data());
    fft->inverse_c2r(H.data(), c.data());
    EXPECT_EQ(A, A0);  // inputs untouched
    EXPECT_EQ(B, B0);
    EXPECT_EQ(H, H0);
    const std::string tag = "n=" + std::to_string(n) + " " + marea::to_string(isa);
    const Err ea = compare(a, fa, n2), eb = compare(b, fb, n2), ec = compare(c, fa, n2);
    report("two_real a " + tag, ea);
    report("two_real b " + tag, eb);
    report("c2r " + tag, ec);
    for (const Err& e : {ea, eb, ec}) {
      EXPECT_LT(e.rel_rms, tol_rms) << tag;
      EXPECT_LT(e.rel_max, kMax) << tag;
    }
  }
}

TEST(Fft, RealTransformsMatchDirectDft16) { check_real(16, true, kRms); }
TEST(Fft, RealTransformsMatchDirectDft32) { check_real(32, true, kRms); }
TEST(Fft, RealTransformsMatchDirectDft64) { check_real(64, true, kRms); }
TEST(Fft, RealTransformsMatchDirectDft256) { check_real(256, true, kRms); }
TEST(Fft, RealTransformsMatchDoubleFft1024) { check_real(1024, false, kRmsLarge); }

// 2048: no double reference (too slow here); the round trip must return
// n^2 x, and the real transforms must invert our own forward transform.
TEST(Fft, RoundTripAndRealTransformsAt2048) {
  const int n = 2048;
  const size_t un = static_cast<size_t>(n);
  const double n2 = static_cast<double>(un * un);
  const auto x = to_float(random_complex(n, 5));
  const auto fr = random_real(n, 6);
  marea::WorkerPool pool(2);
  for (auto isa : available_isas()) {
    auto fft = marea::Fft2d::create(n, {}, isa);
    ASSERT_TRUE(fft);
    const std::string tag = std::string("n=2048 ") + marea::to_string(isa);
    auto y = x;
    fft->forward(y.data(), &pool);
    fft->inverse(y.data(), &pool);
    const Err et = compare(y, x, n2);
    report("round trip " + tag, et);
    EXPECT_LT(et.rel_rms, kRmsLarge);
    EXPECT_LT(et.rel_max, kMax);

    std::vector<cf> spec(fr.begin(), fr.end());
    fft->forward(spec.data(), &pool);
    std::vector<float> a(un * un), b(un * un), c(un * un);
    fft->inverse_two_real(spec.data(), spec.data(), a.data(), b.data(), &pool);
    fft->inverse_c2r(half_of(spec, n).data(), c.data(), &pool);
    const Err ea = compare(a, fr, n2), eb = compare(b, fr, n2), ec = compare(c, fr, n2);
    report("two_real a " + tag, ea);
    report("two_real b " + tag, eb);
    report("c2r " + tag, ec);
    for (const Err& e : {ea, eb, ec}) {
      EXPECT_LT(e.rel_rms, kRmsLarge) << tag;
      EXPECT_LT(e.rel_max, kMax) << tag;
    }
  }
}

// The outputs of two_real are real by construction only if the inputs are
// Hermitian; with A = 0 and B Hermitian, a must be (numerically) zero.
TEST(Fft, TwoRealKeepsTheFieldsApart) {
  const int n = 64;
  const size_t un = static_cast<size_t>(n);
  const auto fb = random_real(n, 9);
  std::vector<cd> zb(fb.begin(), fb.end());
  const auto B = to_float(reference2d(zb, n, -1, true));
  const std::vector<cf> A(un * un, cf(0, 0));
  auto fft = marea::Fft2d::create(n);
  ASSERT_TRUE(fft);
  std::vector<float> a(un * un), b(un * un);
  fft->inverse_two_real(A.data(), B.data(), a.data(), b.data());
  double amax = 0, bmax = 0;
  for (size_t i = 0; i < a.size(); ++i) amax = std::max(amax, std::abs(static_cast<double>(a[i])));
  for (size_t i = 0; i < b.size(); ++i) bmax = std::max(bmax, std::abs(static_cast<double>(b[i])));
  std::printf("  leak of B into a: %.3g of max|b|\n", amax / bmax);
  EXPECT_LT(amax / bmax, 1e-5);
}

// A single spectral line becomes the expected plane wave: checks the sign
// convention and the frequency order (index k >= n/2 is k - n).
TEST(Fft, InverseOfOneBinIsAPlaneWave) {
  const int n = 32;
  const size_t un = static_cast<size_t>(n);
  auto fft = marea::Fft2d::create(n);
  ASSERT_TRUE(fft);
  std::vector<cf> s(un * un, cf(0, 0));
  const int kx = 3, ky = n - 5;  // frequency (3, -5)
  s[static_cast<size_t>(ky) * un + kx] = cf(1, 0);
  fft->inverse(s.data());
  double err = 0;
  for (size_t y = 0; y < un; ++y)
    for (size_t x = 0; x < un; ++x) {
      const double ph = 2 * std::numbers::pi * (3.0 * static_cast<double>(x) - 5.0 * static_cast<double>(y)) / n;
      err = std::max(err, std::abs(cd(s[y * un + x]) - std::polar(1.0, ph)));
    }
  EXPECT_LT(err, 1e-6);
}

// Results must not depend on the number of threads: bit-identical.
TEST(Fft, ThreadCountDoesNotChangeABit) {
  const int n = 256;
  const size_t un = static_cast<size_t>(n);
  const auto x = to_float(random_complex(n, 11));
  const auto y = to_float(random_complex(n, 12));
  const auto h = half_of(x, n);
  auto fft = marea::Fft2d::create(n);
  ASSERT_TRUE(fft);
  struct Out {
    std::vector<cf> f, i;
    std::vector<float> a, b, c;
  };
  auto run = [&](marea::WorkerPool* pool) {
    Out o{x, x, std::vector<float>(un * un), std::vector<float>(un * un), std::vector<float>(un * un)};
    fft->forward(o.f.data(), pool);
    fft->inverse(o.i.data(), pool);
    fft->inverse_two_real(x.data(), y.data(), o.a.data(), o.b.data(), pool);
    fft->inverse_c2r(h.data(), o.c.data(), pool);
    return o;
  };
  const Out base = run(nullptr);
  for (unsigned threads : {1u, 2u, 3u, 4u}) {
    marea::WorkerPool pool(threads);
    const Out o = run(&pool);
    EXPECT_EQ(o.f, base.f) << threads;
    EXPECT_EQ(o.i, base.i) << threads;
    EXPECT_EQ(o.a, base.a) << threads;
    EXPECT_EQ(o.b, base.b) << threads;
    EXPECT_EQ(o.c, base.c) << threads;
  }
}

TEST(Fft, MovedFromAndMovedToStillWork) {
  auto made = marea::Fft2d::create(32);
  ASSERT_TRUE(made);
  marea::Fft2d fft = std::move(*made);
  std::vector<cf> s(32 * 32, cf(1, 0));
  fft.forward(s.data());
  EXPECT_NEAR(s[0].real(), 1024.0f, 1e-3f);
  EXPECT_NEAR(std::abs(s[1]), 0.0f, 1e-3f);
}

}  // namespace
