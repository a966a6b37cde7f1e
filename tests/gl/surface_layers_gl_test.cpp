// Extra displacement layers (marea/gl/surface_inputs.hpp) on the ocean and
// the lake: a Gaussian mound with its analytic slopes over a world
// rectangle, seen from straight above. Measured: the drawn surface rises by
// the mound's height (from the depth buffer), the shading changes inside
// the rectangle and nowhere outside it, the fade leaves no seam at the
// edge, and bad layers are refused with a message.
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/surface_inputs.hpp"

namespace marea::test {
namespace {

constexpr float kAmplitude = 2.0f;  // m
constexpr float kSigma = 3.0f;      // m
constexpr float kHalf = 12.0f;      // the layer spans [-12, 12]^2 m
constexpr float kFade = 3.0f;       // m
constexpr int kTexels = 64;

// eta = A exp(-r^2 / (2 s^2)) centred on the origin; slopes analytic.
struct MoundTextures {
  GLuint displacement = 0, slopes = 0;
  MoundTextures() {
    std::vector<float> d(static_cast<size_t>(kTexels) * kTexels * 4), s(static_cast<size_t>(kTexels) * kTexels * 2);
    for (int j = 0; j < kTexels; ++j)
      for (int i = 0; i < kTexels; ++i) {
        const float x = -kHalf + (static_cast<float>(i) + 0.5f) * 2 * kHalf / kTexels;
        const float z = -kHalf + (static_cast<float>(j) + 0.5f) * 2 * kHalf / kTexels;
        const float eta = kAmplitude * std::exp(-(x * x + z * z) / (2 * kSigma * kSigma));
        const size_t k = static_cast<size_t>(j) * kTexels + static_cast<size_t>(i);
        d[k * 4 + 1] = eta;
        s[k * 2 + 0] = -x / (kSigma * kSigma) * eta;
        s[k * 2 + 1] = -z / (kSigma * kSigma) * eta;
      }
    displacement = make(GL_RGBA32F, GL_RGBA, d.data());
    slopes = make(GL_RG32F, GL_RG, s.data());
  }
  ~MoundTextures() {
    glDeleteTextures(1, &displacement);
    glDeleteTextures(1, &slopes);
  }
  MoundTextures(const MoundTextures&) = delete;
  MoundTextures& operator=(const MoundTextures&) = delete;
  static GLuint make(GLenum internal, GLenum format, const float* data) {
    GLuint t = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &t);
    glTextureStorage2D(t, 1, internal, kTexels, kTexels);
    glTextureSubImage2D(t, 0, 0, 0, kTexels, kTexels, format, GL_FLOAT, data);
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
  }
  gl::SurfaceLayer layer() const {
    return {.displacement = {displacement, GL_TEXTURE_2D},
            .slopes = {slopes, GL_TEXTURE_2D},
            .origin_m = {-kHalf, -kHalf},
            .size_m = {2 * kHalf, 2 * kHalf},
            .fade_m = kFade,
            .weight = 1.0f};
  }
};

// Straight down from 40 m over the origin, 60 degrees: the view spans
// about +-23 m, the layer +-12 m.
constexpr int kW = 96, kH = 96;
constexpr float kEyeHeight = 40.0f;
FrameView top_view() {
  FrameView v;
  v.eye = {0.0f, kEyeHeight, 0.0f};
  v.view = glm::lookAt(v.eye, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f));
  v.projection = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 500.0f);
  return v;
}
// World (x, z) under pixel (x, y), GL rows from the bottom, on the plane y = 0.
glm::vec2 ground_under(int px, int py) {
  const float t = std::tan(glm::radians(30.0f));
  const float nx = (2.0f * (static_cast<float>(px) + 0.5f) / kW - 1.0f) * t;
  const float ny = (2.0f * (static_cast<float>(py) + 0.5f) / kH - 1.0f) * t;
  return {nx * kEyeHeight, -ny * kEyeHeight};
}
// Height of the surface drawn at the centre pixel, from the depth buffer.
float height_at_centre(const std::vector<float>& depth, const EngineTarget& t) {
  const float d = t.depth_at(depth, kW / 2, kH / 2);
  const FrameView v = top_view();
  const glm::vec3 p = glm::unProject(glm::vec3(kW / 2 + 0.5f, kH / 2 + 0.5f, d), v.view, v.projection,
                                     glm::vec4(0, 0, kW, kH));
  return p.y;
}

struct Diff {
  double inside = 0, edge_band = 0, outside = 0;  // mean |a - b| (linear radiance) per region
};
Diff region_diff(const std::vector<float>& a, const std::vector<float>& b, const EngineTarget& t) {
  double sum[3] = {0, 0, 0};
  int n[3] = {0, 0, 0};
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::vec2 g = ground_under(x, y);
      const float e = std::max(std::abs(g.x), std::abs(g.y));  // Chebyshev distance from the centre
      int region = -1;
      if (e < 4.0f) region = 0;                                   // on the mound
      else if (e > kHalf - 0.5f * kFade && e < kHalf - 0.1f) region = 1;  // the fade's outer half
      else if (e > kHalf + 1.5f) region = 2;                      // well outside the layer
      if (region < 0) continue;
      const glm::vec4 ca = t.colour_at(a, x, y), cb = t.colour_at(b, x, y);
      sum[region] += static_cast<double>(std::abs(ca.r - cb.r) + std::abs(ca.g - cb.g) + std::abs(ca.b - cb.b)) / 3.0;
      ++n[region];
    }
  return {sum[0] / std::max(n[0], 1), sum[1] / std::max(n[1], 1), sum[2] / std::max(n[2], 1)};
}

class SurfaceLayersGLTest : public GLTest {};

TEST_F(SurfaceLayersGLTest, AMoundLayerRaisesAndShadesTheOceanInsideItsRectangleOnly) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation flat;  // no cascades: only the layer shapes the sea
  MoundTextures mound;
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 35;
  s.foam = false;
  s.aerial_perspective = false;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  auto render = [&](const gl::SurfaceInputs& surface, gl::OceanFrameStats* stats = nullptr) {
    target.bind();
    const gl::OceanFrameStats st = ocean.render(top_view(), s, surface, 0.0,
                                                {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    if (stats) *stats = st;
    return std::pair(target.read_colour(), target.read_depth());
  };
  const auto [plain, plain_depth] = render(flat);
  gl::OceanFrameStats stats;
  const auto [mounded, mounded_depth] = render(gl::LayeredSurface(flat, {mound.layer()}), &stats);
  EXPECT_EQ(stats.surface_layers, 1);
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/surface_layer_ocean.png");  // to look at
  EXPECT_NEAR(height_at_centre(plain_depth, target), 0.0f, 0.05f);
  EXPECT_NEAR(height_at_centre(mounded_depth, target), kAmplitude, 0.1f);
  const Diff d = region_diff(plain, mounded, target);
  RecordProperty("ocean_inside", std::to_string(d.inside));
  EXPECT_GT(d.inside, 1e-3) << "the mound's slopes change the reflection";
  EXPECT_EQ(d.outside, 0.0) << "nothing changes outside the layer";
  EXPECT_LT(d.edge_band, 0.1 * d.inside) << "the fade leaves no seam: inside " << d.inside << ", edge " << d.edge_band;
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(SurfaceLayersGLTest, AMoundLayerRaisesAndShadesTheLake) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  MoundTextures mound;
  gl::LakeSettings s;
  s.ripple_strength = 0;
  s.reflection = gl::ReflectionMode::static_environment;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  auto render = [&](gl::FrameStats* stats = nullptr) {
    target.bind();
    const gl::FrameStats st =
        lake.render(top_view(), s, 0.0, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    if (stats) *stats = st;
    return std::pair(target.read_colour(), target.read_depth());
  };
  const auto [plain, plain_depth] = render();
  lake.set_surface_layers({mound.layer()});
  gl::FrameStats stats;
  const auto [mounded, mounded_depth] = render(&stats);
  EXPECT_EQ(stats.surface_layers, 1);
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/surface_layer_lake.png");
  // The lake's grid is coarse (96 vertices over 1.7 lake radii each way,
  // about 2.7 m here), but under its first layer it is refined to the
  // layer's texel (src/gl/lake_layer_patch.hpp): what is drawn at the
  // centre is the mound as its texture holds it -- bilinear between the
  // texel centres at +-t/2 (t = 0.375 m), the patch's cells no wider than t.
  // (On the coarse grid alone it read 1.637 m, the mound at its four grid
  // vertices.)
  const double t = 2.0 * static_cast<double>(kHalf) / kTexels;
  auto mound_at = [](double x, double z) {
    const double a = kAmplitude, sigma = kSigma;
    return a * std::exp(-(x * x + z * z) / (2.0 * sigma * sigma));
  };
  const double expected = mound_at(0.5 * t, 0.5 * t);
  EXPECT_NEAR(height_at_centre(plain_depth, target), 0.0f, 0.05f);
  EXPECT_NEAR(static_cast<double>(height_at_centre(mounded_depth, target)), expected, 0.02) << "texel " << t << " m";
  const Diff d = region_diff(plain, mounded, target);
  EXPECT_GT(d.inside, 1e-3);
  // Outside, only float rounding: with layers the Fresnel term is computed
  // per pixel instead of interpolated from the vertices.
  EXPECT_LT(d.outside, 1e-5);
  EXPECT_LT(d.edge_band, 0.1 * d.inside) << "inside " << d.inside << ", edge " << d.edge_band;
  // Removing the layers gives the plain lake back.
  lake.set_surface_layers({});
  const auto [again, again_depth] = render();
  EXPECT_EQ(region_diff(plain, again, target).inside, 0.0);
  EXPECT_EQ(region_diff(plain, again, target).outside, 0.0);
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(SurfaceLayersGLTest, BadLayersAreRefusedWithAReason) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  MoundTextures mound;
  gl::SurfaceLayer wrong_target = mound.layer();
  wrong_target.displacement.target = GL_TEXTURE_2D_ARRAY;
  gl::SurfaceLayer empty_rect = mound.layer();
  empty_rect.size_m = {0.0f, 10.0f};
  gl::SurfaceLayer nan_origin = mound.layer();
  nan_origin.origin_m.x = std::nanf("");
  for (const gl::SurfaceLayer& bad : {wrong_target, empty_rect, nan_origin}) {
    captured.entries.clear();
    gl::LakeRenderer fresh(shaders, logger(), small_lake_scene());
    fresh.set_surface_layers({bad});
    EXPECT_TRUE(captured.has("surface.bad_layer")) << captured.dump();
  }
  // More than kMaxSurfaceLayers: the first ones are drawn, the rest said once.
  captured.entries.clear();
  lake.set_surface_layers({mound.layer(), mound.layer(), mound.layer()});
  EXPECT_TRUE(captured.has("surface.too_many_layers")) << captured.dump();
  EngineTarget target(32, 32, GL_RGBA8);
  target.bind();
  const gl::FrameStats st = lake.render(top_view(), gl::LakeSettings{}, 0.0, {.clear = gl::ClearMode::all});
  EXPECT_EQ(st.surface_layers, gl::kMaxSurfaceLayers);
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
