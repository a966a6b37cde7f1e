// Caustics (marea/gl/caustics.hpp) over a flat bed, read back from the
// caustics texture. Measured: the mean irradiance over the inner square
// equals the flat surface's within 2% at every ripple strength (the
// refracted beams keep their flux), a mirror surface gives 1 everywhere,
// the contrast (std / mean) grows with the ripple strength, the brightest
// texels are many times the mean (focused lines), and the sun below the
// horizon draws nothing.
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <stb/stb_image_write.h>

#include "gl/gl_test_support.hpp"
#include "marea/gl/caustics.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/scene.hpp"
#include "gl/underwater.hpp"  // channel_ior

namespace marea::test {
namespace {

constexpr float kSide = 4.0f;  // m, the caustics square
constexpr int kTexels = 512;

// A flat bed at -depth_m: a 4x4 R32F height map over a large square.
struct FlatBed {
  GLuint id = 0;
  float depth_m = 0;
  explicit FlatBed(float depth) : depth_m(depth) {
    std::vector<float> h(16, -depth);
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, 1, GL_R32F, 4, 4);
    glTextureSubImage2D(id, 0, 0, 0, 4, 4, GL_RED, GL_FLOAT, h.data());
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  }
  ~FlatBed() { glDeleteTextures(1, &id); }
  FlatBed(const FlatBed&) = delete;
  FlatBed& operator=(const FlatBed&) = delete;
};

struct Stats {
  double mean = 0, contrast = 0, max = 0;
};

std::vector<float> read_texture(const gl::Caustics& c) {
  const int n = c.texture_size();
  std::vector<float> v(static_cast<size_t>(n) * static_cast<size_t>(n));
  glGetTextureImage(c.texture().id, 0, GL_RED, GL_FLOAT, static_cast<GLsizei>(v.size() * sizeof(float)), v.data());
  return v;
}

// Statistics of the texture's inner square (the outer sixth on each side
// left out: beams from beyond the surface grid's margin are not drawn).
Stats inner_stats(const gl::Caustics& c) {
  const int n = c.texture_size();
  const std::vector<float> v = read_texture(c);
  double sum = 0, sum2 = 0, mx = 0;
  int count = 0;
  for (int j = n / 6; j < n - n / 6; ++j)
    for (int i = n / 6; i < n - n / 6; ++i) {
      const double x = v[static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i)];
      sum += x;
      sum2 += x * x;
      mx = std::max(mx, x);
      ++count;
    }
  Stats s;
  s.mean = sum / count;
  s.contrast = std::sqrt(std::max(sum2 / count - s.mean * s.mean, 0.0)) / s.mean;
  s.max = mx;
  return s;
}

gl::CausticsParams flat_bed_params(const FlatBed& bed, float ripple, float sun_elevation_deg, double time_s) {
  gl::CausticsParams p;
  p.rect = {-0.5f * kSide, -0.5f * kSide, kSide, kSide};
  p.ripple_strength = ripple;
  p.time_s = time_s;
  p.sun_dir = gl::LakeRenderer::sun_direction(sun_elevation_deg, 150.0f);
  p.heightmap = {bed.id, GL_TEXTURE_2D};
  p.heightmap_rect = {-100.0f, -100.0f, 1.0f / 200.0f, 1.0f / 200.0f};
  p.bed_depth_hint_m = bed.depth_m;
  return p;
}

class CausticsGLTest : public GLTest {};

// Energy: over a 2 m bed, where the light is focused into a network of
// bright lines, the mean irradiance over the inner square and four instants
// is the flat surface's within 2% (one instant alone scatters by ~3% at
// ripple 2: the 1.2 m ripples focus and spread light over the whole square).
TEST_F(CausticsGLTest, AFlatBedReceivesTheFlatSurfacesMeanIrradiance) {
  gl::ShaderLibrary shaders(logger());
  gl::Caustics caustics(shaders, logger(), {.grid = 384, .texture_size = kTexels});
  ASSERT_TRUE(caustics.ok()) << captured.dump();
  const FlatBed bed(2.0f);
  for (float elevation : {90.0f, 45.0f})
    for (float ripple : {0.0f, 0.25f, 1.0f, 2.0f}) {
      double mean = 0, contrast = 0;
      for (double t : {0.3, 3.1, 5.3, 9.9}) {
        ASSERT_TRUE(caustics.update(flat_bed_params(bed, ripple, elevation, t)));
        const Stats s = inner_stats(caustics);
        mean += s.mean / 4;
        contrast += s.contrast / 4;
        if (ripple == 0.0f) {
          EXPECT_LT(s.contrast, 1e-3) << "a mirror surface lights the bed evenly";
        }
      }
      std::printf("2 m bed, sun %.0f deg, ripple %.2f: mean %.4f, contrast %.3f\n", static_cast<double>(elevation),
                  static_cast<double>(ripple), mean, contrast);
      EXPECT_NEAR(mean, 1.0, 0.02) << "ripple " << ripple << ", sun " << elevation << " deg";
      if (ripple >= 1.0f) {
        EXPECT_GT(contrast, 0.5) << "a caustic network, not a flat bed";
      }
    }
  MAREA_VERIFY_NO_GL_ERROR();
}


// Dispersion: with one pass per channel (CausticsParams::ior_rgb, n(lambda)
// of fresh water at 20 C) the red and blue caustic networks are the same
// pattern shifted along the sun's horizontal direction: each channel's
// refracted ray drifts d tan(theta_t) over the depth d, asin(sin(theta_sun)
// / n_c) = theta_t, so red (smaller n) lands further from the sun than blue
// by d (tan theta_R - tan theta_B). Over a 6 m bed, sun 20 degrees high:
// the shift that best matches the blue pattern to the red one (cross-
// correlation along that direction, sub-texel by a parabola) is the
// predicted one within 15%. Without dispersion the channels are equal.
TEST_F(CausticsGLTest, DispersedCausticLinesAreOffsetAsTheIndexPredicts) {
  gl::ShaderLibrary shaders(logger());
  gl::Caustics caustics(shaders, logger(), {.grid = 384, .texture_size = kTexels});
  const FlatBed bed(6.0f);
  gl::CausticsParams p = flat_bed_params(bed, 0.6f, 20.0f, 1.7);
  ASSERT_TRUE(caustics.update(p));
  const int n = caustics.texture_size();
  std::vector<glm::vec4> one(static_cast<size_t>(n) * static_cast<size_t>(n));
  glGetTextureImage(caustics.texture().id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(one.size() * sizeof(glm::vec4)),
                    one.data());
  double channel_diff = 0;
  for (const glm::vec4& t : one) channel_diff = std::max(channel_diff, static_cast<double>(std::abs(t.x - t.z)));
  EXPECT_EQ(channel_diff, 0.0) << "one pass: every channel the same";

  const glm::vec3 ior = gl::detail::channel_ior(1.333f, true, 20.0f, 0.0f);
  p.ior_rgb = ior;
  ASSERT_TRUE(caustics.update(p));
  std::vector<glm::vec4> v(static_cast<size_t>(n) * static_cast<size_t>(n));
  glGetTextureImage(caustics.texture().id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(v.size() * sizeof(glm::vec4)),
                    v.data());
  // Predicted shift, m, and the direction the light travels (away from the sun).
  const double sin_z = std::cos(glm::radians(20.0));
  const auto drift = [&](double n_c) { return std::tan(std::asin(sin_z / n_c)); };
  const double predicted_m = 6.0 * (drift(static_cast<double>(ior.x)) - drift(static_cast<double>(ior.z)));
  const glm::vec3 sun = gl::LakeRenderer::sun_direction(20.0f, 150.0f);
  const glm::dvec2 u = -glm::normalize(glm::dvec2(sun.x, sun.z));
  const double texel_m = static_cast<double>(kSide) / n;
  // Bilinear blue at texel coordinates (i, j).
  const auto blue = [&](double i, double j) {
    const int i0 = static_cast<int>(std::floor(i)), j0 = static_cast<int>(std::floor(j));
    const double fi = i - i0, fj = j - j0;
    const auto at = [&](int a, int b) { return static_cast<double>(v[static_cast<size_t>(b) * static_cast<size_t>(n) + static_cast<size_t>(a)].z); };
    return (1 - fj) * ((1 - fi) * at(i0, j0) + fi * at(i0 + 1, j0)) + fj * ((1 - fi) * at(i0, j0 + 1) + fi * at(i0 + 1, j0 + 1));
  };
  // Correlation of red(x) with blue(x - s u) over the inner square, s in texels.
  const auto correlation = [&](double s_tex) {
    double sum = 0;
    for (int j = n / 4; j < 3 * n / 4; ++j)
      for (int i = n / 4; i < 3 * n / 4; ++i)
        sum += static_cast<double>(v[static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i)].x) *
               blue(i - s_tex * u.x, j - s_tex * u.y);
    return sum;
  };
  double best_s = 0, best = -1;
  const double predicted_tex = predicted_m / texel_m;
  for (double s_tex = 0.0; s_tex <= 2.0 * predicted_tex; s_tex += 0.5) {
    const double c = correlation(s_tex);
    if (c > best) {
      best = c;
      best_s = s_tex;
    }
  }
  const double cm = correlation(best_s - 0.5), cp = correlation(best_s + 0.5);
  const double peak = best_s + 0.25 * (cm - cp) / (cm - 2.0 * best + cp);
  std::printf("dispersed caustics, 6 m bed, sun 20 deg: n R %.5f B %.5f; red lines %.2f texels (%.1f mm) beyond "
              "blue, predicted %.2f (%.1f mm)\n",
              static_cast<double>(ior.x), static_cast<double>(ior.z), peak, 1e3 * peak * texel_m, predicted_tex,
              1e3 * predicted_m);
  EXPECT_NEAR(peak, predicted_tex, 0.15 * predicted_tex);
  MAREA_VERIFY_NO_GL_ERROR();
}

// Contrast: before the ripples' first focus (a shallow bed, 0.3 m), each
// doubling of the ripple strength raises the contrast (std / mean), and the
// brightest texels rise above the mean. (Deeper, past the focus, contrast
// falls again as the lines spread: docs/optics.md, "Caustics".)
TEST_F(CausticsGLTest, ContrastGrowsWithTheRippleStrength) {
  gl::ShaderLibrary shaders(logger());
  gl::Caustics caustics(shaders, logger(), {.grid = 384, .texture_size = kTexels});
  const FlatBed bed(0.3f);
  double last_contrast = 0.0, last_max = 1.0;
  for (float ripple : {0.125f, 0.25f, 0.5f, 1.0f, 2.0f}) {
    ASSERT_TRUE(caustics.update(flat_bed_params(bed, ripple, 60.0f, 1.7)));
    const Stats s = inner_stats(caustics);
    std::printf("0.3 m bed, ripple %.3f: mean %.4f, contrast %.3f, max %.2f\n", static_cast<double>(ripple), s.mean,
                s.contrast, s.max);
    EXPECT_GT(s.contrast, 1.3 * last_contrast) << "ripple " << ripple;
    EXPECT_GT(s.max, last_max) << "ripple " << ripple;
    EXPECT_NEAR(s.mean, 1.0, 0.02) << "ripple " << ripple;
    last_contrast = s.contrast;
    last_max = s.max;
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

// Depth: before the first focus the irradiance is E = 1 / det(I + d (1 -
// 1/n) grad grad h) ~ 1 - d (1 - 1/n) laplacian(h) (small slopes, sun
// overhead), so the contrast grows in proportion to the depth d. Measured
// at weak ripples from 0.1 to 0.4 m: each doubling of the depth doubles the
// contrast within 15%. Also writes the docs' picture (docs/optics.md,
// "Caustics"): the default ripples (0.6) over beds 0.25, 0.5, 1 and 2 m
// deep, sun at 60 degrees, a 1.5 m square of each, at the renderer's grid
// spacing (6 m, 256 vertices).
TEST_F(CausticsGLTest, ContrastGrowsInProportionToTheDepthBeforeTheFocus) {
  gl::ShaderLibrary shaders(logger());
  gl::Caustics caustics(shaders, logger(), {.grid = 384, .texture_size = kTexels});
  double last = 0.0;
  for (float depth : {0.1f, 0.2f, 0.4f}) {
    const FlatBed bed(depth);
    gl::CausticsParams p = flat_bed_params(bed, 0.06f, 90.0f, 1.7);
    ASSERT_TRUE(caustics.update(p));
    const Stats s = inner_stats(caustics);
    std::printf("ripple 0.06, bed %.2f m: contrast %.4f\n", static_cast<double>(depth), s.contrast);
    if (last > 0.0) {
      EXPECT_NEAR(s.contrast / last, 2.0, 0.3) << "depth " << depth;
    }
    last = s.contrast;
  }

  gl::Caustics look(shaders, logger(), {.grid = 256, .texture_size = 512});
  constexpr int kPanel = 128;  // texels of the 1.5 m crop, resampled
  const float depths[] = {0.25f, 0.5f, 1.0f, 2.0f};
  constexpr int kGap = 4, kPanels = 4;
  const int w = kPanels * kPanel + (kPanels - 1) * kGap;
  std::vector<unsigned char> img(static_cast<size_t>(w) * kPanel * 3, 255);
  for (int k = 0; k < kPanels; ++k) {
    const FlatBed bed(depths[k]);
    gl::CausticsParams p = flat_bed_params(bed, 0.6f, 60.0f, 1.7);
    p.rect = {-3.0f, -3.0f, 6.0f, 6.0f};
    ASSERT_TRUE(look.update(p));
    const std::vector<float> v = read_texture(look);
    const int n = look.texture_size();
    for (int y = 0; y < kPanel; ++y)
      for (int x = 0; x < kPanel; ++x) {
        // The crop's centre square, box-filtered over the texels a panel pixel covers.
        const float span = 1.5f / 6.0f * static_cast<float>(n) / kPanel;
        const int i0 = n / 2 - static_cast<int>(0.5f * span * kPanel) + static_cast<int>(static_cast<float>(x) * span);
        const int j0 = n / 2 - static_cast<int>(0.5f * span * kPanel) + static_cast<int>(static_cast<float>(y) * span);
        double e = 0;
        int m = 0;
        for (int j = j0; j < j0 + std::max(1, static_cast<int>(span)); ++j)
          for (int i = i0; i < i0 + std::max(1, static_cast<int>(span)); ++i, ++m)
            e += static_cast<double>(v[static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i)]);
        e /= std::max(m, 1);
        // E = 1 shows as mid grey; bright lines saturate smoothly.
        const double g = 1.0 - std::exp(-0.7 * e);
        const auto c = static_cast<unsigned char>(std::clamp(255.0 * std::pow(g, 1.0 / 2.2), 0.0, 255.0));
        const size_t o = (static_cast<size_t>(kPanel - 1 - y) * static_cast<size_t>(w) +
                          static_cast<size_t>(k * (kPanel + kGap) + x)) *
                         3;
        img[o] = static_cast<unsigned char>(0.75 * c);
        img[o + 1] = static_cast<unsigned char>(0.92 * c);
        img[o + 2] = c;
      }
  }
  const std::string path = std::string(MAREA_TEST_OUTPUT_DIR) + "/optics_caustics.png";
  EXPECT_NE(stbi_write_png(path.c_str(), w, kPanel, 3, img.data(), w * 3), 0) << path;
  MAREA_VERIFY_NO_GL_ERROR();
}

// The terrain takes the caustics into its sunlight under the water only:
// seen straight down at the shore, with a caustics texture of 3 everywhere
// (three times a flat surface's light), the bed under the water brightens
// and the beach above it does not change.
TEST_F(CausticsGLTest, TheTerrainMultipliesItsSunlightUnderTheWaterOnly) {
  gl::ShaderLibrary shaders(logger());
  const gl::LakeScene scene(shaders, logger(), LakeBasinDesc{.resolution = 96, .seed = 7},
                            {.posts = false, .rock = false, .buoy = false});
  ASSERT_TRUE(scene.ok()) << captured.dump();
  // The shoreline along +z from the centre.
  const Heightfield& hf = scene.heightfield();
  float z_shore = 0.0f;
  for (float z = 0.0f; z < 200.0f; z += 0.05f)
    if (hf.height_at(0.0f, z) >= 0.0f) {
      z_shore = z;
      break;
    }
  ASSERT_GT(z_shore, 10.0f);
  constexpr int kW = 96, kH = 96;
  constexpr float kHeight = 12.0f, kFov = 40.0f;
  const glm::vec3 eye(0.0f, kHeight, z_shore);
  const glm::mat4 view = glm::lookAt(eye, glm::vec3(0.0f, 0.0f, z_shore), glm::vec3(0.0f, 0.0f, -1.0f));
  const glm::mat4 proj = glm::perspective(glm::radians(kFov), 1.0f, 0.1f, 100.0f);
  auto target = gl::RenderTarget::create(kW, kH, logger());
  ASSERT_TRUE(static_cast<bool>(target));
  // A caustics texture of 3 over a 20 m square around the shore point.
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, 1, GL_RGBA32F, 4, 4);  // the caustics texture's format (a channel each)
  const std::vector<float> three(64, 3.0f);
  glTextureSubImage2D(tex, 0, 0, 0, 4, 4, GL_RGBA, GL_FLOAT, three.data());
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  auto draw = [&](bool caustics) {
    gl::ScenePass pass;
    pass.view_proj = proj * view;
    pass.eye = eye;
    pass.display = true;
    pass.exposure = 0.02f;
    pass.sun_dir = glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f));
    pass.sun_irradiance = glm::vec3(100.0f);
    if (caustics) {
      pass.caustics = {tex, GL_TEXTURE_2D};
      pass.caustics_rect = {-10.0f, z_shore - 10.0f, 1.0f / 20.0f, 1.0f / 20.0f};
      pass.caustics_water_level_m = 0.0f;
    }
    target->bind();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    scene.draw(pass);
    return target->read_rgba8();
  };
  const std::vector<uint8_t> off = draw(false), on = draw(true);
  glDeleteTextures(1, &tex);
  // Pixel (x, y) (top row first) sees about the ground point where its ray meets y = 0.
  double under = 0, above = 0;
  int n_under = 0, n_above = 0;
  const float half = kHeight * std::tan(glm::radians(0.5f * kFov));
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float gx = (2.0f * (static_cast<float>(x) + 0.5f) / kW - 1.0f) * half;
      const float gz = z_shore + (2.0f * (static_cast<float>(y) + 0.5f) / kH - 1.0f) * half;
      const float h = hf.height_at(gx, gz);
      const size_t o = (static_cast<size_t>(y) * kW + static_cast<size_t>(x)) * 4;
      const double d = (on[o] + on[o + 1] + on[o + 2]) - (off[o] + off[o + 1] + off[o + 2]);
      if (h < -0.3f) {
        under += d;
        ++n_under;
      } else if (h > 0.2f) {
        above += std::abs(d);
        ++n_above;
      }
    }
  ASSERT_GT(n_under, 200);
  ASSERT_GT(n_above, 200);
  std::printf("shore at z = %.2f m: mean change under the water %.1f, above %.2f (sum of RGB, 8 bit)\n",
              static_cast<double>(z_shore), under / n_under, above / n_above);
  EXPECT_GT(under / n_under, 30.0) << "the bed under the water brightens";
  EXPECT_LT(above / n_above, 0.5) << "the beach above the water is unchanged";
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(CausticsGLTest, SunBelowTheHorizonDrawsNothing) {
  gl::ShaderLibrary shaders(logger());
  gl::Caustics caustics(shaders, logger(), {.grid = 16, .texture_size = 16});
  const FlatBed bed(1.0f);
  EXPECT_FALSE(caustics.update(flat_bed_params(bed, 1.0f, -5.0f, 0.0)));
  gl::CausticsParams empty = flat_bed_params(bed, 1.0f, 40.0f, 0.0);
  empty.rect.z = 0.0f;
  EXPECT_FALSE(caustics.update(empty));
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
