// The GPU sky against its CPU reference (same model, every texel of every
// face, which also pins the cube face orientation), its mip chain, the sun
// disc of the skybox, and re-rendering only on change.
#include <epoxy/gl.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "marea/camera.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/sky.hpp"
#include "marea/sky_model.hpp"

namespace marea::test {
namespace {

class SkyGLTest : public GLTest {};

// Direction through texel centre (i, j) of cube face `face` (GL 4.5 spec,
// table 8.19, inverted): s, t in [0, 1], row j = t.
glm::dvec3 texel_direction(int face, int i, int j, int n) {
  const double s = 2.0 * (i + 0.5) / n - 1.0, t = 2.0 * (j + 0.5) / n - 1.0;
  switch (face) {
    case 0:
      return glm::normalize(glm::dvec3(1, -t, -s));
    case 1:
      return glm::normalize(glm::dvec3(-1, -t, s));
    case 2:
      return glm::normalize(glm::dvec3(s, 1, t));
    case 3:
      return glm::normalize(glm::dvec3(s, -1, -t));
    case 4:
      return glm::normalize(glm::dvec3(s, -t, 1));
    default:
      return glm::normalize(glm::dvec3(-s, -t, -1));
  }
}

TEST_F(SkyGLTest, CubeMapMatchesTheCpuModelOnEveryTexel) {
  gl::ShaderLibrary shaders(logger());
  const int n = 32;
  gl::Sky sky(shaders, logger(), n);
  ASSERT_TRUE(sky.ok()) << captured.dump();
  const SkyModelDesc desc{.sun_elevation_deg = 25, .sun_azimuth_deg = 120, .turbidity = 3};
  EXPECT_TRUE(sky.update(desc));
  EXPECT_FALSE(sky.update(desc)) << "unchanged sky must not re-render";
  std::vector<float> texels(static_cast<size_t>(n) * n * 4 * 6);
  glGetTextureImage(sky.cubemap().id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(texels.size() * sizeof(float)),
                    texels.data());
  const PreethamSky& cpu = sky.model();
  double max_rel = 0;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const float* p = &texels[((static_cast<size_t>(f) * n + j) * n + i) * 4];
        const glm::dvec3 want = cpu.radiance(texel_direction(f, i, j, n));
        for (int c = 0; c < 3; ++c) {
          const double rel = std::abs(static_cast<double>(p[c]) - want[c]) / std::max(want[c], 0.05);
          max_rel = std::max(max_rel, rel);
        }
      }
  std::printf("[ measure  ] GPU vs CPU sky, max relative difference %.4f over %d texels\n", max_rel, 6 * n * n);
  EXPECT_LT(max_rel, 0.02);  // half floats (~0.1 %) and float vs double transcendental functions
  EXPECT_EQ(sky.mip_levels(), 6);
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(SkyGLTest, SkyboxShowsABlueZenithAHazyHorizonAndTheSunDisc) {
  gl::ShaderLibrary shaders(logger());
  gl::Sky sky(shaders, logger(), 64);
  sky.update({.sun_elevation_deg = 30, .sun_azimuth_deg = 180, .turbidity = 2.5});
  auto rt = gl::RenderTarget::create(96, 96, logger());
  ASSERT_TRUE(rt.ok());
  rt->bind();
  auto shoot = [&](const glm::vec3& dir, float exposure = 0.06f) {
    const Camera cam = Camera::look_at({0, 0, 0}, dir, 20.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);  // the sky fills what is at the far plane
    sky.draw(cam.view(), cam.projection(1.0f), {.exposure = exposure});
    return read_render_target(*rt);
  };
  auto centre = [](const Rgba8Image& img) {
    const uint8_t* p = &img.pixels[(48 * 96 + 48) * 4];
    return glm::ivec3(p[0], p[1], p[2]);
  };
  const glm::ivec3 zenith = centre(shoot({0.001f, 1, 0}));
  const glm::ivec3 horizon = centre(shoot({0, 0.03f, -1}));  // north, away from the sun
  // The sun at a tenth of the exposure, so the bright aureole does not saturate.
  const Rgba8Image sun_img = shoot(glm::vec3(sun_direction(30, 180)), 0.006f);
  const glm::ivec3 sun = centre(sun_img);
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/sky_sun.png", sun_img);
  std::printf("[ measure  ] zenith %d,%d,%d horizon %d,%d,%d sun %d,%d,%d\n", zenith.r, zenith.g, zenith.b, horizon.r,
              horizon.g, horizon.b, sun.r, sun.g, sun.b);
  EXPECT_GT(zenith.b, zenith.r + 50);                                            // deep blue zenith
  EXPECT_GT(horizon.r + horizon.g + horizon.b, zenith.r + zenith.g + zenith.b);  // brighter horizon
  EXPECT_LT(horizon.b - horizon.r, zenith.b - zenith.r);                         // and hazier (less saturated)
  EXPECT_GT(std::min({sun.r, sun.g, sun.b}), 240);                               // the disc is white-hot
  // 10 pixels (2 degrees) from the centre: off the disc, much darker.
  const uint8_t* off = &sun_img.pixels[(48 * 96 + 58) * 4];
  std::printf("[ measure  ] 2 degrees from the sun %d,%d,%d\n", off[0], off[1], off[2]);
  EXPECT_LT(3 * (off[0] + off[1] + off[2]), 2 * (sun.r + sun.g + sun.b));  // measured 418 vs 765
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(SkyGLTest, LowSunWarmsTheHorizonAroundIt) {
  gl::ShaderLibrary shaders(logger());
  gl::Sky sky(shaders, logger(), 32);
  sky.update({.sun_elevation_deg = 3, .sun_azimuth_deg = 90, .turbidity = 3});
  // The +X face (east) holds the sun; read its centre row near the horizon.
  std::vector<float> face(32 * 32 * 4 * 6);
  glGetTextureImage(sky.cubemap().id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(face.size() * sizeof(float)),
                    face.data());
  const float* east = &face[(15 * 32 + 16) * 4];             // just above the horizon, east
  const float* west = &face[((1 * 32 + 15) * 32 + 16) * 4];  // -X face, same place
  EXPECT_GT(east[0], east[2]) << "warm near a low sun";
  EXPECT_GT(east[0] + east[1] + east[2], 2.0f * (west[0] + west[1] + west[2]));
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
