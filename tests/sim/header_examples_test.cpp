// The "Usage" lines of the public headers, compiled and run: a header whose
// example stops compiling (an API renamed, an overload removed) breaks this
// test instead of misleading a reader. Keep each block in step with its
// header's comment.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "marea/camera.hpp"
#include "marea/equirect.hpp"
#include "marea/foam.hpp"
#include "marea/gusts.hpp"
#include "marea/image.hpp"
#include "marea/log.hpp"
#include "marea/ocean.hpp"
#include "marea/result.hpp"
#include "marea/surface_flow.hpp"
#include "marea/terrain.hpp"
#include "marea/water_optics.hpp"
#include "marea/wave_foam.hpp"
#include "marea/waves.hpp"

namespace {

TEST(HeaderExamples, LogResultAndTerrainUsageCompileAndRun) {
  const marea::OceanDesc desc{.resolution = 32, .cascade_count = 1};
  int lines = 0;
  // marea/log.hpp
  marea::Logger log{[&](const marea::LogMessage& m) {
    std::fprintf(stderr, "[%s] %s: %s\n", marea::to_string(m.level), std::string(m.id).c_str(),
                 std::string(m.text).c_str());
    ++lines;
  }};
  auto ocean = marea::Ocean::create(desc, log);  // components keep a copy of the Logger
  ASSERT_TRUE(ocean.ok());
  // marea/result.hpp
  const double t = 1.5;
  marea::Result<marea::Ocean> r = marea::Ocean::create(desc, log);
  if (!r) FAIL() << r.error().message;
  r->update(t);
  marea::Result<void> ok = marea::validate(desc.spectrum);
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(r->time_s(), t);
  // marea/terrain.hpp
  marea::Heightfield hf = marea::make_lake_basin({.resolution = 192});
  float h = hf.height_at(10.0f, -5.0f);  // m, < 0 under water
  EXPECT_LT(h, 0.0f) << "10 m from the centre of the basin is under water";
  EXPECT_GT(lines, 0) << "the Logger saw the library's messages";
}

TEST(HeaderExamples, ImageEquirectCameraAndFoamUsageCompileAndRun) {
  // marea/image.hpp (no such file here: the error branch)
  marea::Result<marea::Image> img = marea::load_image("rock.png");
  ASSERT_FALSE(img);
  EXPECT_EQ(img.error().id, "texture.file_missing");
  // marea/equirect.hpp, from a small grey panorama in memory
  marea::Image pano;
  pano.width = 8;
  pano.height = 4;
  pano.rgba8.assign(8 * 4 * 4, 128);
  std::array<marea::Image, 6> faces = marea::equirect_to_cube_faces(pano, 4);
  EXPECT_EQ(faces[0].width, 4);
  EXPECT_EQ(faces[5].rgba8[0], 128);
  // marea/camera.hpp
  marea::Camera cam = marea::Camera::look_at({0, 3, 90}, {0, 0, 0});
  glm::mat4 vp = cam.projection(16.f / 9.f) * cam.view();
  const glm::vec4 centre = vp * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(centre.x / centre.w, 0.0f, 1e-5f) << "the target is in the middle of the view";
  // marea/foam.hpp
  marea::Logger log;
  auto ocean = marea::Ocean::create({.resolution = 16, .cascade_count = 2}, log);
  ASSERT_TRUE(ocean.ok());
  ocean->update(1.0);
  const size_t n = 16;
  const double dt_s = 1.0 / 60;
  marea::FoamDesc fd = marea::validated_foam({}, log);  // the rule's constants
  const std::vector<double> patch_sizes_m = {ocean->band(0).patch_size_m, ocean->band(1).patch_size_m};
  const int c = marea::foam_state_cascade(patch_sizes_m, static_cast<int>(n));
  std::vector<float> foam(n * n, 0.0f), j_sum;
  const marea::FoamWindow previous_window{};
  const double eye_x = 30, eye_z = -5;
  const marea::FoamWindow window =
      marea::foam_window_around(eye_x, eye_z, patch_sizes_m[static_cast<size_t>(c)] / n, static_cast<int>(n));
  marea::scroll_foam(foam, static_cast<int>(n), previous_window, window);
  marea::summed_jacobian(*ocean, c, j_sum, window);
  marea::integrate_foam(std::span(foam), j_sum, fd, marea::foam_step(fd, dt_s));
  double w = marea::whitecap_coverage(foam);  // against Monahan's W(U10)
  EXPECT_GE(w, 0.0);
  EXPECT_EQ(fd.decay_s, marea::kWhitecapDecaySaltS);
}

TEST(HeaderExamples, GustsUsageCompilesAndRuns) {
  // marea/gusts.hpp
  marea::Logger log;
  const double x = 10, z = -20, t = 3;
  auto gusts = marea::GustField::create({.wind_speed_mps = 6, .wind_direction_deg = 90, .seed = 3}, log);
  if (!gusts) FAIL() << gusts.error().message;
  double f = gusts->factor(x, z, t);  // local wind = 6 * f m/s
  std::vector<float> rgba;
  if (!gusts->fill_texture({.origin_m = {-128, -128}, .size_m = {256, 256}, .resolution = 128}, t, rgba)) FAIL();
  EXPECT_GE(f, 1.0);
  EXPECT_EQ(rgba.size(), 4u * 128u * 128u);
}

TEST(HeaderExamples, WaveFoamUsageCompilesAndRuns) {
  auto field = marea::WaveField::create({.size_m = 16, .resolution = 64});
  auto made = marea::SurfaceFlow::create({.size_m = 16, .resolution = 32});
  if (!field || !made) FAIL();
  marea::SurfaceFlow& flow = *made;
  // marea/wave_foam.hpp
  std::vector<float> rate(flow.window().resolution * flow.window().resolution);
  if (!marea::wave_foam_rate_on(*field, flow.window(), {}, rate)) FAIL();
  if (!flow.add_foam_rate(rate)) FAIL();  // before each flow step it should count for
  EXPECT_EQ(*std::max_element(rate.begin(), rate.end()), 0.0f);  // a still field breaks nowhere
}

TEST(HeaderExamples, WaterOpticsUsageCompilesAndRuns) {
  marea::Logger log;
  const glm::dvec3 e_sun(90.0), e_sky(15.0);
  // marea/water_optics.hpp
  marea::Result<marea::optics::WaterOptics> w = marea::optics::water_optics({.turbidity = 1}, log);
  glm::dvec3 c = w->extinction_per_m;  // Beer-Lambert per channel
  glm::dvec3 L = marea::optics::body_radiance(*w, {.sun_irradiance = e_sun, .sun_cos = 0.5, .sky_irradiance = e_sky});
  EXPECT_GT(c.r, c.g) << "red is absorbed most";
  EXPECT_GT(L.g, L.r);
}

}  // namespace
