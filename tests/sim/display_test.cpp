// The CPU display transform (marea/display.hpp) has the shape of the ACES
// fit and the sRGB curve: fixed points, monotonic, saturating.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "marea/display.hpp"

namespace marea {
namespace {

TEST(DisplayTest, SrgbTransferMatchesTheStandardsKnots) {
  EXPECT_FLOAT_EQ(linear_to_srgb(glm::vec3(0.0f)).x, 0.0f);
  EXPECT_NEAR(linear_to_srgb(glm::vec3(1.0f)).x, 1.0f, 1e-6);
  EXPECT_NEAR(linear_to_srgb(glm::vec3(0.0031308f)).x, 0.04045f, 1e-5);  // the linear/power knot
  EXPECT_NEAR(linear_to_srgb(glm::vec3(0.18f)).x, 0.4614f, 1e-4);        // middle grey
}

TEST(DisplayTest, AcesCurveIsMonotonicAndSaturates) {
  float prev = -1.0f;
  for (float x = 0.0f; x < 40.0f; x += 0.05f) {
    const float y = aces_narkowicz(glm::vec3(x)).x;
    EXPECT_GE(y, prev) << x;
    prev = y;
  }
  EXPECT_NEAR(aces_narkowicz(glm::vec3(0.0f)).x, 0.0f, 1e-6);
  EXPECT_EQ(aces_narkowicz(glm::vec3(100.0f)).x, 1.0f);      // clamped: values > 1 all display white
  EXPECT_NEAR(aces_narkowicz(glm::vec3(0.18f)).x, 0.2669f, 1e-4);  // 0.18 (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14)
  EXPECT_EQ(display_encode(glm::vec3(-1.0f)), glm::vec3(0.0f));    // negative radiance is black
}

}  // namespace
}  // namespace marea
