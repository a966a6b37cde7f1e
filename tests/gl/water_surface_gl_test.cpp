// What is drawn is what a body feels: the ocean (a preset's FFT sea on the
// CPU-upload path) with a stone's rings as a WaveLayer, seen from straight
// above; the height of the drawn surface under every pixel (from the depth
// buffer) is compared with marea::WaterSurface::query_height at the same
// world (x, z). Measured (llvmpipe, 2026-12-22): the rings (33 mm RMS)
// add 1.1 mm of misfit of their own -- what the query adds is what the
// layer drew -- on top of the ocean's own 20 mm (its LOD mesh and mip
// filtering against the bicubic query at full resolution); a query
// without the rings misses them (36 mm).
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/wave_layer.hpp"
#include "marea/water_surface.hpp"
#include "marea/waves.hpp"

namespace marea::test {
namespace {

constexpr int kW = 128, kH = 128;
constexpr float kEyeHeight = 12.0f;

// Straight down over the origin, 50 degrees: the view spans about +-5.6 m.
FrameView top_view() {
  FrameView v;
  v.eye = {0.0f, kEyeHeight, 0.0f};
  v.view = glm::lookAt(v.eye, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f));
  v.projection = glm::perspective(glm::radians(50.0f), 1.0f, 0.5f, 200.0f);
  return v;
}

class WaterSurfaceGLTest : public GLTest {};

TEST_F(WaterSurfaceGLTest, QueriesFollowTheDrawnOceanWithItsDynamicWaves) {
  // The rings: 2 s after a 0.4 m deep, 1 m wide stone at (1, -2).
  auto field = WaveField::create({.size_m = 32, .resolution = 128});
  ASSERT_TRUE(field.ok());
  ASSERT_TRUE(field->add_impulse({.x_m = 1, .z_m = -2, .radius_m = 1.0, .strength_m = 0.4}).ok());
  ASSERT_TRUE(field->advance(2.0).ok());
  const double t = field->time_s();

  gl::ShaderLibrary shaders(logger());
  const std::optional<SeaPreset> sea = find_sea_preset("beaufort4");
  ASSERT_TRUE(sea.has_value());
  gl::OceanSimulation sim = preset_simulation(*sea, shaders, logger(), t);
  ASSERT_NE(sim.ocean(), nullptr);
  gl::OceanSceneDesc scene = small_ocean_scene();
  scene.mesh.base_cell_m = 0.125;  // finer than the rings' texel (0.25 m)
  scene.mesh.ring_half_cells = 32;
  gl::OceanRenderer ocean(shaders, logger(), scene);
  gl::WaveLayer waves;
  waves.upload(*field);
  gl::OceanRenderSettings s;
  s.foam = false;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  // The drawn height under every pixel of a render, and its world (x, z).
  struct Drawn {
    std::vector<glm::vec3> points;
  };
  const FrameView v = top_view();
  auto render = [&](const gl::SurfaceInputs& surface) {
    target.bind();
    ocean.render(v, s, surface, t, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    const std::vector<float> depth = target.read_depth();
    Drawn d;
    for (int y = 8; y < kH - 8; ++y)
      for (int x = 8; x < kW - 8; ++x)
        d.points.push_back(glm::unProject(glm::vec3(x + 0.5f, y + 0.5f, target.depth_at(depth, x, y)), v.view,
                                          v.projection, glm::vec4(0, 0, kW, kH)));
    return d;
  };
  const Drawn plain = render(sim);
  const Drawn with_waves = render(gl::LayeredSurface(sim, {waves.layer()}));
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/water_surface_ocean.png");  // to look at

  const WaterSurface water({.ocean = sim.ocean(), .waves = &*field, .log = logger()});
  const WaterSurface ocean_alone({.ocean = sim.ocean()});
  // e_plain: the ocean's own misfit (its LOD mesh and mip filtering against
  // the bicubic query); e_waves: the same with the rings drawn and queried.
  double plain2 = 0, combined2 = 0, missed2 = 0, layer2 = 0, waves2 = 0;
  const size_t n = plain.points.size();
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 a(plain.points[i]), b(with_waves.points[i]);
    const double e_plain = a.y - ocean_alone.query_height(a.x, a.z);
    const double e_waves = b.y - water.query_height(b.x, b.z);
    const double e_missed = b.y - ocean_alone.query_height(b.x, b.z);
    plain2 += e_plain * e_plain;
    combined2 += e_waves * e_waves;
    missed2 += e_missed * e_missed;
    layer2 += (e_waves - e_plain) * (e_waves - e_plain);
    const double w = water.query_height(b.x, b.z) - ocean_alone.query_height(b.x, b.z);
    waves2 += w * w;
  }
  const auto rms = [n](double sum2) { return std::sqrt(sum2 / static_cast<double>(n)); };
  RecordProperty("rms_ocean_misfit_mm", std::to_string(1e3 * rms(plain2)));
  RecordProperty("rms_combined_misfit_mm", std::to_string(1e3 * rms(combined2)));
  RecordProperty("rms_without_waves_mm", std::to_string(1e3 * rms(missed2)));
  RecordProperty("rms_layer_misfit_mm", std::to_string(1e3 * rms(layer2)));
  RecordProperty("rms_waves_mm", std::to_string(1e3 * rms(waves2)));
  EXPECT_GT(rms(waves2), 0.01) << "the rings must be centimetres high for this test to mean anything";
  // The rings add no misfit of their own: what the query adds is what the layer drew.
  EXPECT_LT(rms(layer2), 0.1 * rms(waves2)) << "layer misfit " << rms(layer2) << " m, waves " << rms(waves2) << " m";
  EXPECT_LT(rms(combined2), 1.2 * rms(plain2) + 1e-3) << "ocean's own misfit " << rms(plain2) << " m";
  // A query that left the waves out would miss them (measured 36 mm).
  EXPECT_GT(rms(missed2), rms(combined2) + 0.3 * rms(waves2));
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
