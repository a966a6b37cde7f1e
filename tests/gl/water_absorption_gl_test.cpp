// The water's absorption measured on images (marea/water_optics.hpp,
// common/water_column.glsl): an engine draws a white plate lying flat at
// depth z under the lake's still surface (ripple 0) and the lake is drawn
// over it with the engine's colour and depth (FrameTarget's scene
// textures), seen straight down from 5 m. Per channel the centre pixels
// must match the prediction
//
//   L = F_v L_sky + (1 - F_v) [ L_plate t_in exp(-c (z + z / mu_s)) + L_body (1 - exp(-c z)) ]
//
//   F_v      Fresnel reflectance at normal incidence, ((n - 1) / (n + 1))^2 (Schlick at cos 1)
//   L_sky    the zenith sky the surface mirrors (the Preetham model the sky cube map is made from)
//   t_in     E_d(0-) / E_d(0+), the Fresnel share of the sun and sky that enters the water
//   mu_s     cosine of the refracted sun's angle, sqrt(1 - (cos(elev) / n)^2)
//   c        beam attenuation a + b of the water (Pope & Fry's pure water plus turbidity 1)
//   L_body   the deep body's radiance r_rs E_d(0-) / n^2 (Gordon et al. 1988)
//
// within 5% over three depths, and the plate's own share (white minus
// black plate, the Beer-Lambert term alone) within 5% as well. Then the
// soft edge: a black plate sunk from 1 mm to 10 cm under the lake and under
// the flat ocean fades the water in smoothly (common/water_edge.glsl).
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/frame_constants.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/optics.hpp"
#include "marea/sky_model.hpp"
#include "marea/water_optics.hpp"

namespace marea::test {
namespace {

constexpr int kW = 48, kH = 48;
constexpr float kSunElevationDeg = 60.0f, kSunAzimuthDeg = 200.0f, kAirTurbidity = 2.5f;
constexpr float kWaterTurbidity = 1.0f;

// Copies of the engine's colour and depth, what FrameTarget's scene textures name.
class SceneCopy {
 public:
  SceneCopy() {
    glCreateTextures(GL_TEXTURE_2D, 1, &colour_);
    glTextureStorage2D(colour_, 1, GL_RGBA16F, kW, kH);
    glCreateTextures(GL_TEXTURE_2D, 1, &depth_);
    glTextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, kW, kH);
    glCreateFramebuffers(1, &fbo_);
    glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, colour_, 0);
    glNamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, depth_, 0);
  }
  ~SceneCopy() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteTextures(1, &colour_);
    glDeleteTextures(1, &depth_);
  }
  SceneCopy(const SceneCopy&) = delete;
  SceneCopy& operator=(const SceneCopy&) = delete;
  void copy_from(const EngineTarget& t) const {
    glBlitNamedFramebuffer(t.fbo(), fbo_, 0, 0, kW, kH, 0, 0, kW, kH, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                           GL_NEAREST);
  }
  gl::TextureRef colour() const { return {colour_, GL_TEXTURE_2D}; }
  gl::TextureRef depth() const { return {depth_, GL_TEXTURE_2D}; }

 private:
  GLuint colour_ = 0, depth_ = 0, fbo_ = 0;
};

// Straight down from 5 m over the lake's middle (6 m deep), a narrow view:
// the centre pixels see the surface within a degree of normal incidence.
FrameView view() {
  FrameView v;
  v.eye = {0.0f, 5.0f, 0.0f};
  v.view = glm::lookAt(v.eye, glm::vec3(0.0f), glm::vec3(0, 0, -1));  // up: north, the view is along -Y
  v.projection = glm::perspective(glm::radians(20.0f), 1.0f, 0.1f, 1000.0f);
  return v;
}

// The mean colour of the centre 6 x 6 pixels after the lake is drawn over
// an engine frame holding a plate of `grey` (linear HDR: 1 is 1 / exposure
// kcd/m^2) 10 x 10 m at depth z.
glm::dvec3 centre_after_lake(gl::LakeRenderer& lake, const gl::LakeSettings& s, EngineTarget& target,
                             const EngineQuads& quads, const SceneCopy& copy, float z, float grey,
                             const std::string& png) {
  const FrameView v = view();
  target.bind();
  glClearColor(0, 0, 0, 1);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  quads.draw(v.projection * v.view,
             {glm::vec3(-5, -z, -5), glm::vec3(5, -z, -5), glm::vec3(-5, -z, 5), glm::vec3(5, -z, 5)},
             glm::vec4(grey, grey, grey, 1), GL_LESS);
  copy.copy_from(target);
  lake.render(v, s, 0.0,
              {.output = gl::OutputEncoding::linear_hdr, .scene_colour = copy.colour(), .scene_depth = copy.depth()});
  if (!png.empty()) target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + png);  // to look at
  const std::vector<float> c = target.read_colour();
  glm::dvec3 sum(0.0);
  for (int y = kH / 2 - 3; y < kH / 2 + 3; ++y)
    for (int x = kW / 2 - 3; x < kW / 2 + 3; ++x) sum += glm::dvec3(glm::vec3(target.colour_at(c, x, y)));
  return sum / 36.0;
}

class WaterAbsorptionGLTest : public GLTest {};

TEST_F(WaterAbsorptionGLTest, AWhitePlateFadesWithDepthAsBeerLambertPredicts) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  EngineTarget target(kW, kH, GL_RGBA16F);
  EngineQuads quads;
  ASSERT_TRUE(target.complete() && quads.ok());
  SceneCopy copy;
  gl::LakeSettings s;
  s.sky = SkyKind::preetham;  // the prediction below lights the plate with a PreethamSky
  s.sun_elevation_deg = kSunElevationDeg;
  s.sun_azimuth_deg = kSunAzimuthDeg;
  s.turbidity = kAirTurbidity;
  s.water_turbidity = kWaterTurbidity;
  s.ripple_strength = 0;  // a still surface: the view ray goes straight down
  s.draw_sky = false;
  s.reflection = gl::ReflectionMode::static_environment;

  // The prediction's terms, from the model and the same sky the lake uses.
  const PreethamSky sky({.sun_elevation_deg = kSunElevationDeg,
                         .sun_azimuth_deg = kSunAzimuthDeg,
                         .turbidity = kAirTurbidity,
                         .ground_albedo = 0.2});
  const double n = s.ior, exposure = gl::detail::kLakeBaseExposure * s.exposure;
  const optics::WaterOptics water = *optics::water_optics({.turbidity = kWaterTurbidity});
  const optics::Downwelling down{.sun_irradiance = sky.sun_irradiance(),
                                 .sun_cos = sky.sun_direction().y,
                                 .sky_irradiance = sky.sky_irradiance(),
                                 .ior = n};
  const double t_in = optics::downwelling_transmittance(down).g;
  const glm::dvec3 l_body = optics::body_radiance(water, down) * exposure;  // in the image's units
  const glm::dvec3 c = water.extinction_per_m;
  const double f_v = optics::fresnel_f0(1.0, n);
  const double sin_s = std::cos(glm::radians(static_cast<double>(kSunElevationDeg))) / n;
  const double mu_s = std::sqrt(1.0 - sin_s * sin_s);

  const glm::dvec3 mirrored = f_v * sky.sky_radiance(glm::dvec3(0, 1, 0)) * exposure;  // F_v L_sky
  for (float z : {0.5f, 1.5f, 3.0f}) {
    const std::string tag = std::to_string(static_cast<int>(z * 10));
    const glm::dvec3 white =
        centre_after_lake(lake, s, target, quads, copy, z, 1.0f, "water_absorption_" + tag + ".png");
    const glm::dvec3 black = centre_after_lake(lake, s, target, quads, copy, z, 0.0f, "");
    const double zd = z;
    for (int i = 0; i < 3; ++i) {
      const double plate = t_in * std::exp(-c[i] * (zd + zd / mu_s));  // L_plate = 1
      const double body = l_body[i] * (1.0 - std::exp(-c[i] * zd));
      const double predicted = mirrored[i] + (1.0 - f_v) * (plate + body);
      const double share = (1.0 - f_v) * plate;
      RecordProperty("z" + tag + "_ch" + std::to_string(i) + "_measured", std::to_string(white[i]));
      RecordProperty("z" + tag + "_ch" + std::to_string(i) + "_predicted", std::to_string(predicted));
      EXPECT_NEAR(white[i], predicted, 0.05 * predicted) << "z " << z << " m, channel " << i;
      EXPECT_NEAR(white[i] - black[i], share, 0.05 * share)
          << "z " << z << " m, channel " << i << ": the plate's share";
      std::printf("z %.1f m ch %d: measured %.5f predicted %.5f (plate share %.5f vs %.5f)\n", zd, i, white[i],
                  predicted, white[i] - black[i], share);
    }
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

// The shore's soft edge (shaders/lake/shore.glsl): where the caller's
// black plate lies only millimetres under the surface the water fades into
// it, no hard line: from 1 mm to 10 cm of water the centre pixel goes from
// the plate's own colour to the water's (the mirrored sky) in steps of at
// most 30% of that change per centimetre (a smoothstep over 6 cm climbs at
// most 25% per cm); the change is all but complete by 6 cm.
TEST_F(WaterAbsorptionGLTest, TheWatersEdgeFadesIntoWhatLiesUnderIt) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  EngineTarget target(kW, kH, GL_RGBA16F);
  EngineQuads quads;
  ASSERT_TRUE(target.complete() && quads.ok());
  SceneCopy copy;
  gl::LakeSettings s;
  s.sun_elevation_deg = kSunElevationDeg;
  s.water_turbidity = kWaterTurbidity;
  s.ripple_strength = 0;
  s.draw_sky = false;
  s.reflection = gl::ReflectionMode::static_environment;
  std::vector<double> g;  // green, the brightest channel of the mirrored sky here
  for (int mm = 1; mm <= 101; mm += 10)
    g.push_back(centre_after_lake(lake, s, target, quads, copy, static_cast<float>(mm) / 1000.0f, 0.0f, "").g);
  const double full = g.back() - g.front();
  EXPECT_GT(full, 0.0) << "the water shows more than the black plate";
  EXPECT_LT(g.front(), 0.05 * g.back()) << "at 1 mm the plate shows almost bare";
  for (size_t i = 1; i < g.size(); ++i) {
    EXPECT_LT(std::abs(g[i] - g[i - 1]), 0.3 * full)
        << "a jump between " << (i - 1) * 10 + 1 << " and " << i * 10 + 1 << " mm";
    EXPECT_GE(g[i], g[i - 1] - 1e-4 * full) << "the fade is monotonic";
  }
  // Faded in by 6 cm (71 mm here); past it only the water's own light still
  // grows with depth (L_body (1 - exp(-c z)), ~2% of the change per 3 cm).
  EXPECT_NEAR(g[7], g.back(), 0.05 * full);
  MAREA_VERIFY_NO_GL_ERROR();
}

// The same soft edge on the sea (common/water_edge.glsl): where the
// caller's black plate lies 1 mm under the flat ocean the water is all but
// invisible, and its colour grows monotonically to the sea's own by 7 cm.
TEST_F(WaterAbsorptionGLTest, TheSeaFadesIntoAnObjectJustUnderIt) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation flat;
  EngineTarget target(kW, kH, GL_RGBA16F);
  EngineQuads quads;
  ASSERT_TRUE(target.complete() && quads.ok());
  SceneCopy copy;
  gl::OceanRenderSettings s;
  s.aerial_perspective = false;
  const FrameView v = view();
  std::vector<double> g;
  for (int mm : {1, 11, 21, 31, 41, 51, 61, 71, 101}) {
    const float z = static_cast<float>(mm) / 1000.0f;
    target.bind();
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    quads.draw(v.projection * v.view,
               {glm::vec3(-5, -z, -5), glm::vec3(5, -z, -5), glm::vec3(-5, -z, 5), glm::vec3(5, -z, 5)},
               glm::vec4(0, 0, 0, 1), GL_LESS);
    copy.copy_from(target);
    ocean.render(v, s, flat, 0.0,
                 {.output = gl::OutputEncoding::linear_hdr, .scene_colour = copy.colour(), .scene_depth = copy.depth()});
    const std::vector<float> c = target.read_colour();
    double sum = 0;
    for (int y = kH / 2 - 3; y < kH / 2 + 3; ++y)
      for (int x = kW / 2 - 3; x < kW / 2 + 3; ++x) sum += static_cast<double>(target.colour_at(c, x, y).b);
    g.push_back(sum / 36.0);  // blue, the sea's brightest channel
  }
  const double full = g.back() - g.front();
  EXPECT_GT(full, 0.0);
  EXPECT_LT(g.front(), 0.05 * g.back()) << "at 1 mm the plate shows almost bare";
  for (size_t i = 1; i < g.size(); ++i) {
    EXPECT_LT(std::abs(g[i] - g[i - 1]), 0.3 * full) << i;
    EXPECT_GE(g[i], g[i - 1] - 1e-4 * full) << i;
  }
  EXPECT_NEAR(g[7], g.back(), 0.05 * full);
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
