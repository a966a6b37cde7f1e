// Wind gusts on screen (marea/gl/gust_layer.hpp): a GustField uploaded
// over a world rectangle and handed to the ocean and the lake. Measured on
// the images, against the renders without gusts:
//   * where the gust texture is strong (Cox & Munk's excess at least half
//     its peak) the water's radiance changes by a measured amount;
//   * where the texture is exactly zero around the ground point, and in
//     the sky and on the land, nothing changes, bit for bit;
//   * turning the gusts off again draws what was drawn before them;
// and the texture holds fill_texture's values at its rectangle.
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/gust_layer.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gusts.hpp"

namespace marea::test {
namespace {

constexpr int kW = 320, kH = 180;

// Where pixel (px, py) (GL rows from the bottom) looks at the plane y = 0,
// or nothing (the sky).
std::optional<glm::dvec2> ground_under(const FrameView& v, int px, int py, int w = kW, int h = kH) {
  const glm::dmat4 inv = glm::inverse(glm::dmat4(v.projection) * glm::dmat4(v.view));
  const double nx = 2.0 * (px + 0.5) / w - 1.0, ny = 2.0 * (py + 0.5) / h - 1.0;
  const glm::dvec4 a = inv * glm::dvec4(nx, ny, -1.0, 1.0), b = inv * glm::dvec4(nx, ny, 0.0, 1.0);
  const glm::dvec3 p = glm::dvec3(a) / a.w, q = glm::dvec3(b) / b.w;
  const glm::dvec3 d = q - p;
  if (d.y >= -1e-9) return std::nullopt;
  const double s = -p.y / d.y;
  return glm::dvec2(p.x + s * d.x, p.z + s * d.z);
}

// Linear radiance (mean of RGB) of each pixel.
std::vector<double> radiance(const std::vector<float>& c) {
  std::vector<double> r(c.size() / 4);
  for (size_t p = 0; p < r.size(); ++p) r[p] = static_cast<double>(c[4 * p] + c[4 * p + 1] + c[4 * p + 2]) / 3.0;
  return r;
}

struct GustMeasure {
  double strong_rel = 0;  // mean |with - without| / mean without, over strong pixels
  int strong_pixels = 0;
  double calm_max = 0;  // largest |with - without| over pixels with no gust anywhere near
  int calm_pixels = 0;
  double other_max = 0;  // over pixels that do not see the water (sky, land)
  int other_pixels = 0;
};

// Classifies each pixel by the gust field's excess around its ground point
// (the centre and 8 points `reach_m` away: filtering, the waves' displacement
// and the fade carry the texture that far) and compares the renders.
GustMeasure measure(const FrameView& v, const GustField& g, double t, const std::vector<float>& without,
                    const std::vector<float>& with, const std::function<bool(glm::dvec2)>& on_water, double reach_m) {
  const std::vector<double> a = radiance(without), b = radiance(with);
  double peak = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (auto p = ground_under(v, x, y); p && on_water(*p)) peak = std::max(peak, g.sample(p->x, p->y, t).mss_excess);
  GustMeasure m;
  double strong_diff = 0, strong_base = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const size_t i = static_cast<size_t>(y) * kW + x;
      const double d = std::abs(a[i] - b[i]);
      const std::optional<glm::dvec2> p = ground_under(v, x, y);
      if (!p || !on_water(*p)) {
        m.other_max = std::max(m.other_max, d);
        ++m.other_pixels;
        continue;
      }
      const double e = g.sample(p->x, p->y, t).mss_excess;
      double near = e;
      for (int k = 0; k < 8; ++k) {
        const double ang = k * 0.7853981633974483;
        near = std::max(near, g.sample(p->x + reach_m * std::cos(ang), p->y + reach_m * std::sin(ang), t).mss_excess);
      }
      if (near == 0.0) {
        m.calm_max = std::max(m.calm_max, d);
        ++m.calm_pixels;
      } else if (e >= 0.5 * peak) {
        strong_diff += d;
        strong_base += a[i];
        ++m.strong_pixels;
      }
    }
  m.strong_rel = strong_base > 0 ? strong_diff / strong_base : 0.0;
  std::printf(
      "gusts: peak excess %.4f; %d strong pixels change by %.1f %% on average; %d calm pixels, max |diff| %.3g; "
      "%d others, max |diff| %.3g\n",
      peak, m.strong_pixels, 100 * m.strong_rel, m.calm_pixels, m.calm_max, m.other_pixels, m.other_max);
  return m;
}

// |with - without| / without as a grey PNG (top row first), `full` white:
// relative, so the patches show in the dim sea as well as in the glitter.
void save_diff_png(const std::string& name, const std::vector<float>& a, const std::vector<float>& b, double full) {
  const std::vector<double> ra = radiance(a), rb = radiance(b);
  Rgba8Image img{kW, kH, std::vector<uint8_t>(static_cast<size_t>(kW) * kH * 4, 255)};
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const size_t i = static_cast<size_t>(y) * kW + x;
      const double v = std::clamp(std::abs(ra[i] - rb[i]) / std::max(ra[i], 1e-6) / full, 0.0, 1.0);
      uint8_t* p = &img.pixels[(static_cast<size_t>(kH - 1 - y) * kW + x) * 4];
      p[0] = p[1] = p[2] = static_cast<uint8_t>(std::lround(255 * v));
    }
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name, img);
}

GustField make_gusts(const GustDesc& d) {
  auto g = GustField::create(d);
  EXPECT_TRUE(g.ok());
  return std::move(*g);
}

class GustLayerGLTest : public GLTest {};

TEST_F(GustLayerGLTest, TheTextureHoldsTheFieldOverItsRectangle) {
  const GustField g = make_gusts({.wind_speed_mps = 6, .wind_direction_deg = 45, .size_m = 20, .seed = 2});
  const GustGrid grid{.origin_m = {-40, 10}, .size_m = {80, 80}, .resolution = 32};
  gl::GustLayer layer({.full_precision = true});
  EXPECT_FALSE(layer.uploaded());
  EXPECT_FALSE(layer.gusts().texture) << "no texture before the first upload";
  ASSERT_TRUE(layer.upload(g, grid, 3.0).ok());
  std::vector<float> want;
  ASSERT_TRUE(g.fill_texture(grid, 3.0, want).ok());
  std::vector<float> got(want.size());
  glGetTextureImage(layer.texture().id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(got.size() * 4), got.data());
  EXPECT_EQ(got, want);
  const gl::SurfaceGusts sg = layer.gusts();
  EXPECT_EQ(sg.origin_m, glm::vec2(-40, 10));
  EXPECT_EQ(sg.size_m, glm::vec2(80, 80));
  EXPECT_FLOAT_EQ(sg.fade_m, 20.0f) << "default fade: one patch, at most a quarter of the rectangle";
  EXPECT_FLOAT_EQ(layer.gusts(3.0f).fade_m, 3.0f);
  // Same resolution: same texture; bad grid: an error, the texture kept.
  const unsigned id = layer.texture().id;
  ASSERT_TRUE(layer.upload(g, grid, 4.0).ok());
  EXPECT_EQ(layer.texture().id, id);
  auto bad = layer.upload(g, {.resolution = 0}, 4.0);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().id, "gusts.bad_grid");
  EXPECT_EQ(layer.grid().resolution, 32);
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(GustLayerGLTest, GustPatchesRoughenTheOceanWhereTheyBlowAndNowhereElse) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const SeaPreset sea = sea_preset(SeaPresetId::beaufort4);
  const gl::OceanSimulation sim = preset_simulation(sea, shaders, logger());
  const double t = 20.0;
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 25;
  s.sun_azimuth_deg = 180;
  s.aerial_perspective = false;
  Camera cam;
  cam.position = {0.0f, 12.0f, 0.0f};
  cam.yaw_deg = 180.0f;  // toward the sun: the glitter
  cam.pitch_deg = -14.0f;
  const FrameView view = gl::OceanRenderer::frame_view(cam, static_cast<float>(kW) / kH);
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  auto render = [&] {
    target.bind();
    ocean.render(view, s, sim, t, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    return target.read_colour();
  };
  const std::vector<float> before = render();
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/gust_ocean_without.png");

  // Gusts at the sea's own wind, over 400 m ahead of the camera.
  const GustField g = make_gusts({.wind_speed_mps = sea.ocean_desc(64, 4, 7).spectrum.wind_speed_mps,
                                  .wind_direction_deg = 180,
                                  .strength = 0.4,
                                  .size_m = 30,
                                  .coverage = 0.1,
                                  .seed = 6});
  gl::GustLayer layer;
  ASSERT_TRUE(layer.upload(g, {.origin_m = {-200, 0}, .size_m = {400, 400}, .resolution = 128}, t).ok());
  ocean.set_gusts(layer.gusts(0.0f));
  const std::vector<float> with = render();
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/gust_ocean_with.png");
  save_diff_png("gust_ocean_diff.png", before, with, 0.2);

  // The rectangle starts at z = 0: the camera's near water has none, the
  // texture's texel (6 m) and the waves' displacement carry ~10 m.
  const GustMeasure m = measure(
      view, g, t, before, with, [](glm::dvec2 p) { return p.y > 0 && p.y < 400 && std::abs(p.x) < 200; }, 10.0);
  EXPECT_GT(m.strong_pixels, 200);
  EXPECT_GT(m.calm_pixels, 200);
  EXPECT_GT(m.strong_rel, 0.03) << "inside the patches the sea must change";
  EXPECT_EQ(m.calm_max, 0.0) << "where no gust blows nothing may change";
  ocean.set_gusts({});
  const std::vector<float> after = render();
  EXPECT_EQ(after, before) << "no gusts again: the render before them";
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(GustLayerGLTest, GustPatchesRoughenTheLakesRipplesWhereTheyBlowAndNowhereElse) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  gl::LakeSettings s;
  s.sky = SkyKind::preetham;  // the sky its threshold was measured under (the test is not about the sky)
  s.sun_elevation_deg = 20;
  s.sun_azimuth_deg = 0;  // ahead of a camera looking north (-z)
  s.reflection = gl::ReflectionMode::static_environment;
  // Low over the water (the ripples resolved near the eye), toward the sun.
  Camera cam = Camera::look_at({0.0f, 3.0f, 40.0f}, {0.0f, 0.0f, 22.0f});
  const FrameView view = gl::LakeRenderer::frame_view(cam, static_cast<float>(kW) / kH);
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  const double t = 5.0;
  auto render = [&] {
    target.bind();
    lake.render(view, s, t, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    return target.read_colour();
  };
  const std::vector<float> before = render();
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/gust_lake_without.png");
  const GustField g = make_gusts(
      {.wind_speed_mps = 3, .wind_direction_deg = 37, .strength = 0.6, .size_m = 6, .coverage = 0.15, .seed = 2});
  gl::GustLayer layer;
  ASSERT_TRUE(layer.upload(g, {.origin_m = {-80, -80}, .size_m = {160, 160}, .resolution = 128}, t).ok());
  lake.set_gusts(layer.gusts(0.0f));
  const std::vector<float> with = render();
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/gust_lake_with.png");
  save_diff_png("gust_lake_diff.png", before, with, 0.2);
  // The water: well inside the 75 m shore (the land, the jetty and the
  // rock are not the lake's surface).
  const GustMeasure m = measure(
      view, g, t, before, with, [](glm::dvec2 p) { return std::hypot(p.x, p.y) < 60; }, 3.0);
  EXPECT_GT(m.strong_pixels, 200);
  EXPECT_GT(m.calm_pixels, 200);
  EXPECT_GT(m.strong_rel, 0.03) << "inside the patches the ripples must change";
  EXPECT_EQ(m.calm_max, 0.0) << "where no gust blows nothing may change";
  lake.set_gusts({});
  EXPECT_EQ(render(), before) << "no gusts again: the render before them";
  EXPECT_TRUE(lake.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(GustLayerGLTest, BadGustsAreDroppedAndLoggedOnce) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  const GustField g = make_gusts({});
  gl::GustLayer layer;
  ASSERT_TRUE(layer.upload(g, {.resolution = 8}, 0.0).ok());
  gl::SurfaceGusts bad = layer.gusts();
  bad.size_m = {0.0f, 10.0f};
  lake.set_gusts(bad);
  bad.texture.target = GL_TEXTURE_CUBE_MAP;
  lake.set_gusts(bad);
  EXPECT_EQ(std::count_if(captured.entries.begin(), captured.entries.end(),
                          [](const auto& e) { return e.id == "surface.bad_gusts"; }),
            1);
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test

namespace marea::test {
namespace {

// The picture in docs/interaction.md ("Gusts"): the same sea without and
// with gusts, side by side (build/tests/output/gust_ocean_pair.png), seen
// from 40 m with the sun behind the eye, where the sea is the sky's
// reflection. Measured: inside strong patches the sea is darker (the
// rougher facets hide more of the sky at grazing views), elsewhere the same.
TEST_F(GustLayerGLTest, PatchesReadDarkerAgainstTheSkysReflection) {
  constexpr int w = 480, h = 270;
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const SeaPreset sea = sea_preset(SeaPresetId::beaufort4);
  const gl::OceanSimulation sim = preset_simulation(sea, shaders, logger());
  const double t = 20.0;
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 10;
  s.sun_azimuth_deg = 180;
  Camera cam;
  cam.position = {0.0f, 40.0f, 0.0f};
  cam.yaw_deg = 0.0f;  // north, the sun behind
  cam.pitch_deg = -12.0f;
  // F = 1.5 at a lone patch's peak: a strong gust, as in gusty light airs.
  const GustField g = make_gusts({.wind_speed_mps = sea.ocean_desc(64, 4, 7).spectrum.wind_speed_mps,
                                  .wind_direction_deg = 0,
                                  .strength = 0.5,
                                  .size_m = 40,
                                  .coverage = 0.3,
                                  .seed = 3});
  gl::GustLayer layer;
  ASSERT_TRUE(layer.upload(g, {.origin_m = {-1024, -1024}, .size_m = {2048, 2048}, .resolution = 512}, t).ok());
  Rgba8Image pair{2 * w, h, std::vector<uint8_t>(static_cast<size_t>(2 * w) * h * 4, 255)};
  Rgba8Image img[2];
  for (int k = 0; k < 2; ++k) {
    ocean.set_gusts(k ? layer.gusts() : gl::SurfaceGusts{});
    img[k] = render_ocean_image(ocean, cam, s, sim, t, w, h, logger());
    ASSERT_EQ(img[k].width, w);
    for (int y = 0; y < h; ++y)
      std::copy_n(&img[k].pixels[static_cast<size_t>(y) * w * 4], w * 4,
                  &pair.pixels[(static_cast<size_t>(y) * 2 * w + static_cast<size_t>(k) * w) * 4]);
  }
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/gust_ocean_pair.png", pair);
  // Pixels by the gust under them (read_render_target's rows are top first).
  const FrameView view = gl::OceanRenderer::frame_view(cam, static_cast<float>(w) / h);
  double peak = 0;
  std::vector<double> excess(static_cast<size_t>(w) * h, -1.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      // Grazing views (beyond 150 m: over 75 deg from the normal), inside the rectangle.
      if (auto p = ground_under(view, x, h - 1 - y, w, h);
          p && std::hypot(p->x, p->y) > 150 && std::hypot(p->x, p->y) < 1000) {
        const double e = g.sample(p->x, p->y, t).mss_excess;
        excess[static_cast<size_t>(y) * w + x] = e;
        peak = std::max(peak, e);
      }
  double strong[2] = {0, 0}, calm[2] = {0, 0};
  int n_strong = 0, n_calm = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double e = excess[static_cast<size_t>(y) * w + x];
      if (e == 0.0) {
        for (int k = 0; k < 2; ++k) calm[k] += luma(img[k], x, y);
        ++n_calm;
      }
      if (e < 0.5 * peak) continue;
      for (int k = 0; k < 2; ++k) strong[k] += luma(img[k], x, y);
      ++n_strong;
    }
  ASSERT_GT(n_strong, 500);
  const double ratio = strong[1] / strong[0];
  std::printf("strong patches (%d pixels): mean luma %.1f with gusts, %.1f without (x%.3f)\n", n_strong,
              strong[1] / n_strong, strong[0] / n_strong, ratio);
  EXPECT_LT(ratio, 0.97) << "gust patches must read darker against the sky's reflection";
  // Between the patches (no gust at the ground point; its neighbours may
  // still reach it through the texture's filtering): the same, on average.
  ASSERT_GT(n_calm, 500);
  std::printf("between the patches (%d pixels): x%.4f\n", n_calm, calm[1] / calm[0]);
  EXPECT_NEAR(calm[1] / calm[0], 1.0, 0.005);
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
