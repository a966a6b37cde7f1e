// The view from under the water, measured on images (docs/optics.md, "Under
// the water and dispersion"): Snell's window on a still lake seen straight
// up has its rim at asin(1 / n) from the zenith; with dispersion the red
// rim lies outside the blue one by what Quan & Fry's n(lambda) predicts;
// an eye 1 mm above and 1 mm below the water sees the same image away from
// the waterline (no pop); deterministic; no GL errors.
#include <epoxy/gl.h>

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "gl/underwater.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/renderer.hpp"

namespace marea::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
double deg(double rad) { return rad * 180.0 / kPi; }

CapturedLog* g_sink = nullptr;

class UnderwaterGLTest : public GLTest {
 protected:
  void SetUp() override {
    GLTest::SetUp();
    if (IsSkipped()) return;
    g_sink = &captured;
  }
  void TearDown() override {
    g_sink = nullptr;
    GLTest::TearDown();
  }
  static Logger sink_logger() {
    return Logger([](const LogMessage& m) {
      if (g_sink) g_sink->entries.push_back({m.level, std::string(m.id), std::string(m.text)});
    });
  }
  static gl::LakeRenderer& renderer() {
    static gl::ShaderLibrary shaders(sink_logger());
    static gl::LakeRenderer r(shaders, sink_logger(), small_lake_scene());
    return r;
  }
  Rgba8Image render(const Camera& cam, const gl::LakeSettings& s, int w, int h) {
    auto rt = gl::RenderTarget::create(w, h, logger());
    EXPECT_TRUE(rt.ok());
    if (!rt) return {};
    rt->bind();
    renderer().render(cam, s, 1.0, {.viewport = {0, 0, w, h}, .clear = gl::ClearMode::all});
    Rgba8Image img = read_render_target(*rt);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return img;
  }
  static void save(const std::string& name, const Rgba8Image& img) {
    write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name + ".png", img);
  }
};

// A still lake with only the sky above it (no terrain in the window's
// rim): the static environment, a mirror surface.
gl::LakeSettings still_lake(bool dispersion) {
  gl::LakeSettings s;
  s.ripple_strength = 0.0f;
  s.reflection = gl::ReflectionMode::static_environment;
  s.dispersion = dispersion;
  return s;
}

// Zenith angle, degrees, of the ray through the centre of pixel (x, y)
// (rows top to bottom), from the camera's projection.
struct PixelRays {
  glm::mat4 inv;
  glm::vec3 eye;
  int w, h;
  PixelRays(const Camera& c, int w_, int h_)
      : inv(glm::inverse(c.projection(static_cast<float>(w_) / static_cast<float>(h_)) * c.view())),
        eye(c.position),
        w(w_),
        h(h_) {}
  double zenith_deg(int x, int y) const {
    const float nx = 2.0f * (static_cast<float>(x) + 0.5f) / static_cast<float>(w) - 1.0f;
    const float ny = 1.0f - 2.0f * (static_cast<float>(y) + 0.5f) / static_cast<float>(h);
    const glm::vec4 p = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
    const glm::vec3 d = glm::normalize(glm::vec3(p) / p.w - eye);
    return deg(std::acos(std::clamp(static_cast<double>(d.y), -1.0, 1.0)));
  }
};

// The mean of one channel (0 R, 1 G, 2 B, 3 luma) in zenith-angle bins.
struct Profile {
  double lo_deg, bin_deg;
  std::vector<double> sum;
  std::vector<long> n;
  Profile(double lo, double hi, double bin) : lo_deg(lo), bin_deg(bin) {
    const auto k = static_cast<size_t>((hi - lo) / bin) + 1;
    sum.assign(k, 0.0);
    n.assign(k, 0);
  }
  double angle(size_t i) const { return lo_deg + (static_cast<double>(i) + 0.5) * bin_deg; }
  double mean_between(double a, double b) const {
    double s = 0;
    long c = 0;
    for (size_t i = 0; i < sum.size(); ++i)
      if (n[i] > 0 && angle(i) >= a && angle(i) <= b) {
        s += sum[i] / static_cast<double>(n[i]);
        ++c;
      }
    return c ? s / static_cast<double>(c) : 0.0;
  }
  // The rim: scanning in from outside the window (`outside_deg`), the first
  // angle where the profile rises 15 % of the way from the outside level to
  // the inside level, linearly interpolated between bins. The transmitted
  // light falls to zero only at the critical angle (Fresnel), so a low
  // fraction finds the rim itself, not the Fresnel shoulder inside it.
  double rim_deg(double inside_a, double inside_b, double outside_a, double outside_b) const {
    const double in = mean_between(inside_a, inside_b), out = mean_between(outside_a, outside_b);
    const double level = out + 0.15 * (in - out);
    double prev_v = out, prev_a = outside_a;
    for (size_t k = sum.size(); k-- > 0;) {
      if (n[k] == 0 || angle(k) > outside_a) continue;
      const double v = sum[k] / static_cast<double>(n[k]);
      if (v >= level) return angle(k) + (prev_a - angle(k)) * (v - level) / std::max(v - prev_v, 1e-9);
      prev_v = v;
      prev_a = angle(k);
    }
    return 0.0;
  }
};

Profile profile(const Rgba8Image& img, const PixelRays& rays, int channel, double lo, double hi, double bin) {
  Profile p(lo, hi, bin);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double z = rays.zenith_deg(x, y);
      if (z < lo || z >= hi) continue;
      const uint8_t* px = &img.pixels[(static_cast<size_t>(y) * img.width + x) * 4];
      const double v = channel < 3 ? px[channel] : 0.2126 * px[0] + 0.7152 * px[1] + 0.0722 * px[2];
      const auto i = static_cast<size_t>((z - lo) / bin);
      p.sum[i] += v;
      ++p.n[i];
    }
  return p;
}

// A camera 1 m under a still lake, looking straight up (pitch 90 degrees:
// the view direction parallel to the world's up axis).
Camera looking_up(float fov_deg) {
  Camera c;
  c.position = {0.0f, -1.0f, 40.0f};
  c.pitch_deg = 90.0f;
  c.fov_y_deg = fov_deg;
  return c;
}

TEST_F(UnderwaterGLTest, SnellsWindowRimLiesAtTheCriticalAngle) {
  constexpr int kSize = 320;
  const Camera cam = looking_up(120.0f);
  const Rgba8Image img = render(cam, still_lake(false), kSize, kSize);
  MAREA_VERIFY_NO_GL_ERROR();
  save("underwater_snell_window", img);
  EXPECT_TRUE(renderer().shaders_ok()) << captured.dump();
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
  const PixelRays rays(cam, kSize, kSize);
  const Profile luma = profile(img, rays, 3, 0.0, 60.0, 0.25);
  const double inside = luma.mean_between(10.0, 35.0), outside = luma.mean_between(52.0, 58.0);
  const double rim = luma.rim_deg(10.0, 35.0, 58.0, 52.0);
  const double critical = deg(std::asin(1.0 / 1.333));
  std::printf(
      "Snell's window: inside luma %.1f, outside %.1f, rim at %.2f deg from the zenith (asin(1/1.333) = %.2f)\n",
      inside, outside, rim, critical);
  EXPECT_GT(inside, outside + 40.0) << "a bright disc of sky in a dark surround";
  EXPECT_NEAR(rim, critical, 1.0);
  // The same with a pitch short of vertical: the window is centred on the zenith either way.
  Camera tilted = cam;
  tilted.pitch_deg = 89.0f;
  const Rgba8Image img_t = render(tilted, still_lake(false), kSize, kSize);
  const double rim_t = profile(img_t, PixelRays(tilted, kSize, kSize), 3, 0.0, 60.0, 0.25).rim_deg(10, 35, 58, 52);
  EXPECT_NEAR(rim_t, rim, 0.3);
}

// Looking at the rim with a narrow field of view: each channel's rim.
struct Rims {
  double red = 0, green = 0, blue = 0;
};

TEST_F(UnderwaterGLTest, DispersionPutsTheRedRimOutsideTheBlueOne) {
  constexpr int kSize = 256;
  const double critical = deg(std::asin(1.0 / 1.333));
  Camera cam;
  cam.position = {0.0f, -1.0f, 40.0f};
  cam.yaw_deg = 0.0f;
  cam.pitch_deg = static_cast<float>(90.0 - critical);
  cam.fov_y_deg = 6.0f;
  auto rims = [&](bool dispersion, const char* name) {
    const Rgba8Image img = render(cam, still_lake(dispersion), kSize, kSize);
    save(name, img);
    const PixelRays rays(cam, kSize, kSize);
    Rims r;
    double* out[3] = {&r.red, &r.green, &r.blue};
    for (int c = 0; c < 3; ++c) {
      const Profile p = profile(img, rays, c, critical - 3.0, critical + 3.0, 0.02);
      *out[c] = p.rim_deg(critical - 2.5, critical - 1.8, critical + 2.5, critical + 1.5);
    }
    return r;
  };
  const Rims off = rims(false, "underwater_rim_plain");
  const Rims on = rims(true, "underwater_rim_dispersion");
  MAREA_VERIFY_NO_GL_ERROR();
  // Quan & Fry's indices for the channels about the settings' 1.333.
  const glm::dvec3 n(gl::detail::channel_ior(1.333f, true, 20.0f, 0.0f));
  const double predicted = deg(std::asin(1.0 / n.r) - std::asin(1.0 / n.b));
  std::printf(
      "rims without dispersion R %.3f G %.3f B %.3f; with R %.3f G %.3f B %.3f deg; red - blue %.3f deg "
      "(Quan & Fry: n = %.5f/%.5f/%.5f, %.3f deg)\n",
      off.red, off.green, off.blue, on.red, on.green, on.blue, on.red - on.blue, n.r, n.g, n.b, predicted);
  EXPECT_NEAR(off.red - off.blue, 0.0, 0.05) << "one index: the rims coincide";
  EXPECT_GT(on.red, on.green);
  EXPECT_GT(on.green, on.blue);
  EXPECT_NEAR(on.red - on.blue, predicted, 0.3 * predicted);
  EXPECT_NEAR(on.green, off.green, 0.05) << "green keeps the settings' ior";
}

// The eye 1 mm above and 1 mm below the water, looking a little down: the
// near plane (0.1 m) cuts the surface in both, so both see the same water
// below the horizon and the same sky above it; only a band about the
// horizon (the surface itself, within a degree of grazing) differs.
TEST_F(UnderwaterGLTest, CrossingTheSurfaceDoesNotPop) {
  constexpr int kW = 240, kH = 160;
  auto at = [](float y) {
    Camera c;
    c.position = {0.0f, y, 68.0f};
    c.pitch_deg = -8.0f;
    c.fov_y_deg = 50.0f;
    return c;
  };
  gl::LakeSettings s;
  s.sky = SkyKind::preetham;  // the sky its threshold was measured under (the test is not about the sky)
  const Rgba8Image above = render(at(0.001f), s, kW, kH), below = render(at(-0.001f), s, kW, kH);
  MAREA_VERIFY_NO_GL_ERROR();
  save("underwater_waterline_above", above);
  save("underwater_waterline_below", below);
  const PixelRays rays(at(0.0f), kW, kH);
  double diff_water = 0, diff_sky = 0, blue_minus_red = 0;
  long n_water = 0, n_sky = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double z = rays.zenith_deg(x, y);
      if (std::abs(z - 90.0) < 2.0) continue;  // the waterline band
      const size_t i = (static_cast<size_t>(y) * kW + x) * 4;
      double d = 0;
      for (int c = 0; c < 3; ++c) d += std::abs(static_cast<int>(above.pixels[i + c]) - below.pixels[i + c]) / 3.0;
      if (z > 90.0) {
        diff_water += d;
        blue_minus_red += 0.5 * (above.pixels[i + 2] + below.pixels[i + 2]) - 0.5 * (above.pixels[i] + below.pixels[i]);
        ++n_water;
      } else {
        diff_sky += d;
        ++n_sky;
      }
    }
  ASSERT_GT(n_water, 0);
  ASSERT_GT(n_sky, 0);
  diff_water /= static_cast<double>(n_water);
  diff_sky /= static_cast<double>(n_sky);
  blue_minus_red /= static_cast<double>(n_water);
  std::printf("eye +-1 mm: mean |difference| %.2f (below the horizon), %.2f (above), of 255; water blue - red %.1f\n",
              diff_water, diff_sky, blue_minus_red);
  EXPECT_LT(diff_water, 3.0) << "the water below the waterline is the same from either side";
  EXPECT_LT(diff_sky, 3.0) << "the sky above it too";
  EXPECT_GT(blue_minus_red, 5.0) << "below the horizon both show the water's body, not the bed in air";
}

// Seen from above, dispersion bends each channel's ray through the
// rippled surface by its own index: red and blue shift against each other
// over the bed, green (the settings' ior) stays where it was. The shift is
// physically tiny -- about 2 m x 0.3 degrees = 1 cm on a bed 2 m down --
// so this checks the wiring (measured: mean |change| R 0.004, B 0.022 of
// 255), not a visible fringe; the rim of Snell's window is where it shows.
TEST_F(UnderwaterGLTest, DispersionFromAboveMovesRedAndBlueNotGreen) {
  Camera c = Camera::look_at({0.0f, 1.5f, 66.0f}, {0.0f, -1.0f, 60.0f}, 50.0f);
  gl::LakeSettings s;
  s.ripple_strength = 1.5f;
  const Rgba8Image plain = render(c, s, 160, 100);
  s.dispersion = true;
  const Rgba8Image disp = render(c, s, 160, 100);
  MAREA_VERIFY_NO_GL_ERROR();
  double d[3] = {0, 0, 0};
  for (size_t i = 0; i < plain.pixels.size(); i += 4)
    for (int k = 0; k < 3; ++k) d[k] += std::abs(static_cast<int>(plain.pixels[i + k]) - disp.pixels[i + k]);
  const double n = static_cast<double>(plain.pixels.size() / 4);
  std::printf("from above, mean |dispersion - plain|: R %.3f G %.3f B %.3f of 255\n", d[0] / n, d[1] / n, d[2] / n);
  EXPECT_EQ(d[1], 0.0) << "green keeps its ray";
  EXPECT_GT(d[0] + d[2], 0.0) << "red and blue move";
}

// Under the still sea (the preset for optics checks), the same window;
// the ocean's camera may now go under the mean level.
TEST_F(UnderwaterGLTest, SnellsWindowUnderTheStillSea) {
  constexpr int kSize = 256;
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::still), shaders, logger());
  Camera cam = looking_up(120.0f);
  cam.position = {0.0f, -1.0f, 0.0f};
  EXPECT_EQ(gl::OceanRenderer::frame_view(cam, 1.0f).eye.y, -1.0f) << "the eye stays under the sea";
  const Rgba8Image img = render_ocean_image(r, cam, gl::OceanRenderSettings{}, sim, 20.0, kSize, kSize, logger());
  MAREA_VERIFY_NO_GL_ERROR();
  save("underwater_snell_window_sea", img);
  EXPECT_TRUE(r.shaders_ok()) << captured.dump();
  const Profile luma = profile(img, PixelRays(cam, kSize, kSize), 3, 0.0, 60.0, 0.25);
  const double rim = luma.rim_deg(10.0, 35.0, 58.0, 52.0);
  std::printf("under the still sea: inside luma %.1f, outside %.1f, rim at %.2f deg\n", luma.mean_between(10, 35),
              luma.mean_between(52, 58), rim);
  EXPECT_GT(luma.mean_between(10, 35), luma.mean_between(52, 58) + 40.0);
  EXPECT_NEAR(rim, deg(std::asin(1.0 / 1.333)), 1.0);
}

TEST_F(UnderwaterGLTest, UnderwaterRendersAreDeterministic) {
  Camera c;
  c.position = {0.0f, -1.5f, 50.0f};
  c.pitch_deg = 20.0f;
  gl::LakeSettings s;
  s.dispersion = true;
  const Rgba8Image a = render(c, s, 96, 64), b = render(c, s, 96, 64);
  MAREA_VERIFY_NO_GL_ERROR();
  EXPECT_EQ(a.pixels, b.pixels);
}

}  // namespace
}  // namespace marea::test
