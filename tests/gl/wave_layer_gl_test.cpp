// The dynamic wave field on screen (marea/gl/wave_layer.hpp): a WaveField
// uploaded each frame and composed onto the flat ocean and onto the lake
// as a surface layer. Measured on the images, seen from straight above:
//   * a stone's rings: the radial profile of |render with the stone - render
//     of the still field| around the impact peaks at the radius where
//     deep-water group speed carries the slope envelope's peak wavenumber;
//   * nothing changes, bit for bit, outside the window;
//   * a moving disturbance leaves a V behind it, none ahead;
// and the textures hold the field's values at their world positions.
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/surface_inputs.hpp"
#include "marea/gl/wave_layer.hpp"
#include "marea/waves.hpp"

namespace marea::test {
namespace {

constexpr double kG = 9.81;
constexpr double kPi = 3.14159265358979323846;

// Straight down from 60 m over the origin; the view spans +-24 m of the
// plane y = 0, the wave window +-16 m.
constexpr int kW = 160, kH = 160;
constexpr float kEyeHeight = 60.0f;
constexpr double kHalfView = 24.0;  // m
constexpr double kWindow = 32.0;    // m, centred on the origin
constexpr int kTexels = 256;
// "Far outside": beyond the window by more than one cell of the lake's
// water grid (1.7 x 75 m x 2 / 95 = 2.7 m; a triangle with a vertex in the
// window reaches that far).
constexpr double kBeyond = 3.0;

FrameView top_view() {
  FrameView v;
  v.eye = {0.0f, kEyeHeight, 0.0f};
  v.view = glm::lookAt(v.eye, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f));
  const float fov = static_cast<float>(2.0 * std::atan(kHalfView / static_cast<double>(kEyeHeight)));
  v.projection = glm::perspective(fov, 1.0f, 0.5f, 500.0f);
  return v;
}
// World (x, z) under pixel (px, py) (GL rows from the bottom) on y = 0:
// image right = +x, image up = -z.
glm::dvec2 ground_under(int px, int py) {
  const double nx = 2.0 * (px + 0.5) / kW - 1.0, ny = 2.0 * (py + 0.5) / kH - 1.0;
  return {nx * kHalfView, -ny * kHalfView};
}

WaveField make_field(double depth_m = 1000.0) {
  auto f = WaveField::create({.size_m = kWindow, .resolution = kTexels, .depth_m = depth_m});
  EXPECT_TRUE(f.ok());
  return std::move(*f);
}

// |a - b| per pixel, mean of the three channels (linear radiance).
std::vector<double> abs_diff(const std::vector<float>& a, const std::vector<float>& b) {
  std::vector<double> d(static_cast<size_t>(kW) * kH);
  for (size_t p = 0; p < d.size(); ++p)
    d[p] = static_cast<double>(std::abs(a[4 * p] - b[4 * p]) + std::abs(a[4 * p + 1] - b[4 * p + 1]) +
                               std::abs(a[4 * p + 2] - b[4 * p + 2])) / 3.0;
  return d;
}

// The difference as a grey PNG (top row first), scaled so `full` is white.
void save_diff_png(const std::string& name, const std::vector<double>& d, double full) {
  Rgba8Image img{kW, kH, std::vector<uint8_t>(static_cast<size_t>(kW) * kH * 4, 255)};
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double v = std::clamp(d[static_cast<size_t>(y) * kW + x] / full, 0.0, 1.0);
      uint8_t* p = &img.pixels[(static_cast<size_t>(kH - 1 - y) * kW + x) * 4];
      p[0] = p[1] = p[2] = static_cast<uint8_t>(std::lround(255 * v));
    }
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name, img);
}

// Largest |a - b| over pixels whose ground point lies more than `beyond_m`
// outside the window (Chebyshev distance from its centre), and how many.
std::pair<double, int> outside_max(const std::vector<double>& d, double beyond_m) {
  double m = 0;
  int n = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::dvec2 g = ground_under(x, y);
      if (std::max(std::abs(g.x), std::abs(g.y)) <= 0.5 * kWindow + beyond_m) continue;
      m = std::max(m, d[static_cast<size_t>(y) * kW + x]);
      ++n;
    }
  return {m, n};
}

struct RadialProfile {
  std::vector<double> mean;  // per bin
  double bin_m = 0;
  // The envelope: a running mean over `width` bins (about a wavelength,
  // so the crests and troughs inside a ring average out).
  std::vector<double> envelope(int width) const {
    std::vector<double> e(mean.size(), 0.0);
    for (size_t i = 0; i < mean.size(); ++i) {
      double s = 0;
      int n = 0;
      for (int o = -width / 2; o <= width / 2; ++o) {
        const long j = static_cast<long>(i) + o;
        if (j < 0 || j >= static_cast<long>(mean.size())) continue;
        s += mean[static_cast<size_t>(j)];
        ++n;
      }
      e[i] = s / n;
    }
    return e;
  }
  // Radius of the envelope's maximum, refined by a parabola through its neighbours.
  double peak_radius_m(int width) const {
    const std::vector<double> e = envelope(width);
    size_t i = static_cast<size_t>(std::max_element(e.begin(), e.end()) - e.begin());
    double r = (static_cast<double>(i) + 0.5) * bin_m;
    if (i > 0 && i + 1 < e.size()) {
      const double a = e[i - 1], b = e[i], c = e[i + 1], den = a - 2 * b + c;
      if (den < 0) r += 0.5 * (a - c) / den * bin_m;
    }
    return r;
  }
};
// Azimuthal mean of `value(x, z)` in rings of `bin_m` around (cx, cz), the
// first `skip` bins left empty (too few samples near the centre).
template <class F>
RadialProfile radial_profile(F value, double cx, double cz, double r_max, double bin_m, int skip) {
  RadialProfile p{std::vector<double>(static_cast<size_t>(r_max / bin_m), 0.0), bin_m};
  std::vector<int> n(p.mean.size(), 0);
  value([&](double x, double z, double v) {
    const double r = std::hypot(x - cx, z - cz);
    const auto b = static_cast<size_t>(r / bin_m);
    if (b < p.mean.size() && b >= static_cast<size_t>(skip)) {
      p.mean[b] += v;
      ++n[b];
    }
  });
  for (size_t b = 0; b < p.mean.size(); ++b) p.mean[b] = n[b] ? p.mean[b] / n[b] : 0.0;
  return p;
}

// The stone: R = 0.6 m, 0.1 m deep, off the window's centre so that a
// misplaced window would move the rings.
constexpr double kStoneX = 2.0, kStoneZ = -1.5, kStoneR = 0.6, kStoneDepth = 0.1;
constexpr double kRingTime = 6.0;  // s after the impact

// Where the rings' slope envelope peaks. A Gaussian depression
// A exp(-r^2/R^2) has the spectrum ~ exp(-k^2 R^2 / 4); by stationary phase
// the 2D Cauchy-Poisson far field (Lamb 1932, sec. 255) at radius r and time
// t carries the wavenumber k = g t^2 / (4 r^2) -- r = c_g(k) t with the deep
// group speed c_g = (1/2) sqrt(g / k) -- with a height amplitude
// ~ exp(-k^2 R^2 / 4) k^(3/2) / t, so slopes ~ exp(-k^2 R^2/4) k^(5/2):
// largest at k = sqrt(5) / R. (The height envelope peaks at sqrt(3) / R,
// 14 % further out.) The image differs where the normals do.
double predicted_ring_radius(double t) {
  const double k = std::sqrt(5.0) / kStoneR;
  return 0.5 * std::sqrt(kG / k) * t;
}

void advance(WaveField& f, double seconds) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds * 60)); ++i) ASSERT_TRUE(f.advance(1.0 / 60).ok());
}

class WaveLayerGLTest : public GLTest {};

TEST_F(WaveLayerGLTest, TheTexturesHoldTheFieldAndItsTexelsLandAtTheirWorldPositions) {
  WaveField f = make_field();
  ASSERT_TRUE(f.add_impulse({.x_m = 1.0, .z_m = 2.0, .radius_m = 0.5, .strength_m = 0.05}).ok());
  advance(f, 1.0);
  ASSERT_TRUE(f.follow(3.3, -1.2).ok());  // a window off the origin
  gl::WaveLayer layer;
  EXPECT_FALSE(layer.uploaded());
  EXPECT_FALSE(layer.layer().displacement) << "no textures before the first upload";
  layer.upload(f);
  ASSERT_TRUE(layer.uploaded());
  const WaveWindow w = f.window();
  const int n = w.resolution;
  // The rectangle: texel i's centre, u = (i + 0.5) / n, maps to world
  // origin + i h, as layer_uv in shaders/common/surface_layers.glsl computes it.
  const gl::SurfaceLayer l = layer.layer();
  for (int i : {0, 1, n / 2, n - 1}) {
    const double x = w.origin_x_m + i * w.texel_m, z = w.origin_z_m + i * w.texel_m;
    EXPECT_NEAR((x - static_cast<double>(l.origin_m.x)) / static_cast<double>(l.size_m.x), (i + 0.5) / n, 1e-6) << i;
    EXPECT_NEAR((z - static_cast<double>(l.origin_m.y)) / static_cast<double>(l.size_m.y), (i + 0.5) / n, 1e-6) << i;
  }
  EXPECT_FLOAT_EQ(l.fade_m, static_cast<float>(f.margin_texels() * w.texel_m)) << "default fade = the margin";
  EXPECT_FLOAT_EQ(layer.layer(1.5f).fade_m, 1.5f);
  // Read back: height in G, slopes in RG, equal to the field to half-float precision.
  const size_t count = static_cast<size_t>(n) * n;
  std::vector<float> d(count * 4), s(count * 2);
  glGetTextureImage(layer.displacement().id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(d.size() * 4), d.data());
  glGetTextureImage(layer.slopes().id, 0, GL_RG, GL_FLOAT, static_cast<GLsizei>(s.size() * 4), s.data());
  double worst_h = 0, worst_s = 0, max_h = 0;
  for (size_t k = 0; k < count; ++k) {
    max_h = std::max(max_h, static_cast<double>(std::abs(f.fields().height[k])));
    worst_h = std::max(worst_h, static_cast<double>(std::abs(d[4 * k + 1] - f.fields().height[k])));
    worst_s = std::max(worst_s, static_cast<double>(std::abs(s[2 * k] - f.fields().slope_x[k])));
    worst_s = std::max(worst_s, static_cast<double>(std::abs(s[2 * k + 1] - f.fields().slope_z[k])));
    EXPECT_EQ(d[4 * k], 0.0f) << "no choppiness, no horizontal displacement";
  }
  std::printf("readback: max height %.3e m, worst error %.2e m (height), %.2e (slopes)\n", max_h, worst_h, worst_s);
  EXPECT_GT(max_h, 1e-4);
  EXPECT_LT(worst_h, 1e-3 * max_h);
  EXPECT_LT(worst_s, 1e-3);
  // Uploads restore the caller's pixel-unpack state.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
  layer.upload(f);
  GLint align = 0, row = 0;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row);
  EXPECT_EQ(align, 8);
  EXPECT_EQ(row, 7);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  // The same textures (no allocation per upload); a new resolution makes new ones.
  const unsigned id = layer.displacement().id;
  layer.upload(f);
  EXPECT_EQ(layer.displacement().id, id);
  auto small = WaveField::create({.size_m = 16, .resolution = 64});
  ASSERT_TRUE(small.ok());
  layer.upload(*small);
  EXPECT_EQ(layer.resolution(), 64);
  MAREA_VERIFY_NO_GL_ERROR();
}

// The stone's rings on an image, against the still field's image.
struct RingMeasure {
  double image_peak_m = 0, field_peak_m = 0, predicted_m = 0;
  double outside_max = 0;
  int outside_pixels = 0;
  double ring_mean = 0;
};
RingMeasure measure_rings(const std::vector<float>& still, const std::vector<float>& stone, const WaveField& f,
                          const std::string& name) {
  RingMeasure m;
  // 0.25 m rings from 1 m out; the envelope over 7 of them (1.75 m, about
  // the wavelength 2 pi R / sqrt 5 = 1.69 m at the slope peak).
  constexpr double kBin = 0.25;
  constexpr int kSkip = 4, kSmooth = 7;
  const std::vector<double> d = abs_diff(still, stone);
  const RadialProfile img = radial_profile(
      [&](auto&& add) {
        for (int y = 0; y < kH; ++y)
          for (int x = 0; x < kW; ++x) {
            const glm::dvec2 g = ground_under(x, y);
            add(g.x, g.y, d[static_cast<size_t>(y) * kW + x]);
          }
      },
      kStoneX, kStoneZ, 12.0, kBin, kSkip);
  // The same profile of the field's own slope magnitude, at its texels.
  const WaveWindow w = f.window();
  const RadialProfile field = radial_profile(
      [&](auto&& add) {
        for (int j = 0; j < w.resolution; ++j)
          for (int i = 0; i < w.resolution; ++i) {
            const size_t k = static_cast<size_t>(j) * w.resolution + i;
            add(w.origin_x_m + i * w.texel_m, w.origin_z_m + j * w.texel_m,
                std::hypot(f.fields().slope_x[k], f.fields().slope_z[k]));
          }
      },
      kStoneX, kStoneZ, 12.0, kBin, kSkip);
  m.image_peak_m = img.peak_radius_m(kSmooth);
  m.field_peak_m = field.peak_radius_m(kSmooth);
  m.predicted_m = predicted_ring_radius(kRingTime);
  const std::vector<double> env = img.envelope(kSmooth);
  m.ring_mean = *std::max_element(env.begin(), env.end());
  std::tie(m.outside_max, m.outside_pixels) = outside_max(d, kBeyond);
  std::printf("%s: envelope of the radial profile of |difference| (every 0.5 m from 1 m):", name.c_str());
  for (size_t b = kSkip; b < env.size(); b += 2) std::printf(" %.2e", env[b]);
  std::printf("\n%s: ring peak on the image %.2f m, in the field's slopes %.2f m, predicted %.2f m; "
              "outside the window: max |difference| %.3g over %d pixels\n",
              name.c_str(), m.image_peak_m, m.field_peak_m, m.predicted_m, m.outside_max, m.outside_pixels);
  save_diff_png(name + "_diff.png", d, 2.0 * m.ring_mean);
  return m;
}

void expect_rings(const RingMeasure& m) {
  EXPECT_NEAR(m.image_peak_m / m.predicted_m, 1.0, 0.2) << "image peak " << m.image_peak_m;
  EXPECT_NEAR(m.field_peak_m / m.predicted_m, 1.0, 0.2) << "field peak " << m.field_peak_m;
  EXPECT_GT(m.ring_mean, 1e-5) << "the rings must show";
  EXPECT_GT(m.outside_pixels, 1000);
  EXPECT_EQ(m.outside_max, 0.0) << "nothing may change outside the window";
}

TEST_F(WaveLayerGLTest, AStoneOnTheFlatOceanMakesRingsAtTheGroupSpeedRadius) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation flat;  // no cascades: only the wave layer shapes the sea
  gl::OceanRenderSettings s;
  s.sky = SkyKind::preetham;  // the sky its threshold was measured under (the test is not about the sky)
  s.sun_elevation_deg = 35;
  s.foam = false;
  s.aerial_perspective = false;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  auto render = [&](const gl::SurfaceInputs& surface) {
    target.bind();
    const gl::OceanFrameStats st = ocean.render(top_view(), s, surface, 0.0,
                                                {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    EXPECT_EQ(st.surface_layers, static_cast<int>(surface.layers().size()));
    return target.read_colour();
  };
  WaveField still = make_field(), stone = make_field();
  ASSERT_TRUE(stone.add_impulse({.x_m = kStoneX, .z_m = kStoneZ, .radius_m = kStoneR, .strength_m = kStoneDepth}).ok());
  advance(still, kRingTime);
  advance(stone, kRingTime);
  gl::WaveLayer still_layer, stone_layer;
  still_layer.upload(still);
  stone_layer.upload(stone);
  const std::vector<float> plain = render(flat);
  const std::vector<float> quiet = render(gl::LayeredSurface(flat, {still_layer.layer()}));
  const std::vector<float> rings = render(gl::LayeredSurface(flat, {stone_layer.layer()}));
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/wave_layer_ocean_rings.png");
  const RingMeasure m = measure_rings(quiet, rings, stone, "wave_layer_ocean_rings");
  expect_rings(m);
  // A still field draws the flat sea exactly.
  const std::vector<double> d0 = abs_diff(plain, quiet);
  EXPECT_EQ(*std::max_element(d0.begin(), d0.end()), 0.0);
  EXPECT_EQ(outside_max(abs_diff(plain, rings), kBeyond).first, 0.0);
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(WaveLayerGLTest, AStoneInTheLakeMakesRingsAtTheGroupSpeedRadius) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  gl::LakeSettings s;
  s.sky = SkyKind::preetham;  // the sky its threshold was measured under (the test is not about the sky)
  s.ripple_strength = 0;
  s.reflection = gl::ReflectionMode::static_environment;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  auto render = [&]() {
    target.bind();
    lake.render(top_view(), s, 0.0, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    return target.read_colour();
  };
  // The lake is 6 m deep at its centre: for these waves (k h > 8) deep water.
  WaveField still = make_field(6.0), stone = make_field(6.0);
  ASSERT_TRUE(stone.add_impulse({.x_m = kStoneX, .z_m = kStoneZ, .radius_m = kStoneR, .strength_m = kStoneDepth}).ok());
  advance(still, kRingTime);
  advance(stone, kRingTime);
  gl::WaveLayer still_layer, stone_layer;
  still_layer.upload(still);
  stone_layer.upload(stone);
  lake.set_surface_layers({still_layer.layer()});
  const std::vector<float> quiet = render();
  lake.set_surface_layers({stone_layer.layer()});
  const std::vector<float> rings = render();
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/wave_layer_lake_rings.png");
  expect_rings(measure_rings(quiet, rings, stone, "wave_layer_lake_rings"));
  EXPECT_TRUE(lake.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

// A pressure patch moving at U = 2 m/s along +x for 8 s: behind it the
// image changes inside a wedge about the Kelvin half-angle (19.47 deg),
// ahead of it almost nothing (deep water, U below every group speed of the
// waves it makes ahead... none: the waves it makes travel slower than it).
TEST_F(WaveLayerGLTest, AMovingDisturbanceLeavesAVShapedWake) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const gl::OceanSimulation flat;
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 35;
  s.foam = false;
  s.aerial_perspective = false;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  constexpr double kU = 2.0, kStart = -11.0, kRun = 8.0;
  WaveField still = make_field(), boat = make_field();
  ASSERT_TRUE(boat.add_disturbance({.x_m = kStart, .z_m = 0.5, .velocity_x_mps = kU, .radius_m = 0.2, .strength_m = 0.05}).ok());
  advance(still, kRun);
  advance(boat, kRun);
  const double bx = kStart + kU * boat.time_s(), bz = 0.5;  // where the patch is now
  gl::WaveLayer still_layer, boat_layer;
  still_layer.upload(still);
  boat_layer.upload(boat);
  auto render = [&](const gl::SurfaceInputs& surface) {
    target.bind();
    ocean.render(top_view(), s, surface, 0.0, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    return target.read_colour();
  };
  const std::vector<float> quiet = render(gl::LayeredSurface(flat, {still_layer.layer()}));
  const std::vector<float> wake = render(gl::LayeredSurface(flat, {boat_layer.layer()}));
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/wave_layer_ocean_wake.png");
  const std::vector<double> d = abs_diff(quiet, wake);
  // Angular profile behind the patch, 4 to 12 m back (1.5 to 4.7 transverse
  // wavelengths 2 pi U^2 / g = 2.56 m), 2-degree bins of |angle from the track|.
  constexpr int kBins = 45;
  std::vector<double> behind(kBins, 0.0);
  std::vector<int> nb(kBins, 0);
  double ahead = 0, behind_all = 0;
  int n_ahead = 0, n_behind = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const glm::dvec2 g = ground_under(x, y);
      const double dx = g.x - bx, dz = g.y - bz, r = std::hypot(dx, dz);
      if (r < 4.0 || r > 12.0) continue;
      const double v = d[static_cast<size_t>(y) * kW + x];
      if (dx > 0) {
        ahead += v;
        ++n_ahead;
        continue;
      }
      behind_all += v;
      ++n_behind;
      const double angle = std::atan2(std::abs(dz), -dx) * 180.0 / kPi;  // 0 on the track, 90 abeam
      const int b = std::min(kBins - 1, static_cast<int>(angle / 2.0));
      behind[static_cast<size_t>(b)] += v;
      ++nb[static_cast<size_t>(b)];
    }
  for (int b = 0; b < kBins; ++b) behind[static_cast<size_t>(b)] /= std::max(1, nb[static_cast<size_t>(b)]);
  // The wedge's edge: beyond the outermost bin above half the profile's
  // maximum, where the profile falls below half of it.
  const double peak = *std::max_element(behind.begin(), behind.end());
  int edge = 0;
  for (int b = 0; b < kBins; ++b)
    if (behind[static_cast<size_t>(b)] > 0.5 * peak) edge = b;
  const double edge_deg = 2.0 * (edge + 1);
  double inside = 0, outside = 0;
  for (int b = 0; b < kBins; ++b) (2.0 * b < 24.0 ? inside : outside) += behind[static_cast<size_t>(b)] * nb[static_cast<size_t>(b)];
  std::printf("wake: angular profile behind (2-deg bins):");
  for (double v : behind) std::printf(" %.1e", v);
  std::printf("\nwake: edge (profile < half its peak beyond) at %.0f deg (Kelvin 19.47); |diff| within 24 deg: %.2f "
              "of behind; mean ahead / mean behind %.3f\n",
              edge_deg, inside / behind_all, (ahead / std::max(1, n_ahead)) / (behind_all / std::max(1, n_behind)));
  save_diff_png("wave_layer_ocean_wake_diff.png", d, 2.0 * peak);
  EXPECT_GE(edge_deg, 14.0);
  EXPECT_LE(edge_deg, 26.0);
  EXPECT_GT(inside / behind_all, 0.6) << "the wake is a wedge";
  EXPECT_LT((ahead / std::max(1, n_ahead)) / (behind_all / std::max(1, n_behind)), 0.1) << "no waves ahead";
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test

namespace marea::test {
namespace {

// Foam the caller passes with the field (WaveLayer::upload's coverage): a
// square of full coverage on a still field brightens the flat ocean and the
// lake inside it only -- nothing changes outside the square's reach (its
// bilinear texel border) -- and a span of the wrong size draws no foam and
// says so once.
TEST_F(WaveLayerGLTest, FoamCoverageWhitensTheOceanAndTheLakeWhereItIs) {
  gl::ShaderLibrary shaders(logger());
  WaveField still = make_field();
  const WaveWindow w = still.window();
  std::vector<float> foam(static_cast<size_t>(kTexels) * kTexels, 0.0f);
  constexpr double kFoamHalf = 4.0;  // m: the square [-4, 4]^2
  for (int j = 0; j < kTexels; ++j)
    for (int i = 0; i < kTexels; ++i) {
      const double x = w.origin_x_m + i * w.texel_m, z = w.origin_z_m + j * w.texel_m;
      if (std::abs(x) <= kFoamHalf && std::abs(z) <= kFoamHalf) foam[static_cast<size_t>(j) * kTexels + i] = 1.0f;
    }
  gl::WaveLayer plain_layer, foam_layer, bad_layer({.log = logger()});
  plain_layer.upload(still);
  foam_layer.upload(still, foam);
  bad_layer.upload(still, std::span<const float>(foam.data(), 17));
  bad_layer.upload(still, std::span<const float>(foam.data(), 17));
  EXPECT_EQ(std::count_if(captured.entries.begin(), captured.entries.end(),
                          [](const CapturedLog::Entry& e) { return e.id == "surface.bad_foam"; }),
            1)
      << captured.dump();

  // Mean luminance inside the square (1 m in from its edge) and the largest
  // change beyond it (a texel and a lake grid cell out).
  auto measure = [&](const std::vector<float>& a, const std::vector<float>& b, double beyond_m) {
    double inside_a = 0, inside_b = 0, outside = 0;
    int n = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const glm::dvec2 g = ground_under(x, y);
        const double e = std::max(std::abs(g.x), std::abs(g.y));
        const size_t p = 4 * (static_cast<size_t>(y) * kW + x);
        const auto lum = [p](const std::vector<float>& c) {
          return 0.2126 * static_cast<double>(c[p]) + 0.7152 * static_cast<double>(c[p + 1]) +
                 0.0722 * static_cast<double>(c[p + 2]);
        };
        const double la = lum(a), lb = lum(b);
        if (e < kFoamHalf - 1.0) {
          inside_a += la;
          inside_b += lb;
          ++n;
        } else if (e > kFoamHalf + beyond_m) {
          outside = std::max(outside, std::abs(la - lb));
        }
      }
    return std::tuple(inside_a / n, inside_b / n, outside);
  };

  {  // The flat ocean: the layer's foam joins the simulation's (none here).
    gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
    const gl::OceanSimulation flat;
    gl::OceanRenderSettings s;
    s.sun_elevation_deg = 35;
    s.aerial_perspective = false;
    EngineTarget target(kW, kH, GL_RGBA16F);
    ASSERT_TRUE(target.complete());
    auto render = [&](const gl::WaveLayer& l) {
      target.bind();
      ocean.render(top_view(), s, gl::LayeredSurface(flat, {l.layer()}), 0.0,
                   {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
      return target.read_colour();
    };
    const std::vector<float> plain = render(plain_layer), bad = render(bad_layer), foamy = render(foam_layer);
    target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/wave_layer_ocean_foam.png");
    const auto [water, white, outside] = measure(plain, foamy, 0.5);
    RecordProperty("ocean_water_luminance", std::to_string(water));
    RecordProperty("ocean_foam_luminance", std::to_string(white));
    EXPECT_GT(white, 3.0 * water) << "foam is whitewater: far brighter than the sea it covers";
    EXPECT_EQ(outside, 0.0) << "nothing changes away from the foam";
    const std::vector<double> d = abs_diff(plain, bad);
    EXPECT_EQ(*std::max_element(d.begin(), d.end()), 0.0) << "a foam span of the wrong size draws no foam";
    EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  }
  {  // The lake: whitewater lit by the sun and the sky.
    gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
    gl::LakeSettings s;
    s.ripple_strength = 0;
    s.reflection = gl::ReflectionMode::static_environment;
    EngineTarget target(kW, kH, GL_RGBA16F);
    ASSERT_TRUE(target.complete());
    auto render = [&](const gl::WaveLayer& l) {
      lake.set_surface_layers({l.layer()});
      target.bind();
      lake.render(top_view(), s, 0.0, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
      return target.read_colour();
    };
    const std::vector<float> plain = render(plain_layer), foamy = render(foam_layer);
    target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/wave_layer_lake_foam.png");
    const auto [water, white, outside] = measure(plain, foamy, kBeyond);
    RecordProperty("lake_water_luminance", std::to_string(water));
    RecordProperty("lake_foam_luminance", std::to_string(white));
    EXPECT_GT(white, 3.0 * water);
    EXPECT_EQ(outside, 0.0);
    EXPECT_TRUE(lake.shaders_ok()) << captured.dump();
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
