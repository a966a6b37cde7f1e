// Depth conventions and projections (marea/view.hpp): each convention puts
// the near and far planes where GL (with or without glClipControl) expects
// them, keeps x, y and w, and orders depth the way its depth test assumes.
#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>

#include "marea/view.hpp"

namespace marea {
namespace {

constexpr std::array<DepthConvention, 4> kAll{{{DepthRange::negative_one_to_one, false},
                                               {DepthRange::negative_one_to_one, true},
                                               {DepthRange::zero_to_one, false},
                                               {DepthRange::zero_to_one, true}}};

float ndc_z(const glm::mat4& p, float z_eye) {
  const glm::vec4 c = p * glm::vec4(0.3f, -0.2f, z_eye, 1.0f);
  return c.z / c.w;
}

std::string name(const DepthConvention& dc) {
  return std::string(to_string(dc.range)) + (dc.reversed ? " reversed" : " normal");
}

TEST(ViewTest, NearAndFarPlanesLandOnTheConventionsNdcDepths) {
  for (const DepthConvention& dc : kAll) {
    const glm::mat4 p = perspective(glm::radians(55.0f), 1.6f, 0.5f, 400.0f, dc);
    EXPECT_NEAR(ndc_z(p, -0.5f), ndc_near_z(dc), 1e-5) << name(dc);
    EXPECT_NEAR(ndc_z(p, -400.0f), ndc_far_z(dc), 1e-4) << name(dc);
    // Infinite far plane: the limit is the far value, and a point at 1e6 m
    // is within 1e-5 of it on the right side (never clipped).
    const glm::mat4 inf = perspective(glm::radians(55.0f), 1.6f, 0.5f, kInfiniteFar, dc);
    EXPECT_NEAR(ndc_z(inf, -0.5f), ndc_near_z(dc), 1e-5) << name(dc);
    const float far_z = ndc_z(inf, -1e6f);
    EXPECT_NEAR(far_z, ndc_far_z(dc), 1e-5) << name(dc);
    if (dc.reversed)
      EXPECT_GE(far_z, ndc_far_z(dc)) << name(dc);
    else
      EXPECT_LE(far_z, ndc_far_z(dc)) << name(dc);
  }
}

TEST(ViewTest, DepthOrderFollowsTheDepthTest) {
  for (const DepthConvention& dc : kAll) {
    const glm::mat4 p = perspective(glm::radians(60.0f), 1.0f, 0.1f, kInfiniteFar, dc);
    const FrameView v{.view = glm::mat4(1.0f), .projection = p, .eye = glm::vec3(0.0f), .depth = dc};
    const float near_d = window_depth(v, {0, 0, -1}), far_d = window_depth(v, {0, 0, -100});
    // Nearer is greater exactly when the convention tests GREATER.
    EXPECT_EQ(near_d > far_d, depth_test_greater(dc)) << name(dc);
    EXPECT_GE(near_d, 0.0f);
    EXPECT_LE(near_d, 1.0f);
    // The clear value is the far end of the window range.
    EXPECT_EQ(far_window_depth(dc), dc.reversed ? 0.0f : 1.0f);
    EXPECT_EQ(std::abs(far_d - far_window_depth(dc)) < std::abs(near_d - far_window_depth(dc)), true) << name(dc);
  }
}

TEST(ViewTest, ConversionKeepsXYAndWSoJitterAndObliqueProjectionsSurvive) {
  // A jittered, off-axis projection (TAA / VR): row 0 and 1 carry shifts.
  glm::mat4 gl = glm::frustum(-0.12f, 0.1f, -0.07f, 0.06f, 0.1f, 1000.0f);
  gl[2][0] += 0.003f;  // sub-pixel jitter
  gl[2][1] -= 0.002f;
  for (const DepthConvention& dc : kAll) {
    const glm::mat4 p = convert_projection(gl, dc);
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(p[c][0], gl[c][0]);
      EXPECT_EQ(p[c][1], gl[c][1]);
      EXPECT_EQ(p[c][3], gl[c][3]);
    }
  }
  // Identity for GL's own convention.
  EXPECT_EQ(convert_projection(gl, {}), gl);
}

TEST(ViewTest, ReversedZeroToOneInfiniteIsExactlyNearOverDistance) {
  // The precise form: z_ndc = near / -z_eye, no 1 - tiny cancellation.
  const glm::mat4 p = perspective(glm::radians(50.0f), 2.0f, 0.25f, kInfiniteFar,
                                  {.range = DepthRange::zero_to_one, .reversed = true});
  for (float d : {0.25f, 1.0f, 10.0f, 1000.0f, 1e5f}) EXPECT_FLOAT_EQ(ndc_z(p, -d), 0.25f / d);
}

TEST(ViewTest, EyeOfAViewIsItsInverseTranslation) {
  const glm::vec3 eye(3.0f, 12.0f, -40.0f);
  // A rolled view (the Camera helper has no roll; a FrameView may).
  const glm::mat4 v = glm::lookAt(eye, eye + glm::vec3(0.2f, -0.1f, -1.0f), glm::normalize(glm::vec3(0.3f, 1, 0)));
  const glm::vec3 e = eye_of_view(v);
  EXPECT_NEAR(glm::length(e - eye), 0.0f, 1e-4f);
}

}  // namespace
}  // namespace marea
