// The lake basin holds a lake: wet inside, dry outside, deterministic.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

#include "marea/terrain.hpp"

namespace marea {
namespace {

TEST(TerrainTest, BasinIsWetInsideAndDryOutside) {
  const Heightfield hf = make_lake_basin({.resolution = 128, .size_m = 900, .lake_radius_m = 75, .lake_depth_m = 6});
  EXPECT_LT(hf.height_at(0, 0), -3.0f);  // deep near the centre
  EXPECT_GT(hf.height_at(0, 0), -7.0f);  // the floor is ~6 m (+- 0.4 m undulation)
  // Beyond the wandering shore (+-15 %) it is always dry and rises into hills.
  for (int a = 0; a < 16; ++a) {
    const float ang = static_cast<float>(a) * 0.3927f;
    EXPECT_GT(hf.height_at(100 * std::cos(ang), 100 * std::sin(ang)), 0.0f) << a;
    EXPECT_LT(hf.height_at(50 * std::cos(ang), 50 * std::sin(ang)), 0.0f) << a;
  }
  EXPECT_GT(hf.max_height(), 25.0f);
  EXPECT_GE(hf.min_height(), -7.0f);
}

TEST(TerrainTest, DeterministicAndSeedDependent) {
  const Heightfield a = make_lake_basin({.resolution = 64, .seed = 3});
  const Heightfield b = make_lake_basin({.resolution = 64, .seed = 3});
  const Heightfield c = make_lake_basin({.resolution = 64, .seed = 4});
  EXPECT_EQ(a.heights, b.heights);
  EXPECT_NE(a.heights, c.heights);
}

TEST(TerrainTest, QueriesInterpolateAndNormalsPointUp) {
  const Heightfield hf = make_lake_basin({.resolution = 96});
  // At a sample the bilinear query returns the sample.
  const float x = -0.5f * hf.size_m + 10 * hf.spacing_m(), z = -0.5f * hf.size_m + 20 * hf.spacing_m();
  EXPECT_FLOAT_EQ(hf.height_at(x, z), hf.sample(10, 20));
  for (float p : {-300.0f, -50.0f, 0.0f, 80.0f, 400.0f}) {
    const glm::vec3 n = hf.normal_at(p, 0.5f * p);
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    EXPECT_GT(n.y, 0.3f);
  }
  // Outside the square the query clamps to the edge.
  EXPECT_FLOAT_EQ(hf.height_at(1e6f, 0), hf.height_at(0.5f * hf.size_m, 0));
}

TEST(TerrainTest, BadDescriptionIsClamped) {
  const Heightfield hf = make_lake_basin({.resolution = 3, .size_m = std::nanf(""), .lake_depth_m = -5});
  EXPECT_EQ(hf.resolution, 16);
  EXPECT_EQ(hf.size_m, 900.0f);
  for (float h : hf.heights) EXPECT_TRUE(std::isfinite(h));
}

}  // namespace
}  // namespace marea
