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

// Both models: the physical sky's cube program samples the sky-view LUT the
// CPU computed, as AtmosphereSky::radiance does; Preetham's evaluates the fit.
TEST_F(SkyGLTest, CubeMapMatchesTheCpuModelOnEveryTexel) {
  for (const SkyKind kind : {SkyKind::physical, SkyKind::preetham}) {
  SCOPED_TRACE(to_string(kind));
  gl::ShaderLibrary shaders(logger());
  const int n = 32;
  gl::Sky sky(shaders, logger(), n);
  ASSERT_TRUE(sky.ok()) << captured.dump();
  const SkyModelDesc desc{.sun_elevation_deg = 25, .sun_azimuth_deg = 120, .turbidity = 3, .kind = kind};
  EXPECT_TRUE(sky.update(desc));
  EXPECT_FALSE(sky.update(desc)) << "unchanged sky must not re-render";
  EXPECT_EQ(sky.model().kind(), kind);
  std::vector<float> texels(static_cast<size_t>(n) * n * 4 * 6);
  glGetTextureImage(sky.cubemap().id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(texels.size() * sizeof(float)),
                    texels.data());
  const SkyModel& cpu = sky.model();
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
  std::printf("[ measure  ] GPU vs CPU %s sky, max relative difference %.4f over %d texels\n", to_string(kind), max_rel,
              6 * n * n);
  EXPECT_LT(max_rel, 0.02);  // half floats (~0.1 %), float vs double functions, the GPU's bilinear weights
  EXPECT_EQ(sky.mip_levels(), 6);
  MAREA_VERIFY_NO_GL_ERROR();
  }
}

TEST_F(SkyGLTest, ChangingTheModelReRendersTheCubeMap) {
  gl::ShaderLibrary shaders(logger());
  gl::Sky sky(shaders, logger(), 16);
  SkyModelDesc desc{.sun_elevation_deg = 40, .kind = SkyKind::physical};
  EXPECT_TRUE(sky.update(desc));
  std::vector<float> a(16 * 16 * 4 * 6), b(a.size());
  glGetTextureImage(sky.cubemap().id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(a.size() * sizeof(float)), a.data());
  desc.kind = SkyKind::preetham;
  EXPECT_TRUE(sky.update(desc)) << "another model is another sky";
  EXPECT_EQ(sky.model().kind(), SkyKind::preetham);
  glGetTextureImage(sky.cubemap().id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(b.size() * sizeof(float)), b.data());
  EXPECT_NE(a, b);
  MAREA_VERIFY_NO_GL_ERROR();
}

// The physical sky's disc is the real sun's size with Neckel & Labs' limb
// darkening per channel: seen through a 1.2 degree lens (~6200 px per
// radian), the ratio of a pixel at a fraction r of the disc's radius to
// the centre pixel is mu^alpha, mu = sqrt(1 - r^2), in each channel.
TEST_F(SkyGLTest, SunDiscDarkensTowardItsLimbPerChannel) {
  gl::ShaderLibrary shaders(logger());
  gl::Sky sky(shaders, logger(), 32);
  sky.update({.sun_elevation_deg = 30, .sun_azimuth_deg = 180, .turbidity = 2.5});
  const SunDisc disc = sky.model().sun_disc();
  ASSERT_NEAR(disc.radius_deg, 0.2666, 1e-4);
  constexpr int kSize = 129;
  constexpr float kFovDeg = 1.2f;
  auto rt = gl::RenderTarget::create(kSize, kSize, logger(), gl::RenderTargetFormat::rgba32f);
  ASSERT_TRUE(rt.ok());
  rt->bind();
  const glm::vec3 sun(sky.model().sun_direction());
  const Camera cam = Camera::look_at({0, 0, 0}, sun, kFovDeg);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  sky.draw(cam.view(), cam.projection(1.0f), {.display = false});
  const std::vector<float> px = rt->read_rgba32f();
  const int c = kSize / 2;
  auto at = [&](int dx) {  // along the centre row
    const float* p = &px[(static_cast<size_t>(c) * kSize + static_cast<size_t>(c + dx)) * 4];
    return glm::dvec3(p[0], p[1], p[2]);
  };
  const double focal_px = 0.5 * kSize / std::tan(glm::radians(0.5 * static_cast<double>(kFovDeg)));
  const glm::dvec3 centre = at(0);
  ASSERT_GT(centre.g, 1000.0) << "the disc is far brighter than any sky";
  for (const int dx : {6, 12, 18, 23}) {  // r = 0.21, 0.42, 0.63, 0.80 (inside the edge's antialiasing at 0.85)
    const double r = std::atan(dx / focal_px) / glm::radians(disc.radius_deg);
    const glm::dvec3 want = limb_darkening(disc, std::sqrt(1.0 - r * r));
    const glm::dvec3 got = at(dx) / centre;
    std::printf("[ measure  ] r = %.3f: I/I(1) %.4f %.4f %.4f, law %.4f %.4f %.4f\n", r, got.r, got.g, got.b, want.r,
                want.g, want.b);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(got[ch], want[ch], 0.02 * want[ch]) << "channel " << ch << " r " << r;
  }
  // Redder limb: the blue channel darkens most (alpha 0.652 vs 0.397).
  EXPECT_LT(at(23).b / centre.b, at(23).r / centre.r);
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
  // 10 pixels (2 degrees) from the centre: off the disc, in the aureole
  // (bright in the physical sky: aerosols scatter forward), far darker in
  // linear radiance than the disc.
  auto hdr = gl::RenderTarget::create(96, 96, logger(), gl::RenderTargetFormat::rgba32f);
  ASSERT_TRUE(hdr.ok());
  hdr->bind();
  const Camera cam = Camera::look_at({0, 0, 0}, glm::vec3(sun_direction(30, 180)), 20.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  sky.draw(cam.view(), cam.projection(1.0f), {.display = false});
  const std::vector<float> px = hdr->read_rgba32f();
  const double disc = px[(48 * 96 + 48) * 4 + 1], off = px[(48 * 96 + 58) * 4 + 1];
  std::printf("[ measure  ] green radiance at the sun %.0f, 2 degrees from it %.0f kcd/m^2\n", disc, off);
  EXPECT_LT(off, 0.2 * disc);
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
