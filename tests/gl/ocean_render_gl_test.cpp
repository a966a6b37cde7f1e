// The ocean render: no GL errors and real shaders; Fresnel brightening
// toward the horizon measured on the image; foam coverage growing with the
// wind (none on a calm sea); a vertex count that does not change with
// altitude; the unresolved roughness keeping the horizon from shimmering;
// overcast and sunset changing sky and water together; determinism; a
// golden image per preset.
#include <epoxy/gl.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/ocean_presets.hpp"

namespace marea::test {
namespace {

constexpr int kW = 160, kH = 90;

Camera camera(float height_m, float pitch_deg, float yaw_deg = 0.0f) {
  Camera c;
  c.position = {0.0f, height_m, 0.0f};
  c.pitch_deg = pitch_deg;
  c.yaw_deg = yaw_deg;
  return c;
}

// Heading (yaw) that looks toward azimuth `az`: the same compass bearing
// (marea/azimuth.hpp).
float yaw_toward(double az_deg) { return static_cast<float>(az_deg); }

void save(const Rgba8Image& img, const std::string& name) {
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name + ".png", img);
}

class OceanRenderGLTest : public GLTest {};

TEST_F(OceanRenderGLTest, RendersWithoutGLErrorsWithRealShaders) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::beaufort6), shaders, logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  EXPECT_TRUE(r.shaders_ok()) << captured.dump();
  gl::OceanFrameStats st;
  const auto noon = settings_for(time_of_day_preset(TimeOfDayId::noon));
  const Rgba8Image img = render_ocean_image(r, camera(12, -8), noon, sim, 20.0, kW, kH, logger(), &st);
  MAREA_VERIFY_NO_GL_ERROR();
  save(img, "ocean_default");
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
  EXPECT_EQ(captured.count_level(LogLevel::warning), 0u) << captured.dump();
  // Sky blue at the top, the sea darker than the sky below the horizon.
  const uint8_t* top = &img.pixels[(1 * kW + kW / 2) * 4];
  EXPECT_GT(top[2], top[0]);
  const double sky = mean_luma_rows(img, 0, 10), sea = mean_luma_rows(img, 60, 90);
  EXPECT_GT(sky, sea);
  EXPECT_GT(sea, 10.0);
  EXPECT_GT(st.resolved_mss, 0.0);
  EXPECT_GT(st.sub_cascade_mss, 0.0) << "Cox & Munk exceeds what 4 cascades of 64^2 resolve";
  EXPECT_EQ(st.levels, 10);
}

TEST_F(OceanRenderGLTest, FresnelBrightensTheWaterTowardTheHorizon) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::beaufort4), shaders, logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  // Sun behind the camera; only sky reflection and body colour, no haze,
  // so the brightening on the image is the Fresnel term's.
  auto s = settings_for(time_of_day_preset(TimeOfDayId::noon));
  s.sun_azimuth_deg = 180;
  s.sun_specular = s.subsurface_scattering = s.foam = s.aerial_perspective = false;
  const float pitch = -20;
  const double horizon = horizon_row(pitch, 55, kH);
  for (auto model : {gl::FresnelModel::schlick, gl::FresnelModel::exact}) {
    s.fresnel = model;
    const Rgba8Image img = render_ocean_image(r, camera(20, pitch, 0), s, sim, 20.0, kW, kH, logger());
    save(img, std::string("ocean_fresnel_") + gl::to_string(model));
    const int h0 = static_cast<int>(std::ceil(horizon)) + 2;
    const double near_horizon = mean_luma_rows(img, h0, h0 + 8);
    const double looking_down = mean_luma_rows(img, kH - 10, kH);
    std::printf("%s: horizon at row %.1f; mean luma near the horizon %.1f, looking down %.1f\n", gl::to_string(model),
                horizon, near_horizon, looking_down);
    EXPECT_GT(near_horizon, looking_down + 20.0) << gl::to_string(model);
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

// Fraction of pixels that are foam, on an image where only foam is lit.
double foam_fraction(gl::OceanRenderer& r, const gl::OceanSimulation& sim, const Logger& log, const std::string& name) {
  auto s = settings_for(time_of_day_preset(TimeOfDayId::noon));
  s.draw_sky = s.sun_specular = s.sky_reflection = s.body_colour = s.subsurface_scattering = false;
  s.aerial_perspective = false;
  const Rgba8Image img = render_ocean_image(r, camera(25, -50, 0), s, sim, 20.0, kW, kH, log);
  save(img, "ocean_foam_" + name);
  int foam = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) foam += luma(img, x, y) > 60.0 ? 1 : 0;
  return static_cast<double>(foam) / (kW * kH);
}

TEST_F(OceanRenderGLTest, FoamCoverageGrowsWithWindAndIsAbsentWhenCalm) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  double previous = -1;
  for (const SeaPreset& sea : sea_presets()) {
    // The resolution the foam rule was calibrated at (256^2: coarser grids
    // resolve fewer steep waves and fold less), its foam spun up to t = 20 s.
    gl::OceanSimDesc d;
    d.ocean = sea.ocean_desc(256, 4, 7);
    d.ocean.threads = 2;
    d.path = gl::OceanSimPath::cpu_upload;
    d.foam = sea.foam_desc();
    d.timers = false;
    gl::OceanSimulation sim = gl::OceanSimulation::create(d, shaders, logger());
    sim.spin_up(20.0);
    const double f = foam_fraction(r, sim, logger(), sea.name);
    std::printf("%-10s U10 %5.1f m/s: foam on %.4f of the pixels (Monahan whitecaps %.4f)\n", sea.name,
                sea.wind_speed_mps, f, whitecap_fraction_monahan(sea.wind_speed_mps));
    if (sea.id == SeaPresetId::calm) {
      EXPECT_LT(f, 0.001) << "no foam on a calm sea";
    } else {
      EXPECT_GT(f, previous) << sea.name;
    }
    previous = f;
  }
  EXPECT_GT(previous, 0.02) << "a gale has foam";
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanRenderGLTest, AccumulatedFoamAddsToTheBreakingCrests) {
  // The same sea at the same time: once with 4 s of foam history, once
  // fresh (the first update takes no foam step). The history can only add.
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  const SeaPreset& sea = sea_preset(SeaPresetId::beaufort8);
  gl::OceanSimulation with_history = preset_simulation(sea, shaders, logger());
  gl::OceanSimDesc d;
  d.ocean = sea.ocean_desc(64, 4, 7);
  d.path = gl::OceanSimPath::cpu_upload;
  d.foam = sea.foam_desc();
  d.timers = false;
  gl::OceanSimulation fresh = gl::OceanSimulation::create(d, shaders, logger());
  fresh.update(20.0);
  const double f_history = foam_fraction(r, with_history, logger(), "history");
  const double f_fresh = foam_fraction(r, fresh, logger(), "fresh");
  std::printf("Beaufort 8 foam pixels: %.4f with 4 s of accumulated foam, %.4f from the crests alone\n", f_history,
              f_fresh);
  EXPECT_GT(f_history, f_fresh * 1.05);
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanRenderGLTest, VertexCountDoesNotDependOnAltitude) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::beaufort4), shaders, logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  const auto s = settings_for(time_of_day_preset(TimeOfDayId::noon));
  uint64_t count = 0;
  for (float alt : {2.0f, 50.0f, 500.0f, 5000.0f}) {
    gl::OceanFrameStats st;
    const Rgba8Image img = render_ocean_image(r, camera(alt, -20), s, sim, 20.0, kW, kH, logger(), &st);
    save(img, "ocean_altitude_" + std::to_string(static_cast<int>(alt)));
    std::printf("altitude %5.0f m: %llu vertices, %llu triangles, finest cell %.2f m, rings to %.0f m\n",
                static_cast<double>(alt), static_cast<unsigned long long>(st.vertices),
                static_cast<unsigned long long>(st.triangles), st.finest_cell_m, st.outer_extent_m);
    if (count == 0) count = st.vertices;
    EXPECT_EQ(st.vertices, count);
    // The sea fills everything below the horizon at every altitude.
    const double horizon = horizon_row(-20, 55, kH);
    const int y = std::min(kH - 1, static_cast<int>(horizon) + 6);
    for (int x = 0; x < kW; x += 8) {
      const uint8_t* p = &img.pixels[(static_cast<size_t>(y) * kW + static_cast<size_t>(x)) * 4];
      EXPECT_GT(p[0] + p[1] + p[2], 0) << "a hole in the sea at altitude " << alt;
    }
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanRenderGLTest, NoCracksOnScreen) {
  // Black behind the sea: any pixel below the horizon left black is a crack
  // (or a hole) in the displaced mesh. Several camera positions, heights
  // and headings, so ring borders cross the view at many parities.
  gl::ShaderLibrary shaders(logger());
  gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::beaufort8), shaders, logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  auto s = settings_for(time_of_day_preset(TimeOfDayId::noon));
  s.draw_sky = false;
  s.aerial_perspective = false;
  int holes = 0, checked = 0;
  for (int k = 0; k < 6; ++k) {
    Camera c = camera(3.0f + 9.0f * static_cast<float>(k), -12.0f - 5.0f * static_cast<float>(k),
                      37.0f * static_cast<float>(k));
    c.position.x = 13.37f * static_cast<float>(k) - 20.0f;
    c.position.z = -7.9f * static_cast<float>(k) + 3.1f;
    const Rgba8Image img = render_ocean_image(r, c, s, sim, 20.0, kW, kH, logger());
    const int h0 = static_cast<int>(std::ceil(horizon_row(c.pitch_deg, 55, kH))) + 3;
    for (int y = std::max(h0, 0); y < kH; ++y)
      for (int x = 0; x < kW; ++x, ++checked) {
        const uint8_t* p = &img.pixels[(static_cast<size_t>(y) * kW + static_cast<size_t>(x)) * 4];
        holes += p[0] + p[1] + p[2] == 0 ? 1 : 0;
      }
  }
  EXPECT_EQ(holes, 0) << "of " << checked << " pixels below the horizon";
  MAREA_VERIFY_NO_GL_ERROR();
}

// Mean absolute change of luma between two frames 0.1 s apart, rows [y0, y1).
double temporal_change(const Rgba8Image& a, const Rgba8Image& b, int y0, int y1) {
  double sum = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < a.width; ++x, ++n) sum += std::abs(luma(a, x, y) - luma(b, x, y));
  return sum / n;
}

TEST_F(OceanRenderGLTest, UnresolvedRoughnessKeepsTheDistantGlitterFromShimmering) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  const SeaPreset& sea = sea_preset(SeaPresetId::beaufort6);
  gl::OceanSimulation a = preset_simulation(sea, shaders, logger(), 20.0);
  gl::OceanSimulation b = preset_simulation(sea, shaders, logger(), 20.1);
  // Looking toward a low sun: the glitter path runs to the horizon.
  auto s = settings_for(time_of_day_preset(TimeOfDayId::noon));
  s.sun_elevation_deg = 12;
  s.sun_azimuth_deg = 0;
  s.foam = false;
  const float pitch = -6;
  const int h0 = static_cast<int>(std::ceil(horizon_row(pitch, 55, kH))) + 1;
  double change[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    s.unresolved_roughness = on != 0;
    const Rgba8Image ia = render_ocean_image(r, camera(8, pitch, yaw_toward(0)), s, a, 20.0, kW, kH, logger());
    const Rgba8Image ib = render_ocean_image(r, camera(8, pitch, yaw_toward(0)), s, b, 20.1, kW, kH, logger());
    save(ia, on ? "ocean_glitter_rough" : "ocean_glitter_no_roughness");
    change[on] = temporal_change(ia, ib, h0, h0 + 10);
  }
  std::printf(
      "frame-to-frame luma change in the 10 rows below the horizon: %.2f without the unresolved roughness, "
      "%.2f with it\n",
      change[0], change[1]);
  EXPECT_LT(change[1], 0.7 * change[0]);
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanRenderGLTest, OvercastAndSunsetChangeSkyAndWaterTogether) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::beaufort4), shaders, logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  auto chroma = [](const Rgba8Image& img, int y0, int y1, double& rb) {
    double r_sum = 0, b_sum = 0, spread = 0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < img.width; ++x, ++n) {
        const uint8_t* p = &img.pixels[(static_cast<size_t>(y) * img.width + static_cast<size_t>(x)) * 4];
        r_sum += p[0];
        b_sum += p[2];
        spread += std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]});
      }
    rb = r_sum / std::max(b_sum, 1.0);
    return spread / n;  // mean saturation, 0..255
  };
  const float pitch = -10;
  const int hz = static_cast<int>(horizon_row(pitch, 55, kH));
  double rb_sky[3], rb_sea[3], sat_sky[3], max_sea[3];
  const TimeOfDayId ids[3] = {TimeOfDayId::noon, TimeOfDayId::sunset, TimeOfDayId::overcast};
  for (int k = 0; k < 3; ++k) {
    const TimeOfDayPreset& tod = time_of_day_preset(ids[k]);
    // Look 40 degrees beside the sun's azimuth (glitter in the corner).
    const Rgba8Image img = render_ocean_image(r, camera(10, pitch, yaw_toward(tod.sun_azimuth_deg + 40)),
                                              settings_for(tod), sim, 20.0, kW, kH, logger());
    save(img, std::string("ocean_tod_") + tod.name);
    sat_sky[k] = chroma(img, 0, hz - 2, rb_sky[k]);
    chroma(img, hz + 3, kH, rb_sea[k]);
    max_sea[k] = 0;
    for (int y = hz + 3; y < kH; ++y)
      for (int x = 0; x < kW; ++x) max_sea[k] = std::max(max_sea[k], luma(img, x, y));
    std::printf("%-8s sky R/B %.2f saturation %.1f; sea R/B %.2f, brightest sea pixel %.0f\n", tod.name, rb_sky[k],
                sat_sky[k], rb_sea[k], max_sea[k]);
  }
  // Sunset: redder sky and redder water than noon.
  EXPECT_GT(rb_sky[1], rb_sky[0] + 0.1);
  EXPECT_GT(rb_sea[1], rb_sea[0] + 0.05);
  // Overcast: a grey sky (less saturated than noon's blue) and no sun glitter.
  EXPECT_LT(sat_sky[2], 0.5 * sat_sky[0]);
  EXPECT_LT(max_sea[2], max_sea[0]);
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanRenderGLTest, DeterministicForTheSameArguments) {
  gl::ShaderLibrary shaders(logger());
  Rgba8Image img[2];
  for (int k = 0; k < 2; ++k) {
    gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::beaufort6), shaders, logger());
    gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
    img[k] = render_ocean_image(r, camera(12, -8), settings_for(time_of_day_preset(TimeOfDayId::sunset)), sim, 20.0, kW,
                                kH, logger());
  }
  ASSERT_EQ(img[0].pixels.size(), img[1].pixels.size());
  EXPECT_TRUE(img[0].pixels == img[1].pixels) << "two renders of the same arguments differ";
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanRenderGLTest, BadSettingsAreClampedAndLogged) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanSimulation flat;  // no textures: a flat sea
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  gl::OceanRenderSettings s;
  s.ior = std::nanf("");
  s.exposure = std::nanf("");
  s.turbidity = 99;
  const Rgba8Image img = render_ocean_image(r, camera(5, -10), s, flat, 0.0, 64, 36, logger());
  EXPECT_TRUE(captured.has("ocean.setting_clamped", "ior")) << captured.dump();
  EXPECT_TRUE(captured.has("ocean.setting_clamped", "exposure"));
  EXPECT_TRUE(captured.has("ocean.setting_clamped", "turbidity"));
  EXPECT_GT(mean_luma_rows(img, 30, 36), 5.0) << "the flat sea is still drawn";
  // NaN in every float setting takes the struct's documented default.
  gl::OceanRenderSettings nan;
  for (float* f : {&nan.sun_elevation_deg, &nan.sun_azimuth_deg, &nan.turbidity, &nan.overcast, &nan.exposure,
                   &nan.visibility_m, &nan.ior, &nan.water_turbidity, &nan.subsurface, &nan.foam_intensity,
                   &nan.foam_albedo, &nan.foam_jacobian_threshold, &nan.foam_softness})
    *f = std::nanf("");
  const Rgba8Image with_nan = render_ocean_image(r, camera(5, -10), nan, flat, 0.0, 48, 27, logger());
  const Rgba8Image with_defaults =
      render_ocean_image(r, camera(5, -10), gl::OceanRenderSettings{}, flat, 0.0, 48, 27, logger());
  EXPECT_TRUE(with_nan.pixels == with_defaults.pixels) << "NaN settings must fall back to the defaults";
  auto rt = gl::RenderTarget::create(16, 16, logger());
  ASSERT_TRUE(rt.ok());
  rt->bind();
  const gl::OceanFrameStats st = r.render(camera(5, -10), s, flat, 0.0, {.viewport = {0, 0, 0, 16}});
  EXPECT_TRUE(captured.has("ocean.bad_viewport"));
  EXPECT_EQ(st.vertices, 0u);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // A bad mesh description falls back to the default mesh, saying so.
  gl::OceanSceneDesc bad = small_ocean_scene();
  bad.mesh.ring_half_cells = 3;
  gl::OceanRenderer r2(shaders, logger(), bad);
  EXPECT_TRUE(captured.has("ocean.bad_parameter", "ring_half_cells"));
  EXPECT_EQ(r2.desc().mesh.ring_half_cells, OceanMeshDesc{}.ring_half_cells);
  MAREA_VERIFY_NO_GL_ERROR();
}

// Golden images: each sea preset at noon, and each time of day over a
// Beaufort 4 sea. Update with MAREA_UPDATE_GOLDENS=1 (scripts/update-goldens.sh).
struct GoldenCase {
  const char* name;
  SeaPresetId sea;
  TimeOfDayId tod;
};

class OceanGoldenGLTest : public GLTest, public ::testing::WithParamInterface<GoldenCase> {};

TEST_P(OceanGoldenGLTest, MatchesTheGolden) {
  const GoldenCase& g = GetParam();
  gl::ShaderLibrary shaders(logger());
  gl::OceanSimulation sim = preset_simulation(sea_preset(g.sea), shaders, logger());
  gl::OceanRenderer r(shaders, logger(), small_ocean_scene());
  const TimeOfDayPreset& tod = time_of_day_preset(g.tod);
  const Rgba8Image img = render_ocean_image(r, camera(10, -8, yaw_toward(tod.sun_azimuth_deg + 30)), settings_for(tod),
                                            sim, 20.0, kW, kH, logger());
  MAREA_VERIFY_NO_GL_ERROR();
  const ImageDiff d = compare_to_golden(img, g.name, 48.0, 1.5);
  EXPECT_TRUE(d.ok) << d.message << " (max " << d.max_delta << ", mean " << d.mean_delta << ")";
}

INSTANTIATE_TEST_SUITE_P(
    Presets, OceanGoldenGLTest,
    ::testing::Values(GoldenCase{"ocean_calm_noon", SeaPresetId::calm, TimeOfDayId::noon},
                      GoldenCase{"ocean_beaufort4_noon", SeaPresetId::beaufort4, TimeOfDayId::noon},
                      GoldenCase{"ocean_beaufort6_noon", SeaPresetId::beaufort6, TimeOfDayId::noon},
                      GoldenCase{"ocean_beaufort8_noon", SeaPresetId::beaufort8, TimeOfDayId::noon},
                      GoldenCase{"ocean_beaufort4_sunrise", SeaPresetId::beaufort4, TimeOfDayId::sunrise},
                      GoldenCase{"ocean_beaufort4_sunset", SeaPresetId::beaufort4, TimeOfDayId::sunset},
                      GoldenCase{"ocean_beaufort4_overcast", SeaPresetId::beaufort4, TimeOfDayId::overcast}),
    [](const ::testing::TestParamInfo<GoldenCase>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace marea::test
