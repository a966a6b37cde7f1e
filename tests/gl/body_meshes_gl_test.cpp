// Floating bodies on screen (marea/gl/body_meshes.hpp), drawn through the
// renderers' scene hook in the main view and the reflection captures, on
// the flat ocean: a box floating above the water shows (its top differs
// from the empty sea), a box under the water is hidden by it (the image is
// the empty sea's, bit for bit), and a tall box is mirrored in the water
// below it (a reflection capture saw it).
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/bodies.hpp"
#include "marea/gl/body_meshes.hpp"
#include "marea/gl/ocean_renderer.hpp"

namespace marea::test {
namespace {

constexpr int kW = 160, kH = 90;

class BodyMeshesGLTest : public GLTest {};

// Looking north (-z) from 12 m south of the origin, 3 m up, slightly down.
FrameView side_view() {
  FrameView v;
  v.eye = {0.0f, 3.0f, 12.0f};
  v.view = glm::lookAt(v.eye, glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  v.projection = glm::perspective(glm::radians(50.0f), static_cast<float>(kW) / kH, 0.2f, 2000.0f);
  return v;
}

// Screen pixel (GL rows from the bottom) of world point p.
glm::ivec2 pixel_of(const FrameView& v, const glm::vec3& p) {
  const glm::vec3 s = glm::project(p, v.view, v.projection, glm::vec4(0, 0, kW, kH));
  return {static_cast<int>(s.x), static_cast<int>(s.y)};
}

double diff_at(const std::vector<float>& a, const std::vector<float>& b, glm::ivec2 px, int r) {
  double d = 0;
  int n = 0;
  for (int y = px.y - r; y <= px.y + r; ++y)
    for (int x = px.x - r; x <= px.x + r; ++x) {
      if (x < 0 || y < 0 || x >= kW || y >= kH) continue;
      const size_t i = 4 * (static_cast<size_t>(y) * kW + x);
      d += static_cast<double>(std::abs(a[i] - b[i]) + std::abs(a[i + 1] - b[i + 1]) + std::abs(a[i + 2] - b[i + 2]));
      ++n;
    }
  return n ? d / n : 0.0;
}

TEST_F(BodyMeshesGLTest, ABoxShowsAboveTheWaterIsHiddenBelowAndIsMirrored) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation flat;
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 35;
  s.aerial_perspective = false;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  gl::BodyMeshes meshes(shaders, logger());
  // Every render with the hook (so the same reflection technique, the
  // mirrored-eye capture); the reference has a world without bodies.
  ocean.set_scene_hook([&](const gl::ScenePassRequest& r) { meshes.draw(r); }, gl::SceneHookPasses::captures_and_main);
  auto render = [&](const BodyWorld& world) {
    meshes.update(world);
    target.bind();
    ocean.render(side_view(), s, flat, 0.0, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    return target.read_colour();
  };
  auto nobody = BodyWorld::create({});
  ASSERT_TRUE(nobody.ok());
  const std::vector<float> empty = render(*nobody);

  // A tall box (1 x 3 x 1 m) standing 1 m into the water at the origin.
  auto world = BodyWorld::create({});
  ASSERT_TRUE(world.ok());
  ASSERT_TRUE(world->add_body({.shape = {.shape = BodyShape::box, .size_m = {1, 3, 1}}, .density_kgm3 = 333,
                               .position_m = {0, 0.5, 0}})
                  .ok());
  const std::vector<float> standing = render(*world);
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/body_meshes_ocean.png");  // to look at
  const FrameView v = side_view();
  const double above = diff_at(empty, standing, pixel_of(v, {0.0f, 1.5f, 0.5f}), 1);
  // Its mirror image: the box's top mirrored in the plane y = 0, seen on the
  // water in front of it.
  const double mirrored = diff_at(empty, standing, pixel_of(v, {0.0f, -1.2f, 0.5f}), 1);
  const double far_off = diff_at(empty, standing, pixel_of(v, {6.0f, 0.0f, -6.0f}), 2);
  RecordProperty("above", std::to_string(above));
  RecordProperty("mirrored", std::to_string(mirrored));
  EXPECT_GT(above, 0.05) << "the box is drawn above the water";
  EXPECT_GT(mirrored, 0.01) << "and reflected by it";
  EXPECT_LT(far_off, 0.1 * mirrored) << "nothing changes far from it";

  // A box held 2 m under the water: hidden by it.
  auto under = BodyWorld::create({});
  ASSERT_TRUE(under.ok());
  ASSERT_TRUE(under->add_body({.shape = {.shape = BodyShape::box, .size_m = {1, 1, 1}}, .density_kgm3 = 333,
                               .position_m = {0, -2.0, 0}})
                  .ok());
  const std::vector<float> hidden = render(*under);
  double max_d = 0;
  for (size_t i = 0; i < empty.size(); ++i) max_d = std::max(max_d, static_cast<double>(std::abs(empty[i] - hidden[i])));
  EXPECT_EQ(max_d, 0.0) << "a body under the water is hidden by it (no scene refraction given)";
  EXPECT_TRUE(ocean.shaders_ok() && meshes.ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
