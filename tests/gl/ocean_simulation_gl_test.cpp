// OceanSimulation: GPU and CPU fields agree, the capability ladder and its
// overrides, the flat sea, foam accumulation and decay, t = 1e6 s, timers,
// bad input. Small on purpose (n = 64, 2 cascades): llvmpipe runs it.
//
// Tolerance for GPU vs CPU: max |GPU - CPU| over all texels, divided by the
// RMS of the CPU field (for the Jacobian, the RMS of J - 1), below 1e-3 with
// RGBA32F textures; the default RGBA16F slope_foam texture is checked
// against half precision (below 3e-3).
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <vector>

#include "gl/gl_test_support.hpp"
#include "gl/ocean_simulation_impl.hpp"
#include "marea/gl/ocean_simulation.hpp"
#include "marea/ocean_export.hpp"
#include "marea/ocean_presets.hpp"
#include "marea/unresolved_slope.hpp"

namespace {

using marea::gl::OceanSimDesc;
using marea::gl::OceanSimPath;
using marea::gl::OceanSimulation;

constexpr int kN = 64;
constexpr int kCascades = 2;

marea::OceanDesc small_sea() {
  marea::OceanDesc d;
  d.spectrum.type = marea::SpectrumType::jonswap;
  d.spectrum.wind_speed_mps = 15;
  d.spectrum.fetch_km = 200;
  d.resolution = kN;
  d.cascade_count = kCascades;
  d.patch_sizes_m = {250.0, 40.0};
  d.choppiness = 1.2;
  d.seed = 11;
  d.velocity = false;
  return d;
}

OceanSimDesc exact_desc(OceanSimPath path) {
  return {.ocean = small_sea(),
          .path = path,
          .foam = {},
          .displacement_float32 = true,
          .slope_foam_float32 = true,
          .timers = true};
}

// Level `level` of a 2D-array texture as RGBA floats, all layers.
std::vector<float> read_rgba(const marea::gl::GlObject& tex, int level = 0) {
  GLint w = 0, h = 0, d = 0;
  glGetTextureLevelParameteriv(tex.id(), level, GL_TEXTURE_WIDTH, &w);
  glGetTextureLevelParameteriv(tex.id(), level, GL_TEXTURE_HEIGHT, &h);
  glGetTextureLevelParameteriv(tex.id(), level, GL_TEXTURE_DEPTH, &d);
  std::vector<float> out(static_cast<size_t>(w) * static_cast<size_t>(h) * static_cast<size_t>(d) * 4);
  glGetTextureImage(tex.id(), level, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(out.size() * sizeof(float)), out.data());
  return out;
}

// max |tex channel - ref| / RMS(ref - offset) over cascade c.
double rel_error(const std::vector<float>& tex, int c, int channel, const std::vector<float>& ref,
                 double offset = 0.0) {
  const size_t nn = ref.size();
  double ss = 0, mx = 0;
  for (size_t i = 0; i < nn; ++i) {
    const double r = static_cast<double>(ref[i]);
    const double g = static_cast<double>(tex[(nn * static_cast<size_t>(c) + i) * 4 + static_cast<size_t>(channel)]);
    ss += (r - offset) * (r - offset);
    mx = std::max(mx, std::abs(g - r));
  }
  const double rms = std::sqrt(ss / static_cast<double>(nn));
  return rms > 0 ? mx / rms : mx;
}

struct FieldErrors {
  double h = 0, dx = 0, dz = 0, sx = 0, sz = 0, j = 0;
  double worst() const { return std::max({h, dx, dz, sx, sz, j}); }
};

// Compares the textures of `sim` (updated to t) with its CPU Ocean at t.
FieldErrors compare_with_cpu(OceanSimulation& sim, double t, int cascade) {
  sim.ocean()->update(t);
  const marea::CascadeFields& f = sim.ocean()->fields(cascade);
  const std::vector<float> disp = read_rgba(sim.displacement());
  const std::vector<float> slope = read_rgba(sim.slope_foam());
  FieldErrors e;
  e.dx = rel_error(disp, cascade, 0, f.displacement_x);
  e.h = rel_error(disp, cascade, 1, f.height);
  e.dz = rel_error(disp, cascade, 2, f.displacement_z);
  e.sx = rel_error(slope, cascade, 0, f.slope_x);
  e.sz = rel_error(slope, cascade, 1, f.slope_z);
  e.j = rel_error(slope, cascade, 2, f.jacobian, 1.0);
  return e;
}

void print(const char* what, double t, int c, const FieldErrors& e) {
  std::cout << what << " t=" << t << " cascade " << c << ": max err / RMS  h " << e.h << "  Dx " << e.dx << "  Dz "
            << e.dz << "  Sx " << e.sx << "  Sz " << e.sz << "  J " << e.j << "\n";
}

class OceanSimulationGLTest : public marea::test::GLTest {
 protected:
  OceanSimulation make(const OceanSimDesc& desc) {
    return OceanSimulation::create(desc, marea::gl::ShaderLibrary(logger()), logger());
  }
};

TEST_F(OceanSimulationGLTest, GpuFieldsMatchTheCpuCoreAtOneSecondAndAtAMillion) {
  OceanSimulation sim = make(exact_desc(OceanSimPath::gpu_compute));
  ASSERT_EQ(sim.path(), OceanSimPath::gpu_compute) << sim.path_reason() << "\n" << captured.dump();
  for (double t : {1.0, 1e6 + 0.37}) {
    sim.update(t);
    for (int c = 0; c < kCascades; ++c) {
      const FieldErrors e = compare_with_cpu(sim, t, c);
      print("gpu_compute RGBA32F", t, c, e);
      EXPECT_LT(e.worst(), 1e-3) << "t " << t << " cascade " << c;
    }
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanSimulationGLTest, PhaseRebaseKeepsAgreementAcrossTheWindow) {
  // Times on both sides of several rebases, and a step backwards in time.
  OceanSimulation sim = make(exact_desc(OceanSimPath::gpu_compute));
  ASSERT_EQ(sim.path(), OceanSimPath::gpu_compute);
  for (double t : {15.9, 16.1, 40.0, 3.0, 123456.789}) {
    sim.update(t);
    const FieldErrors e = compare_with_cpu(sim, t, 1);
    EXPECT_LT(e.worst(), 1e-3) << "t " << t;
  }
}

// Worst ratio |tex - ref| / bound, bound = one float16 ulp: 2^-10 |ref| for
// normal values, 2^-24 below 2^-14 (subnormals). One ulp rather than half
// of one: llvmpipe converts image stores to half by truncation (measured
// 1.93 times the round-to-nearest bound).
double half_rounding_ratio(const std::vector<float>& tex, int c, int channel, const std::vector<float>& ref,
                           double exact_err) {
  double worst = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    const double r = static_cast<double>(ref[i]);
    const double g =
        static_cast<double>(tex[(ref.size() * static_cast<size_t>(c) + i) * 4 + static_cast<size_t>(channel)]);
    const double bound = std::max(std::abs(r) * std::ldexp(1.0, -10), std::ldexp(1.0, -24)) + exact_err;
    worst = std::max(worst, std::abs(g - r) / bound);
  }
  return worst;
}

TEST_F(OceanSimulationGLTest, DefaultHalfFloatSlopesAreTheFieldsRoundedToHalf) {
  // RGBA16F slope_foam: each texel is the float field rounded to half,
  // within the half rounding bound plus the float synthesis error (1e-6 of
  // the field's RMS, measured above).
  OceanSimDesc desc = exact_desc(OceanSimPath::gpu_compute);
  desc.slope_foam_float32 = false;
  OceanSimulation sim = make(desc);
  ASSERT_EQ(sim.path(), OceanSimPath::gpu_compute);
  sim.update(2.5);
  sim.ocean()->update(2.5);
  const std::vector<float> slope = read_rgba(sim.slope_foam());
  for (int c = 0; c < kCascades; ++c) {
    const FieldErrors e = compare_with_cpu(sim, 2.5, c);
    print("gpu_compute RGBA16F slopes", 2.5, c, e);
    EXPECT_LT(std::max({e.h, e.dx, e.dz}), 1e-3);  // displacement stays RGBA32F
    const marea::CascadeFields& f = sim.ocean()->fields(c);
    auto rms = [](const std::vector<float>& v) {
      double ss = 0;
      for (float x : v) ss += static_cast<double>(x) * static_cast<double>(x);
      return std::sqrt(ss / static_cast<double>(v.size()));
    };
    EXPECT_LE(half_rounding_ratio(slope, c, 0, f.slope_x, 1e-5 * rms(f.slope_x)), 1.0) << "cascade " << c;
    EXPECT_LE(half_rounding_ratio(slope, c, 1, f.slope_z, 1e-5 * rms(f.slope_z)), 1.0) << "cascade " << c;
    EXPECT_LE(half_rounding_ratio(slope, c, 2, f.jacobian, 1e-5), 1.0) << "cascade " << c;
  }
}

TEST_F(OceanSimulationGLTest, CpuUploadPathUploadsTheCpuFieldsExactly) {
  OceanSimulation sim = make(exact_desc(OceanSimPath::cpu_upload));
  ASSERT_EQ(sim.path(), OceanSimPath::cpu_upload);
  for (double t : {1.0, 1e6 + 0.37}) {
    sim.update(t);
    for (int c = 0; c < kCascades; ++c) {
      const FieldErrors e = compare_with_cpu(sim, t, c);
      EXPECT_EQ(e.worst(), 0.0) << "t " << t << " cascade " << c;
    }
  }
}

TEST_F(OceanSimulationGLTest, GpuAndCpuPathsAgreeWithEachOther) {
  OceanSimulation gpu = make(exact_desc(OceanSimPath::gpu_compute));
  OceanSimulation cpu = make(exact_desc(OceanSimPath::cpu_upload));
  gpu.update(7.25);
  cpu.update(7.25);
  const std::vector<float> a = read_rgba(gpu.displacement()), b = read_rgba(cpu.displacement());
  ASSERT_EQ(a.size(), b.size());
  double ss = 0, mx = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ss += static_cast<double>(b[i]) * static_cast<double>(b[i]);
    mx = std::max(mx, std::abs(static_cast<double>(a[i]) - static_cast<double>(b[i])));
  }
  EXPECT_LT(mx / std::sqrt(ss / static_cast<double>(a.size())), 1e-3);
  // Same band statistics on both paths, and they are the export's.
  for (int c = 0; c < kCascades; ++c) {
    EXPECT_GT(gpu.slope_variance(c), 0.0);
    EXPECT_DOUBLE_EQ(gpu.slope_variance(c), cpu.slope_variance(c));
    EXPECT_DOUBLE_EQ(gpu.slope_variance(c), marea::cascade_spectrum(*gpu.ocean(), c).slope_variance);
    EXPECT_DOUBLE_EQ(gpu.height_variance_m2(c), cpu.height_variance_m2(c));
    EXPECT_DOUBLE_EQ(gpu.patch_size_m(c), small_sea().patch_sizes_m[static_cast<size_t>(c)]);
  }
}

TEST_F(OceanSimulationGLTest, MipmapsAreGenerated) {
  OceanSimulation sim = make(exact_desc(OceanSimPath::gpu_compute));
  sim.update(3.0);
  const std::vector<float> l0 = read_rgba(sim.displacement(), 0);
  const std::vector<float> l1 = read_rgba(sim.displacement(), 1);
  ASSERT_EQ(l1.size() * 4, l0.size());
  // Level 1 is the 2x2 box filter of level 0 (height channel, layer 0).
  double mx = 0, ss = 0;
  const int h = kN / 2;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < h; ++i) {
      auto at0 = [&](int x, int y) { return static_cast<double>(l0[(static_cast<size_t>(y * kN + x)) * 4 + 1]); };
      const double box =
          0.25 * (at0(2 * i, 2 * j) + at0(2 * i + 1, 2 * j) + at0(2 * i, 2 * j + 1) + at0(2 * i + 1, 2 * j + 1));
      const double got = static_cast<double>(l1[(static_cast<size_t>(j * h + i)) * 4 + 1]);
      mx = std::max(mx, std::abs(got - box));
      ss += box * box;
    }
  EXPECT_LT(mx / std::sqrt(ss / (h * h)), 1e-3);
}

TEST_F(OceanSimulationGLTest, AutomaticPathFollowsTheLadderAndIsLogged) {
  OceanSimulation sim = make(exact_desc(OceanSimPath::automatic));
  EXPECT_TRUE(captured.has("ocean.sim_path")) << captured.dump();
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const bool software = marea::gl::detail::is_software_renderer(r ? r : "");
  EXPECT_EQ(sim.path(), software ? OceanSimPath::cpu_upload : OceanSimPath::gpu_compute) << sim.path_reason();
  EXPECT_FALSE(sim.path_reason().empty());
  if (software) {
    EXPECT_NE(sim.path_reason().find("software renderer"), std::string::npos) << sim.path_reason();
  }
}

TEST_F(OceanSimulationGLTest, OverridesAreHonoured) {
  for (OceanSimPath p : {OceanSimPath::gpu_compute, OceanSimPath::cpu_upload, OceanSimPath::flat}) {
    OceanSimulation sim = make(exact_desc(p));
    EXPECT_EQ(sim.path(), p) << to_string(p) << ": " << sim.path_reason();
    EXPECT_EQ(sim.path_reason(), "requested");
  }
  EXPECT_FALSE(captured.has("ocean.sim_fallback")) << captured.dump();
}

void expect_still_water(const OceanSimulation& sim) {
  for (int level : {0, 3}) {
    const std::vector<float> disp = read_rgba(sim.displacement(), level);
    const std::vector<float> slope = read_rgba(sim.slope_foam(), level);
    ASSERT_FALSE(disp.empty());
    for (size_t i = 0; i < disp.size(); i += 4) {
      ASSERT_EQ(disp[i + 0], 0.0f);
      ASSERT_EQ(disp[i + 1], 0.0f);
      ASSERT_EQ(disp[i + 2], 0.0f);
      ASSERT_EQ(slope[i + 0], 0.0f);
      ASSERT_EQ(slope[i + 1], 0.0f);
      ASSERT_EQ(slope[i + 2], 1.0f);  // J = 1: no compression
      ASSERT_EQ(slope[i + 3], 0.0f);  // no foam
    }
  }
}

TEST_F(OceanSimulationGLTest, FlatPathIsStillWater) {
  OceanSimulation sim = make(exact_desc(OceanSimPath::flat));
  ASSERT_EQ(sim.path(), OceanSimPath::flat);
  sim.update(5.0);
  sim.update(6.0);
  expect_still_water(sim);
  EXPECT_EQ(sim.cascade_count(), kCascades);
  EXPECT_EQ(sim.resolution(), kN);
  EXPECT_EQ(sim.slope_variance(0), 0.0);
  ASSERT_NE(sim.ocean(), nullptr);  // the CPU core stays available for queries
}

TEST_F(OceanSimulationGLTest, ResolvedPlusUnresolvedSlopeIsTheSpectrumsTotalOnEveryPath) {
  // An Elfouhaily sea of 3 cascades (to ~15 rad/m): the renderer's inputs
  // carry the spectrum's slope variance beyond the finest band, so that the
  // cascades' band variances plus it make the spectrum's total on the GPU,
  // the CPU and the flat path (which draws no slope: all of it unresolved).
  // A JONSWAP sea has no short-wave end: no spectrum value, Cox & Munk's.
  marea::OceanDesc ocean{.spectrum = {.type = marea::SpectrumType::elfouhaily, .wind_speed_mps = 9, .capillary = true},
                         .resolution = 64,
                         .cascade_count = 3};
  const double total =
      marea::mean_square_slope_between(ocean.spectrum, 0.0, marea::kSpectrumEndWavenumber);
  for (OceanSimPath p : {OceanSimPath::gpu_compute, OceanSimPath::cpu_upload, OceanSimPath::flat}) {
    OceanSimulation sim = make({.ocean = ocean, .path = p});
    ASSERT_EQ(sim.path(), p) << sim.path_reason();
    const marea::gl::SurfaceCascades c = sim.cascades();
    ASSERT_TRUE(c.has_unresolved_mss);
    double resolved = 0;
    for (const marea::gl::CascadeInfo& info : c.cascades) resolved += info.slope_variance;
    std::cout << to_string(p) << ": resolved " << resolved << " + unresolved " << c.unresolved_mss << " = "
              << resolved + c.unresolved_mss << " (spectrum " << total << ")\n";
    EXPECT_GT(c.unresolved_mss, 0.0);
    EXPECT_NEAR((resolved + c.unresolved_mss) / total, 1.0, 0.03) << to_string(p);
  }
  OceanSimulation jonswap = make({.ocean = {.resolution = 64, .cascade_count = 3}, .path = OceanSimPath::cpu_upload});
  EXPECT_FALSE(jonswap.cascades().has_unresolved_mss);
}

TEST_F(OceanSimulationGLTest, InvalidOceanDescGivesAFlatSeaAndAnError) {
  struct Case {
    const char* what;
    std::function<void(marea::OceanDesc&)> spoil;
    const char* id;
  };
  const Case cases[] = {
      {"resolution 100", [](marea::OceanDesc& d) { d.resolution = 100; }, "ocean.bad_parameter"},
      {"NaN wind", [](marea::OceanDesc& d) { d.spectrum.wind_speed_mps = std::nan(""); }, "spectrum.bad_parameter"},
      {"cascade_count 0",
       [](marea::OceanDesc& d) {
         d.cascade_count = 0;
         d.patch_sizes_m.clear();
       },
       "ocean.bad_parameter"},
      {"growing patches",
       [](marea::OceanDesc& d) {
         d.patch_sizes_m = {10.0, 20.0};
       },
       "ocean.bad_parameter"},
  };
  for (const Case& k : cases) {
    captured.entries.clear();
    for (OceanSimPath p : {OceanSimPath::automatic, OceanSimPath::gpu_compute}) {
      OceanSimDesc desc = exact_desc(p);
      k.spoil(desc.ocean);
      OceanSimulation sim = make(desc);
      EXPECT_EQ(sim.path(), OceanSimPath::flat) << k.what;
      EXPECT_TRUE(captured.has(k.id)) << k.what << "\n" << captured.dump();
      EXPECT_EQ(sim.ocean(), nullptr);
      EXPECT_GE(sim.cascade_count(), 1);
      EXPECT_TRUE(sim.displacement()) << k.what;
      sim.update(1.0);
      expect_still_water(sim);
    }
    MAREA_VERIFY_NO_GL_ERROR();
  }
}

TEST_F(OceanSimulationGLTest, BrokenComputeShaderFallsBackToCpuUpload) {
  const std::filesystem::path dir = std::filesystem::path(MAREA_TEST_OUTPUT_DIR) / "ocean_sim_broken";
  std::filesystem::create_directories(dir / "ocean_sim");
  std::ofstream(dir / "ocean_sim" / "evolve.comp") << "layout(local_size_x = 8) in;\nvoid main() { syntax error }\n";
  marea::gl::ShaderLibrary lib(logger());
  lib.set_override_dir(dir);
  OceanSimulation sim = OceanSimulation::create(exact_desc(OceanSimPath::gpu_compute), lib, logger());
  EXPECT_EQ(sim.path(), OceanSimPath::cpu_upload);
  EXPECT_TRUE(captured.has("shader.compile_failed")) << captured.dump();
  EXPECT_TRUE(captured.has("ocean.sim_fallback")) << captured.dump();
  EXPECT_NE(sim.path_reason().find("compute path failed"), std::string::npos) << sim.path_reason();
  // Still a moving sea, from the CPU.
  sim.update(1.0);
  const FieldErrors e = compare_with_cpu(sim, 1.0, 0);
  EXPECT_EQ(e.worst(), 0.0);
  std::filesystem::remove_all(dir);
}

TEST_F(OceanSimulationGLTest, ComputeShadersHotReloadAndKeepTheLastGoodProgram) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(MAREA_TEST_OUTPUT_DIR) / "ocean_sim_reload";
  fs::remove_all(dir);
  fs::create_directories(dir / "ocean_sim");
  const fs::path foam_file = dir / "ocean_sim" / "foam.comp";
  fs::copy_file(fs::path(MAREA_SOURCE_DIR) / "shaders" / "ocean_sim" / "foam.comp", foam_file);
  marea::gl::ShaderLibrary lib(logger());
  lib.set_override_dir(dir);
  OceanSimulation sim = OceanSimulation::create(exact_desc(OceanSimPath::gpu_compute), lib, logger());
  ASSERT_EQ(sim.path(), OceanSimPath::gpu_compute) << captured.dump();
  EXPECT_FALSE(sim.reload_shaders_if_changed());

  auto rewrite = [&](const std::string& text) {
    const auto before = fs::last_write_time(foam_file);
    std::ofstream(foam_file, std::ios::trunc) << text;
    fs::last_write_time(foam_file, before + std::chrono::seconds(2));
  };
  auto foam_values = [&] {  // the one foam state's layer
    const std::vector<float> t = read_rgba(sim.slope_foam());
    const size_t nn = static_cast<size_t>(kN) * kN, base = nn * static_cast<size_t>(sim.cascades().foam_cascade);
    std::vector<float> a;
    for (size_t i = 0; i < nn; ++i) a.push_back(t[(base + i) * 4 + 3]);
    return a;
  };
  // A foam pass that paints 0.5 everywhere: visible after the reload (u_n
  // from the OceanSim block, sim_frame.glsl).
  rewrite(
      "#include \"common.glsl\"\n#include \"sim_frame.glsl\"\nlayout(local_size_x = 8, local_size_y = 8) in;\n"
      "layout(r32f, binding = 1) uniform image2DArray u_foam;\n"
      "void main() { ivec3 id = ivec3(gl_GlobalInvocationID); if (id.x >= u_n || id.y >= u_n) return;\n"
      "  imageStore(u_foam, id, vec4(0.5)); }\n");
  EXPECT_TRUE(sim.reload_shaders_if_changed()) << captured.dump();
  sim.update(1.0);
  for (float f : foam_values()) ASSERT_EQ(f, 0.5f);
  // A broken edit: the reload fails, is logged, and the last good pass stays.
  rewrite("void main() { this is not glsl }\n");
  EXPECT_FALSE(sim.reload_shaders_if_changed());
  EXPECT_TRUE(captured.has("shader.reload_failed")) << captured.dump();
  sim.reset_foam();
  sim.update(2.0);
  for (float f : foam_values()) ASSERT_EQ(f, 0.5f);
  fs::remove_all(dir);
}

// The summed Jacobian J_sum = 1 + sum_c' (J_c'(x) - 1) over cascade c's
// texels (texel (i, j) at world rest position x = (i, j) L_c / n), each J_c'
// bilinear and periodic at x, in double from the CPU core's fields: the rule
// of foam.comp, written again independently of the library's CPU path.
std::vector<double> summed_jacobian_ref(const marea::Ocean& ocean, int c) {
  const int n = ocean.desc().resolution;
  const int cascades = static_cast<int>(ocean.desc().cascade_count);
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  std::vector<double> out(nn, 1.0);
  for (int c2 = 0; c2 < cascades; ++c2) {
    const std::vector<float>& J = ocean.fields(c2).jacobian;
    const double ratio = ocean.band(c).patch_size_m / ocean.band(c2).patch_size_m;
    auto at = [&](int x, int y) {
      return static_cast<double>(J[static_cast<size_t>(y % n) * static_cast<size_t>(n) + static_cast<size_t>(x % n)]);
    };
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double px = x * ratio, py = y * ratio;
        const int x0 = static_cast<int>(std::floor(px)), y0 = static_cast<int>(std::floor(py));
        const double fx = px - x0, fy = py - y0;
        const double j = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
                         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
        out[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)] += j - 1.0;
      }
  }
  return out;
}

// One explicit foam step of every texel of `foam` (n*n*C) from the driving
// Jacobians `J` (per cascade, n*n), foam <- min(1, foam e^(-dt/tau) + rate c dt).
void foam_step_ref(std::vector<float>& foam, const std::vector<std::vector<double>>& J, const marea::FoamDesc& fd,
                   double dt) {
  const size_t nn = J[0].size();
  const double decay = std::exp(-dt / fd.decay_s), gain = fd.rate_per_s * dt;
  for (size_t c = 0; c < J.size(); ++c)
    for (size_t i = 0; i < nn; ++i) {
      const double cov = std::clamp((fd.jacobian_threshold - J[c][i]) / fd.softness, 0.0, 1.0);
      float& f = foam[nn * c + i];
      f = static_cast<float>(std::min(1.0, static_cast<double>(f) * decay + gain * cov));
    }
}

// Foam against a CPU integration of the summed-Jacobian rule from the CPU
// core's J, at the texels of the one foam state (cascade
// marea::foam_state_cascade; every other layer's alpha must be exactly 0).
// Each path vs that reference: max |foam - reference| < 1e-3
// (foam is in [0, 1]; the GPU's J differs from the CPU core's by < 1e-3 of
// RMS(J - 1), amplified by 1 / softness in the coverage ramp; measured
// 1.4e-5 gpu_compute, 1.7e-6 cpu_upload), so the two paths agree within 2e-3.
void check_foam(OceanSimulation& sim, const char* what) {
  const marea::FoamDesc fd = sim.foam();
  const size_t nn = static_cast<size_t>(kN) * kN;
  std::vector<double> patch;
  for (int c = 0; c < kCascades; ++c) patch.push_back(sim.patch_size_m(c));
  const int fc = marea::foam_state_cascade(patch, kN);
  ASSERT_EQ(sim.cascades().foam_cascade, fc) << what;
  std::vector<float> ref(nn, 0.0f);
  double t = 10.0;
  const double dt = 0.1;
  sim.update(t);  // dt from create()'s t = 0 is clamped to max_step_s
  auto advance_ref = [&](double time, double step_s) {
    sim.ocean()->update(time);
    const std::vector<std::vector<double>> J = {summed_jacobian_ref(*sim.ocean(), fc)};
    foam_step_ref(ref, J, fd, step_s);
  };
  // The one state's layer of the read-back (the others must hold no foam).
  auto state_of = [&](const std::vector<float>& rgba) {
    std::vector<float> out(nn);
    for (size_t i = 0; i < nn; ++i) out[i] = rgba[(nn * static_cast<size_t>(fc) + i) * 4 + 3];
    for (int c = 0; c < kCascades; ++c)
      if (c != fc)
        for (size_t i = 0; i < nn; ++i)
          if (rgba[(nn * static_cast<size_t>(c) + i) * 4 + 3] != 0.0f) {
            ADD_FAILURE() << what << ": layer " << c << " holds foam; only layer " << fc << " should";
            return out;
          }
    return out;
  };
  advance_ref(t, fd.max_step_s);
  for (int k = 0; k < 20; ++k) {
    t += dt;
    sim.update(t);
    advance_ref(t, dt);
  }
  std::vector<float> tex = state_of(read_rgba(sim.slope_foam()));
  double mx = 0, total = 0;
  size_t foamy = 0;
  for (size_t i = 0; i < ref.size(); ++i) {
    mx = std::max(mx, std::abs(static_cast<double>(tex[i]) - static_cast<double>(ref[i])));
    total += static_cast<double>(tex[i]);
    foamy += tex[i] > 0.05f ? 1 : 0;
  }
  std::cout << what << ": foam after 2 s, mean " << total / static_cast<double>(ref.size()) << ", "
            << 100.0 * static_cast<double>(foamy) / static_cast<double>(ref.size())
            << "% of texels > 0.05, max |gpu - reference| " << mx << "\n";
  EXPECT_LT(mx, 1e-3) << what;
  EXPECT_GT(foamy, ref.size() / 100) << what << ": the test sea should break somewhere";
  EXPECT_LT(foamy, ref.size() * 6 / 10) << what;
  // Where J stayed above the threshold throughout, no foam formed: the
  // reference is 0 there, so the max error above covers it.

  // Stop making foam: it decays by exp(-T / tau).
  std::vector<float> before(ref.size());
  for (size_t i = 0; i < ref.size(); ++i) before[i] = tex[i];
  marea::FoamDesc stop = fd;
  stop.rate_per_s = 0;
  sim.set_foam(stop);
  for (int k = 0; k < 10; ++k) {
    t += dt;
    sim.update(t);
  }
  tex = state_of(read_rgba(sim.slope_foam()));
  const double expected = std::exp(-1.0 / fd.decay_s);
  double worst = 0;
  for (size_t i = 0; i < ref.size(); ++i)
    if (before[i] > 0.05f)
      worst = std::max(worst, std::abs(static_cast<double>(tex[i]) / static_cast<double>(before[i]) - expected));
  EXPECT_LT(worst, 1e-4) << what << ": decay over 1 s should be exp(-1 / tau) = " << expected;

  sim.reset_foam();
  sim.update(t + dt);
  tex = read_rgba(sim.slope_foam());
  for (size_t i = 0; i < tex.size() / 4; ++i) ASSERT_EQ(tex[i * 4 + 3], 0.0f) << what << " after reset_foam";
}

TEST_F(OceanSimulationGLTest, FoamRisesOnBreakingCrestsAndDecaysWhenStopped) {
  for (OceanSimPath p : {OceanSimPath::gpu_compute, OceanSimPath::cpu_upload}) {
    OceanSimDesc desc = exact_desc(p);
    // Threshold at the 10th percentile of J_sum over both cascades at
    // t = 10 s, so that a known share of the sea breaks whatever the spectrum.
    {
      auto probe = marea::Ocean::create(desc.ocean);
      ASSERT_TRUE(probe.ok());
      probe->update(10.0);
      std::vector<double> all;
      for (int c = 0; c < kCascades; ++c) {
        const std::vector<double> j = summed_jacobian_ref(*probe, c);
        all.insert(all.end(), j.begin(), j.end());
      }
      std::nth_element(all.begin(), all.begin() + static_cast<long>(all.size() / 10), all.end());
      desc.foam.jacobian_threshold = all[all.size() / 10];
      desc.foam.softness = 0.05;
      std::cout << "foam test: J threshold " << desc.foam.jacobian_threshold << "\n";
    }
    OceanSimulation sim = make(desc);
    ASSERT_EQ(sim.path(), p);
    check_foam(sim, to_string(p));
  }
}

// The summed Jacobian folds where the cascades' crests coincide, which no
// single cascade's J_c shows: a Beaufort-8 sea (preset wind, fetch,
// choppiness; n = 64, 4 cascades) with the physical threshold J = 0.5 makes
// clearly more foam under the summed rule (the simulation) than under the
// per-cascade rule (integrated here from the same J_c) after 3 s, both at
// the texels of the one foam state.
TEST_F(OceanSimulationGLTest, SummedJacobianMakesMoreFoamThanPerCascadeOnABeaufort8Sea) {
  const marea::SeaPreset& sea = marea::sea_preset(marea::SeaPresetId::beaufort8);
  OceanSimDesc desc{.ocean = sea.ocean_desc(kN, 4), .path = OceanSimPath::gpu_compute};
  desc.foam.jacobian_threshold = 0.5;
  desc.foam.decay_s = sea.foam_desc().decay_s;
  OceanSimulation sim = make(desc);
  ASSERT_EQ(sim.path(), OceanSimPath::gpu_compute);
  const marea::FoamDesc fd = sim.foam();
  const int cascades = sim.ocean()->desc().cascade_count;
  const int fc = sim.cascades().foam_cascade;
  const size_t nn = static_cast<size_t>(kN) * kN;
  std::vector<float> per_cascade(nn, 0.0f);
  const double dt = 0.1;
  double t = 20.0;
  sim.update(t);  // starts with a max_step_s step
  for (int k = 0; k <= 30; ++k) {
    if (k > 0) {
      t += dt;
      sim.update(t);
    }
    sim.ocean()->update(t);
    const std::vector<float>& j = sim.ocean()->fields(fc).jacobian;
    const std::vector<std::vector<double>> J = {std::vector<double>(j.begin(), j.end())};
    foam_step_ref(per_cascade, J, fd, k == 0 ? fd.max_step_s : dt);
  }
  const std::vector<float> tex = read_rgba(sim.slope_foam());
  double summed = 0, single = 0;
  for (size_t i = 0; i < per_cascade.size(); ++i) {
    summed += static_cast<double>(tex[(nn * static_cast<size_t>(fc) + i) * 4 + 3]);
    single += static_cast<double>(per_cascade[i]);
  }
  summed /= static_cast<double>(per_cascade.size());
  single /= static_cast<double>(per_cascade.size());
  std::cout << "beaufort8 n=" << kN << " x" << cascades << ", J threshold 0.5, mean foam after 3 s: summed J " << summed
            << ", per-cascade J " << single << " (x" << (single > 0 ? summed / single : 0.0) << ")\n";
  EXPECT_GT(summed, 0.01) << "a Beaufort-8 sea should make foam at J = 0.5";
  EXPECT_GT(summed, 2.0 * single) << "the summed Jacobian should fold far more often than any one cascade's";
}

TEST_F(OceanSimulationGLTest, BadFoamParametersAreReportedAndReplaced) {
  OceanSimDesc desc = exact_desc(OceanSimPath::cpu_upload);
  desc.foam.decay_s = -1;
  desc.foam.softness = std::nan("");
  OceanSimulation sim = make(desc);
  EXPECT_TRUE(captured.has("ocean.bad_foam", "decay_s")) << captured.dump();
  EXPECT_TRUE(captured.has("ocean.bad_foam", "softness")) << captured.dump();
  EXPECT_EQ(sim.foam().decay_s, marea::FoamDesc{}.decay_s);
  EXPECT_EQ(sim.path(), OceanSimPath::cpu_upload);
}

TEST_F(OceanSimulationGLTest, NonFiniteTimeIsIgnored) {
  OceanSimulation sim = make(exact_desc(OceanSimPath::gpu_compute));
  sim.update(4.0);
  sim.update(std::nan(""));
  sim.update(std::numeric_limits<double>::infinity());
  EXPECT_TRUE(captured.has("ocean.bad_time")) << captured.dump();
  EXPECT_EQ(sim.time_s(), 4.0);
  const FieldErrors e = compare_with_cpu(sim, 4.0, 0);
  EXPECT_LT(e.worst(), 1e-3);
}

TEST_F(OceanSimulationGLTest, UpdateRestoresTheApplicationsGlState) {
  // An engine's state around update(): a bound program, a pixel-unpack
  // buffer and odd unpack parameters must neither break the upload nor be
  // changed by it.
  OceanSimulation gpu = make(exact_desc(OceanSimPath::gpu_compute));
  OceanSimulation cpu = make(exact_desc(OceanSimPath::cpu_upload));
  marea::gl::Program app =
      marea::gl::Program::build({.name = "app", .stages = {"fallback/fallback.comp"}, .defines = {}},
                                marea::gl::ShaderLibrary(logger()), logger());
  GLuint pbo = 0;
  glCreateBuffers(1, &pbo);
  glNamedBufferStorage(pbo, 64, nullptr, 0);
  app.use();
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
  gpu.update(1.5);
  cpu.update(1.5);
  GLint program = 0, buffer = 0, alignment = 0, row_length = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &buffer);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
  EXPECT_EQ(static_cast<unsigned>(program), app.id());
  EXPECT_EQ(static_cast<GLuint>(buffer), pbo);
  EXPECT_EQ(alignment, 1);
  EXPECT_EQ(row_length, 7);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glUseProgram(0);
  glDeleteBuffers(1, &pbo);
  EXPECT_EQ(compare_with_cpu(cpu, 1.5, 0).worst(), 0.0);
  EXPECT_LT(compare_with_cpu(gpu, 1.5, 0).worst(), 1e-3);
}

TEST_F(OceanSimulationGLTest, DefaultAndMovedSimulationsAreSafe) {
  OceanSimulation empty;
  EXPECT_EQ(empty.path(), OceanSimPath::flat);
  EXPECT_FALSE(empty.displacement());
  empty.update(1.0);
  EXPECT_FALSE(empty.reload_shaders_if_changed());
  OceanSimulation a = make(exact_desc(OceanSimPath::gpu_compute));
  const unsigned id = a.displacement().id();
  OceanSimulation b = std::move(a);
  EXPECT_EQ(b.displacement().id(), id);
  b.update(2.0);
  EXPECT_LT(compare_with_cpu(b, 2.0, 1).worst(), 1e-3);
  a = std::move(b);
  a.update(3.0);
  EXPECT_LT(compare_with_cpu(a, 3.0, 0).worst(), 1e-3);
}

TEST_F(OceanSimulationGLTest, TimerQueriesReportEachStage) {
  OceanSimulation gpu = make(exact_desc(OceanSimPath::gpu_compute));
  OceanSimulation cpu = make(exact_desc(OceanSimPath::cpu_upload));
  for (int k = 0; k < 8; ++k) {
    gpu.update(0.1 * k);
    cpu.update(0.1 * k);
  }
  glFinish();
  gpu.update(1.0);
  cpu.update(1.0);
  const auto& g = gpu.timings();
  std::cout << "gpu_compute n=64 x2 (ms): evolve " << g.evolve_ms << " fft " << g.fft_ms << " foam " << g.foam_ms
            << " pack " << g.pack_ms << " mipmaps " << g.mipmaps_ms << " call " << g.update_call_ms << "\n";
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const bool software = marea::gl::detail::is_software_renderer(r ? r : "");
  EXPECT_EQ(g.cpu_clock, software);
  EXPECT_GT(g.fft_ms, 0.0);
  EXPECT_GE(g.evolve_ms, 0.0);
  if (g.cpu_clock) {
    // Stage times of this very frame, measured inside update().
    const double sum = g.evolve_ms + g.fft_ms + g.foam_ms + g.pack_ms + g.mipmaps_ms;
    EXPECT_LE(sum, g.update_call_ms + 1e-3);
    EXPECT_GT(sum, 0.5 * g.update_call_ms) << "the stages should account for most of update()";
  }
  EXPECT_GE(g.foam_ms, 0.0);
  EXPECT_GE(g.pack_ms, 0.0);
  EXPECT_GE(g.mipmaps_ms, 0.0);
  EXPECT_EQ(g.upload_ms, -1.0);
  const auto& c = cpu.timings();
  std::cout << "cpu_upload n=64 x2 (ms): cpu " << c.cpu_update_ms << " upload " << c.upload_ms << " mipmaps "
            << c.mipmaps_ms << "\n";
  EXPECT_GT(c.cpu_update_ms, 0.0);
  EXPECT_GE(c.upload_ms, 0.0);
  EXPECT_EQ(c.fft_ms, -1.0);
  if (c.cpu_clock) {
    EXPECT_LE(c.cpu_update_ms + c.upload_ms + c.mipmaps_ms, c.update_call_ms + 1e-3);
  }
}

TEST_F(OceanSimulationGLTest, TimerQueriesAnswerWithoutBlocking) {
  // The query-based timers (used on real GPUs): results arrive a few frames
  // late, are finite and non-negative; a stage skipped in a frame reads 0.
  marea::gl::GpuStageTimers timers(2, 3);
  ASSERT_TRUE(timers.available());
  EXPECT_FALSE(timers.cpu_clock());
  EXPECT_EQ(timers.ms(0), -1.0);
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, 7, GL_RGBA8, 64, 64);
  for (int frame = 0; frame < 8; ++frame) {
    timers.begin(0);
    const unsigned char px[4] = {1, 2, 3, 4};
    glClearTexImage(tex, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    timers.begin(1);
    glGenerateTextureMipmap(tex);
    timers.end();
    timers.end_frame();
    if (frame == 5) glFinish();
  }
  glDeleteTextures(1, &tex);
  EXPECT_GE(timers.ms(0), 0.0);
  EXPECT_GE(timers.ms(1), 0.0);
  std::cout << "timer queries: clear " << timers.ms(0) << " ms, mipmaps " << timers.ms(1) << " ms\n";
  for (int frame = 0; frame < 8; ++frame) {
    timers.begin(1);
    timers.end();
    timers.end_frame();
    glFinish();
  }
  EXPECT_EQ(timers.ms(0), 0.0);
  EXPECT_EQ(timers.ms(-1), -1.0);
  EXPECT_EQ(timers.ms(2), -1.0);
}

// The ladder as a function, for contexts this machine cannot make.
TEST(OceanSimPathChoice, LadderWithoutAContext) {
  using marea::gl::detail::choose_sim_path;
  using marea::gl::detail::SimCaps;
  const SimCaps gpu{
      .compute = true, .software = false, .renderer = "NVIDIA GeForce RTX 4070/PCIe/SSE2", .gl_version = 46};
  const SimCaps mac{.compute = false, .software = false, .renderer = "Apple M2", .gl_version = 41};
  const SimCaps soft{
      .compute = true, .software = true, .renderer = "llvmpipe (LLVM 15.0.6, 256 bits)", .gl_version = 45};
  EXPECT_EQ(choose_sim_path(OceanSimPath::automatic, gpu, true, "").path, OceanSimPath::gpu_compute);
  EXPECT_EQ(choose_sim_path(OceanSimPath::automatic, mac, true, "").path, OceanSimPath::cpu_upload);
  EXPECT_NE(choose_sim_path(OceanSimPath::automatic, mac, true, "").reason.find("GL 4.1"), std::string::npos);
  EXPECT_EQ(choose_sim_path(OceanSimPath::automatic, soft, true, "").path, OceanSimPath::cpu_upload);
  EXPECT_EQ(choose_sim_path(OceanSimPath::gpu_compute, soft, true, "").path, OceanSimPath::gpu_compute);
  const auto down = choose_sim_path(OceanSimPath::gpu_compute, mac, true, "");
  EXPECT_EQ(down.path, OceanSimPath::cpu_upload);
  EXPECT_TRUE(down.downgraded);
  const auto bad = choose_sim_path(OceanSimPath::cpu_upload, gpu, false, "resolution = 100");
  EXPECT_EQ(bad.path, OceanSimPath::flat);
  EXPECT_NE(bad.reason.find("resolution = 100"), std::string::npos);
  EXPECT_EQ(choose_sim_path(OceanSimPath::flat, gpu, true, "").path, OceanSimPath::flat);

  using marea::gl::detail::is_software_renderer;
  EXPECT_TRUE(is_software_renderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(is_software_renderer("Mesa softpipe"));
  EXPECT_TRUE(is_software_renderer("Apple Software Renderer"));
  EXPECT_FALSE(is_software_renderer("NVIDIA GeForce RTX 4070/PCIe/SSE2"));
  EXPECT_FALSE(is_software_renderer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.7)"));
}

}  // namespace

namespace {

// Queries answer for the drawn sea on every path: the GPU path keeps its CPU
// core at the simulation's time, so both paths give the same query heights
// at the same time, equal to a fresh CPU Ocean's; without cpu_queries the
// stale core is reported once.
class OceanQueryInStepGLTest : public marea::test::GLTest {};

TEST_F(OceanQueryInStepGLTest, BothPathsAnswerQueriesAtTheDrawnTime) {
  const marea::gl::ShaderLibrary shaders(logger());
  OceanSimDesc desc = exact_desc(OceanSimPath::gpu_compute);
  OceanSimulation gpu = OceanSimulation::create(desc, shaders, logger());
  ASSERT_EQ(gpu.path(), OceanSimPath::gpu_compute);
  desc.path = OceanSimPath::cpu_upload;
  OceanSimulation cpu = OceanSimulation::create(desc, shaders, logger());
  auto fresh = marea::Ocean::create(desc.ocean);
  ASSERT_TRUE(fresh.ok());
  for (double t : {3.7, 9.25}) {
    gpu.update(t);
    cpu.update(t);
    fresh->update(t);
    EXPECT_EQ(gpu.ocean()->time_s(), t);
    double worst = 0, spread = 0;
    for (int i = 0; i < 40; ++i) {
      const double x = -30.0 + 1.7 * i, z = 12.0 - 0.9 * i;
      const double hg = gpu.ocean()->query_height(x, z), hc = cpu.ocean()->query_height(x, z);
      worst = std::max(worst, std::abs(hg - hc));
      EXPECT_EQ(hg, fresh->query_height(x, z));
      spread = std::max(spread, std::abs(hg));
    }
    EXPECT_EQ(worst, 0.0) << "t = " << t;
    EXPECT_GT(spread, 1e-3) << "the sea is not flat";
  }
  EXPECT_FALSE(captured.has("ocean.query_stale")) << captured.dump();
  // Opting out: the core stays at t = 0 and ocean() says so, once.
  desc.path = OceanSimPath::gpu_compute;
  desc.cpu_queries = false;
  OceanSimulation lazy = OceanSimulation::create(desc, shaders, logger());
  lazy.update(5.0);
  EXPECT_EQ(lazy.ocean()->time_s(), 0.0);
  (void)lazy.ocean();
  const auto stale = std::count_if(captured.entries.begin(), captured.entries.end(),
                                   [](const auto& e) { return e.id == "ocean.query_stale"; });
  EXPECT_EQ(stale, 1) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
