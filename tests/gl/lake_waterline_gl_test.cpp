// The soft waterline of the lake renderer's own objects (posts, rock,
// buoy; shaders/lake/object_edge.glsl): where a post pierces the water the
// water's edge fades into it over the first centimetres of water in front
// of it along the view, as it does into the terrain (common/water_edge.glsl),
// instead of a hard line. Measured on the image: down the centre column of
// a post seen from 2 m at 49 degrees, across its waterline.
#include <epoxy/gl.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/lake_render_support.hpp"
#include "marea/gl/render_target.hpp"

namespace marea::test {
namespace {

class LakeWaterlineGLTest : public GLTest {};

// The first post of the jetty (src/gl/scene_meshes.cpp): x = 14, z = 34,
// radius 0.22 m. From (14, 1.5, 35.5) looking at its front at the water
// (14, 0, 34.22), 20 degrees field of view, 160 px: 6 cm of water in front
// of it along the view spans ~6 rows. The luma down the column changes
// from the water to the post over at least 3 rows (10-90%) and no single
// row carries more than half of the change; the frame takes the objects'
// depth pass (FrameStats::edge_ms).
TEST_F(LakeWaterlineGLTest, APostsWaterlineIsSoft) {
  constexpr int kSize = 160;
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  const Camera cam = Camera::look_at({14.0f, 1.5f, 35.5f}, {14.0f, 0.0f, 34.22f}, 20.0f);
  gl::LakeSettings s;
  s.ripple_strength = 0.0f;  // a still surface: the edge alone
  s.caustics = false;
  auto rt = gl::RenderTarget::create(kSize, kSize, logger());
  ASSERT_TRUE(static_cast<bool>(rt));
  rt->bind();
  gl::FrameStats st;
  for (int k = 0; k < 2; ++k) st = lake.render(cam, s, 0.0, {.viewport = {0, 0, kSize, kSize}, .clear = gl::ClearMode::all});
  const Rgba8Image img = read_render_target(*rt);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/lake_post_waterline.png", img);
  // The waterline's row: the post's front at the water, projected.
  const glm::vec4 c = cam.projection(1.0f) * cam.view() * glm::vec4(14.0f, 0.0f, 34.22f, 1.0f);
  const double row = (1.0 - (static_cast<double>(c.y / c.w) * 0.5 + 0.5)) * kSize;
  const auto luma_at = [&](int y) {
    double l = 0;
    for (int x = kSize / 2 - 2; x <= kSize / 2 + 1; ++x) {
      const uint8_t* p = &img.pixels[(static_cast<size_t>(y) * kSize + static_cast<size_t>(x)) * 4];
      l += (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 4.0;
    }
    return l;
  };
  const int y0 = static_cast<int>(row) - 14, y1 = static_cast<int>(row) + 14;
  std::vector<double> v(static_cast<size_t>(y1 - y0 + 1));
  for (int y = y0; y <= y1; ++y) v[static_cast<size_t>(y - y0)] = luma_at(y);
  const double a = v[0], b = v[v.size() - 1];
  const double total = std::abs(b - a);
  double max_step = 0;
  for (size_t k = 1; k < v.size(); ++k) max_step = std::max(max_step, std::abs(v[k] - v[k - 1]));
  // Rows over which the profile moves from 10% to 90% of the way.
  int first = -1, last = -1;
  for (size_t k = 0; k < v.size(); ++k) {
    const double f = (v[k] - a) / (b - a);
    if (first < 0 && f > 0.1) first = static_cast<int>(k);
    if (last < 0 && f > 0.9) last = static_cast<int>(k);
  }
  std::printf("[ measure  ] post waterline at row %.1f: luma %.1f -> %.1f, largest row step %.1f (%.0f%%), 10-90%% over "
              "%d rows; edge pass %.2f ms\n",
              row, a, b, max_step, 100.0 * max_step / std::max(total, 1e-9), last - first, st.edge_ms);
  ASSERT_GT(total, 10.0) << "the post and the water differ";
  EXPECT_LT(max_step, 0.5 * total) << "no hard step at the waterline";
  EXPECT_GE(last - first, 3);
  EXPECT_GE(st.edge_ms, 0.0);
  EXPECT_TRUE(lake.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
