// Physics matches the render at a floating body's waterline: a 2 x 1 x 2 m
// box (500 kg/m^3) floats for 2 s on a sea with a stone's rings as dynamic
// waves; where its hull crosses the CPU surface it floats on (the cuts of
// the hull's edges at depth 0, what the hydrostatics integrates to), the
// height the GPU draws (read from the depth buffer of a render from
// straight above, the drawn surface point of that pixel) is compared with
// marea::WaterSurface::query_height at the same world (x, z) -- on the
// ocean's cpu_upload and gpu_compute paths and on the lake. The body itself
// is not drawn (it would hide the water at its waterline); the surface is
// the one it floats on.
//
// The bound is 1 cm at every waterline point. The measured figures
// are RecordProperty'd (max and RMS per path, and the rings' own height at
// those points so the comparison means something).
#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/bodies.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/wave_layer.hpp"
#include "marea/water_surface.hpp"
#include "marea/waves.hpp"

namespace marea::test {
namespace {

constexpr int kW = 256, kH = 256;
constexpr double kBoxX = 0.6, kBoxZ = -0.4;  // off the lattice's symmetry lines
constexpr double kBound_m = 0.01;            // the 1 cm
constexpr float kEyeY = 4.5f, kFovDeg = 60.0f;

// Straight down over the box from 4.5 m, 60 degrees: 5.2 m across, 2 cm a
// pixel. The mesh there (0.0625 m cells, 48 per ring half, the altitude's
// morph at 4.5 m) is finer than the finest cascade's texel (0.105 m), as
// the default mesh is near an eye a metre or two above the water.
FrameView top_view(float eye_y) {
  FrameView v;
  v.eye = {static_cast<float>(kBoxX), eye_y, static_cast<float>(kBoxZ)};
  const glm::vec3 at(static_cast<float>(kBoxX), 0.0f, static_cast<float>(kBoxZ));
  v.view = glm::lookAt(v.eye, at, glm::vec3(0.0f, 0.0f, -1.0f));
  v.projection = glm::perspective(glm::radians(kFovDeg), 1.0f, 0.5f, 100.0f);
  return v;
}

// The stone's rings 2 s after a 0.3 m deep, 1 m wide impulse 2.5 m from the box.
WaveField rings_field() {
  auto field = WaveField::create({.size_m = 32, .resolution = 128});
  EXPECT_TRUE(field.ok());
  EXPECT_TRUE(field->add_impulse({.x_m = kBoxX - 2.5, .z_m = kBoxZ + 0.5, .radius_m = 1.0, .strength_m = 0.3}).ok());
  EXPECT_TRUE(field->advance(2.0).ok());
  return std::move(*field);
}

// A box floated for 2 s on `water` (which stays frozen at its instant:
// the waterline is what matters here, not the motion).
BodyWorld floated_box(const WaterSurface& water, double level_m, double rho) {
  auto world = BodyWorld::create({.water_density_kgm3 = rho});
  EXPECT_TRUE(world.ok());
  EXPECT_TRUE(world
                  ->add_body({.name = "box",
                              .shape = {.shape = BodyShape::box, .size_m = {2, 1, 2}},
                              .density_kgm3 = 500,
                              .position_m = {kBoxX, level_m, kBoxZ},
                              .rotation_deg = {4, 20, -3}})
                  .ok());
  EXPECT_TRUE(world->advance(2.0, water).ok());
  return std::move(*world);
}

// The waterline of the body: where each hull edge crosses the surface
// `water` answers for (the same linear cut hull_clip makes), world x, z.
std::vector<glm::dvec2> waterline(const BodyWorld& world, const WaterSurface& water) {
  const BodyId id = world.bodies().front();
  const TriangleMesh& mesh = **world.mesh(id);
  const BodyState s = *world.state(id);
  std::vector<Vec3d> p;
  std::vector<double> d;
  for (const Vec3d& v : mesh.vertices) {
    const Vec3d r = rotate(s.orientation, v);
    p.push_back({s.position_m[0] + r[0], s.position_m[1] + r[1], s.position_m[2] + r[2]});
    d.push_back(water.query_height(p.back()[0], p.back()[2]) - p.back()[1]);
  }
  // Each triangle that crosses has two cuts; the waterline between them is
  // sampled every 2 cm (the drawn pixel is 2 cm too).
  std::vector<glm::dvec2> out;
  for (const auto& t : mesh.triangles) {
    std::vector<glm::dvec2> cuts;
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = t[static_cast<size_t>(e)], b = t[static_cast<size_t>((e + 1) % 3)];
      if ((d[a] > 0) == (d[b] > 0)) continue;
      const double u = d[a] / (d[a] - d[b]);
      cuts.emplace_back(p[a][0] + u * (p[b][0] - p[a][0]), p[a][2] + u * (p[b][2] - p[a][2]));
    }
    if (cuts.size() != 2) continue;
    const int n = std::max(1, static_cast<int>(std::ceil(glm::length(cuts[1] - cuts[0]) / 0.02)));
    for (int i = 0; i <= n; ++i) out.push_back(cuts[0] + (cuts[1] - cuts[0]) * (static_cast<double>(i) / n));
  }
  return out;
}

struct Misfit {
  double max_m = 0, rms_m = 0, waves_rms_m = 0, without_rms_m = 0;
  size_t points = 0;
};

// The drawn surface at each waterline point: the pixel the point projects
// to, unprojected with its depth (a point of the drawn surface), against
// the CPU height at that drawn point's own (x, z).
Misfit measure(const std::vector<float>& depth, const EngineTarget& target, const FrameView& v,
               const std::vector<glm::dvec2>& line, const WaterSurface& water, const WaterSurface& without_waves) {
  Misfit m;
  double sum2 = 0, waves2 = 0, without2 = 0;
  for (const glm::dvec2& q : line) {
    const glm::vec3 world(static_cast<float>(q.x), static_cast<float>(water.query_height(q.x, q.y)),
                          static_cast<float>(q.y));
    const glm::ivec2 px = pixel_of(v.projection * v.view, world, 0, 0, kW, kH);
    if (px.x < 0 || px.y < 0 || px.x >= kW || px.y >= kH) continue;
    const glm::dvec3 drawn(glm::unProject(glm::vec3(px.x + 0.5f, px.y + 0.5f, target.depth_at(depth, px.x, px.y)),
                                          v.view, v.projection, glm::vec4(0, 0, kW, kH)));
    const double e = drawn.y - water.query_height(drawn.x, drawn.z);
    const double w = water.query_height(drawn.x, drawn.z) - without_waves.query_height(drawn.x, drawn.z);
    m.max_m = std::max(m.max_m, std::abs(e));
    sum2 += e * e;
    waves2 += w * w;
    const double e0 = drawn.y - without_waves.query_height(drawn.x, drawn.z);
    without2 += e0 * e0;
    ++m.points;
  }
  if (m.points > 0) {
    m.rms_m = std::sqrt(sum2 / static_cast<double>(m.points));
    m.waves_rms_m = std::sqrt(waves2 / static_cast<double>(m.points));
    m.without_rms_m = std::sqrt(without2 / static_cast<double>(m.points));
  }
  return m;
}

void record(const std::string& path, const Misfit& m) {
  ::testing::Test::RecordProperty(path + "_waterline_points", std::to_string(m.points));
  ::testing::Test::RecordProperty(path + "_max_misfit_mm", std::to_string(1e3 * m.max_m));
  ::testing::Test::RecordProperty(path + "_rms_misfit_mm", std::to_string(1e3 * m.rms_m));
  ::testing::Test::RecordProperty(path + "_rings_rms_mm", std::to_string(1e3 * m.waves_rms_m));
  // Against the surface without the rings: what a query that left them out would miss.
  ::testing::Test::RecordProperty(path + "_rms_misfit_without_rings_mm", std::to_string(1e3 * m.without_rms_m));
}

class BodyWaterlineGLTest : public GLTest {};

void ocean_path(BodyWaterlineGLTest& test, gl::OceanSimPath path, const std::string& name, const Logger& log) {
  WaveField field = rings_field();
  const double t = field.time_s();
  gl::ShaderLibrary shaders(log);
  const std::optional<SeaPreset> sea = find_sea_preset("beaufort4");
  ASSERT_TRUE(sea.has_value());
  gl::OceanSimDesc d;
  d.ocean = sea->ocean_desc(64, 4, 7);
  d.path = path;
  d.timers = false;
  gl::OceanSimulation sim = gl::OceanSimulation::create(d, shaders, log);
  sim.update(t);
  ASSERT_EQ(sim.path(), path) << sim.path_reason();
  ASSERT_NE(sim.ocean(), nullptr);
  gl::OceanSceneDesc scene = small_ocean_scene();
  scene.mesh.base_cell_m = 0.0625;
  scene.mesh.ring_half_cells = 48;
  gl::OceanRenderer ocean(shaders, log, scene);
  gl::WaveLayer waves;
  waves.upload(field);
  gl::OceanRenderSettings s;
  s.foam = false;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  const FrameView v = top_view(kEyeY);
  target.bind();
  ocean.render(v, s, gl::LayeredSurface(sim, {waves.layer()}), t,
               {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
  const std::vector<float> depth = target.read_depth();
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/body_waterline_" + name + ".png");
  ocean.render(v, s, sim, t, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
  const std::vector<float> depth_plain = target.read_depth();

  const WaterSurface water({.ocean = sim.ocean(), .waves = &field});
  const WaterSurface ocean_alone({.ocean = sim.ocean()});
  const BodyWorld world = floated_box(water, 0.0, 1025.0);
  const std::vector<glm::dvec2> line = waterline(world, water);
  ASSERT_GE(line.size(), 8u) << "the box must cross the surface";
  const Misfit m = measure(depth, target, v, line, water, ocean_alone);
  record(name, m);
  // The sea alone (drawn without the rings, queried without them): the ocean's own share.
  const Misfit plain = measure(depth_plain, target, v, line, ocean_alone, ocean_alone);
  ::testing::Test::RecordProperty(name + "_ocean_alone_rms_misfit_mm", std::to_string(1e3 * plain.rms_m));
  ::testing::Test::RecordProperty(name + "_ocean_alone_max_misfit_mm", std::to_string(1e3 * plain.max_m));
  EXPECT_EQ(m.points, line.size()) << "every waterline point in view";
  EXPECT_GT(m.waves_rms_m, 0.01) << "the rings must be centimetres high at the box for this to mean anything";
  EXPECT_LT(m.max_m, kBound_m) << name << ": max " << m.max_m << " m, RMS " << m.rms_m << " m over " << m.points
                               << " waterline points";
  EXPECT_TRUE(ocean.shaders_ok());
  (void)test;
}

TEST_F(BodyWaterlineGLTest, OceanCpuUploadDrawsTheSurfaceTheBodyFloatsOn) {
  ocean_path(*this, gl::OceanSimPath::cpu_upload, "cpu_upload", logger());
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(BodyWaterlineGLTest, OceanGpuComputeDrawsTheSurfaceTheBodyFloatsOn) {
  ocean_path(*this, gl::OceanSimPath::gpu_compute, "gpu_compute", logger());
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(BodyWaterlineGLTest, LakeDrawsTheSurfaceTheBodyFloatsOn) {
  WaveField field = rings_field();
  gl::ShaderLibrary shaders(logger());
  gl::LakeSceneDesc scene = small_lake_scene();
  scene.objects = false;
  gl::LakeRenderer lake(shaders, logger(), scene);
  gl::WaveLayer waves;
  waves.upload(field);
  lake.set_surface_layers({waves.layer()});
  gl::LakeSettings s;
  s.ripple_strength = 0;
  s.caustics = false;
  s.reflection = gl::ReflectionMode::static_environment;
  EngineTarget target(kW, kH, GL_RGBA16F);
  ASSERT_TRUE(target.complete());
  const FrameView v = top_view(kEyeY);
  target.bind();
  lake.render(v, s, field.time_s(), {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
  const std::vector<float> depth = target.read_depth();
  target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/body_waterline_lake.png");

  const WaterSurface water({.waves = &field});  // the lake's level is y = 0
  const WaterSurface still;
  const BodyWorld world = floated_box(water, 0.0, 1000.0);
  const std::vector<glm::dvec2> line = waterline(world, water);
  ASSERT_GE(line.size(), 8u);
  const Misfit m = measure(depth, target, v, line, water, still);
  record("lake", m);
  EXPECT_EQ(m.points, line.size());
  EXPECT_GT(m.waves_rms_m, 0.01);
  EXPECT_LT(m.max_m, kBound_m) << "lake: max " << m.max_m << " m, RMS " << m.rms_m << " m over " << m.points
                               << " waterline points";
  EXPECT_TRUE(lake.shaders_ok());
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
