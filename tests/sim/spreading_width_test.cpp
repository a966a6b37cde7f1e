// Directional spreading against published relations, measured on the
// spreading function itself: the first circular moment m1 = int cos(theta)
// D(theta) d theta of a cos-2s distribution is s / (s + 1), so the spread
// sigma = sqrt(2 (1 - m1)) = sqrt(2 / (s + 1)) (Kuik, van Vledder &
// Holthuijsen 1988). From a brute-force m1 of D the test recovers s and
// compares it with the values of the published fits.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "marea/spectrum.hpp"

namespace marea {
namespace {

constexpr double kPi = std::numbers::pi;

// m1 of D by the midpoint rule over (-pi, pi].
template <class D>
double first_moment(D spreading) {
  constexpr int kN = 20000;
  double m1 = 0;
  for (int i = 0; i < kN; ++i) {
    const double t = -kPi + (i + 0.5) * 2 * kPi / kN;
    m1 += std::cos(t) * spreading(t);
  }
  return m1 * 2 * kPi / kN;
}
double s_from_moment(double m1) { return m1 / (1 - m1); }

TEST(SpreadingWidth, Cos2sMomentIsKuiksClosedForm) {
  for (double s : {1.0, 4.0, 10.0, 40.0}) {
    const double m1 = first_moment([&](double t) { return spreading_cos2s(s, t); });
    EXPECT_NEAR(m1, s / (s + 1), 1e-9) << s;
  }
}

TEST(SpreadingWidth, HasselmannFollowsThePublishedFit) {
  // Hasselmann, Dunckel & Ewing (1980), Eq. 41-42: s = 6.97 (f/fp)^4.06
  // below the peak; s = 9.77 (f/fp)^mu above it with mu = -2.33 - 1.45 (U/cp
  // - 1.17): young seas (large U/cp) spread faster above the peak. The
  // values below are that fit's, evaluated by hand (4 digits).
  struct Case {
    double r, u_over_cp, s;
  };
  const Case cases[] = {
      {0.8, 1.5, 2.817},   // 6.97 * 0.8^4.06
      {1.0, 1.17, 9.77},   // the peak
      {1.0, 3.0, 9.77},    // at the peak mu does not matter
      {2.0, 1.17, 1.943},  // 9.77 * 2^-2.33
      {2.0, 2.0, 0.8437},  // mu = -3.5335: a young sea
      {2.0, 0.9, 2.549},   // mu = -1.9385: an older sea
      {1.5, 3.0, 1.2952},  // mu = -4.9835
  };
  for (const Case& c : cases) {
    const double m1 = first_moment([&](double t) { return spreading_hasselmann(c.r, c.u_over_cp, t); });
    EXPECT_NEAR(s_from_moment(m1) / c.s, 1.0, 2e-3) << "f/fp " << c.r << " U/cp " << c.u_over_cp;
  }
}

}  // namespace
}  // namespace marea
