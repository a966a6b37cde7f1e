// Reflected rays that point below the horizon meet another wave and show
// the sea (ocean/sea_below_horizon.glsl), not a grey copy of the sky; and
// the Beaufort 8 foreground reads as water, as saturated as Beaufort 4's.
// Measured on the images with the renderer's own outputs telling the
// pixels apart: the foam output (foam_height_depth) keeps only water
// without foam, the normal output gives each pixel's reflected ray.
//   * foreground water: sea pixels at least 20 rows below the horizon
//     with no foam drawn (coverage 0);
//   * saturation: HSV's (max - min) / max of the displayed sRGB pixel.
#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/frame_constants.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/ocean_render_support.hpp"
#include "gl/ocean_renderer_sky.hpp"
#include "marea/gl/sky.hpp"
#include "marea/water_optics.hpp"

namespace marea::test {
namespace {

constexpr int kW = 320, kH = 180;
constexpr float kPitch = -8.0f, kFov = 55.0f;
constexpr double kPi = 3.14159265358979323846;

class OceanSubHorizonGLTest : public GLTest {};

struct Foreground {
  double sat_all = 0;      // mean saturation of the foreground water
  double sat_down = 0;     // of those whose reflected ray points below the horizon
  double sat_up = 0;       // and above it
  double sat_grazing = 0;  // of the sea just below the horizon
  int n_all = 0, n_down = 0, n_grazing = 0;
};

double saturation(const Rgba8Image& img, int x, int yt) {
  const uint8_t* p = &img.pixels[(static_cast<size_t>(yt) * kW + static_cast<size_t>(x)) * 4];
  const int mx = std::max({p[0], p[1], p[2]}), mn = std::min({p[0], p[1], p[2]});
  return mx > 0 ? static_cast<double>(mx - mn) / mx : 0.0;
}

Foreground measure(gl::OceanRenderer& ocean, const Camera& cam, const gl::OceanRenderSettings& s,
                   const gl::OceanSimulation& sim, double t, const Logger& log, const std::string& name) {
  const FrameView view = gl::OceanRenderer::frame_view(cam, static_cast<float>(kW) / kH);
  const glm::dmat4 inv = glm::inverse(glm::dmat4(view.projection) * glm::dmat4(view.view));
  const Rgba8Image img = render_ocean_image(ocean, cam, s, sim, t, kW, kH, log);
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name + ".png", img);
  EngineTarget target(kW, kH, GL_RGBA32F);
  auto aov = [&](gl::OceanAov a) {
    gl::OceanRenderSettings sa = s;
    sa.aov = a;
    sa.draw_sky = false;
    target.bind();
    ocean.render(view, sa, sim, t, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    return target.read_colour();
  };
  const std::vector<float> fhd = aov(gl::OceanAov::foam_height_depth), nrm = aov(gl::OceanAov::normal);
  const int first_row = static_cast<int>(std::ceil(horizon_row(kPitch, kFov, kH))) + 20;
  Foreground f;
  // The sea seen at grazing: the first rows below the horizon, 0.3-1.5 deg
  // down (what a downward reflected ray meets, seen directly).
  const int h0 = static_cast<int>(std::ceil(horizon_row(kPitch, kFov, kH)));
  for (int yt = h0 + 1; yt < h0 + 5; ++yt)
    for (int x = 0; x < kW; ++x) {
      const size_t i = (static_cast<size_t>(kH - 1 - yt) * kW + static_cast<size_t>(x)) * 4;
      if (!(fhd[i + 2] > 0.0f) || fhd[i] > 0.02f) continue;  // far off, the foam's mean coverage is never 0
      f.sat_grazing += saturation(img, x, yt);
      ++f.n_grazing;
    }
  f.sat_grazing /= std::max(f.n_grazing, 1);
  for (int yt = first_row; yt < kH; ++yt) {
    for (int x = 0; x < kW; ++x) {
      const size_t i = (static_cast<size_t>(kH - 1 - yt) * kW + static_cast<size_t>(x)) * 4;  // GL rows
      if (!(fhd[i + 2] > 0.0f) || fhd[i] > 0.0f) continue;                                    // sky, or foam drawn
      const double nx = 2.0 * (x + 0.5) / kW - 1.0, ny = 1.0 - 2.0 * (yt + 0.5) / kH;
      const glm::dvec4 a = inv * glm::dvec4(nx, ny, -1.0, 1.0), b = inv * glm::dvec4(nx, ny, 0.0, 1.0);
      const glm::dvec3 d = glm::normalize(glm::dvec3(b) / b.w - glm::dvec3(a) / a.w);
      const glm::dvec3 n = glm::normalize(glm::dvec3(nrm[i], nrm[i + 1], nrm[i + 2]));
      const double r_y = (d - 2.0 * glm::dot(d, n) * n).y;
      const double sat = saturation(img, x, yt);
      f.sat_all += sat;
      ++f.n_all;
      if (r_y < 0.0) {
        f.sat_down += sat;
        ++f.n_down;
      } else {
        f.sat_up += sat;
      }
    }
  }
  f.sat_up /= std::max(f.n_all - f.n_down, 1);
  f.sat_down /= std::max(f.n_down, 1);
  f.sat_all /= std::max(f.n_all, 1);
  std::printf(
      "%s: %d foreground water pixels, saturation %.3f; reflected below the horizon %d (%.1f%%): %.3f, "
      "above: %.3f; the sea just below the horizon %.3f\n",
      name.c_str(), f.n_all, f.sat_all, f.n_down, 100.0 * f.n_down / std::max(f.n_all, 1), f.sat_down, f.sat_up,
      f.sat_grazing);
  return f;
}

TEST_F(OceanSubHorizonGLTest, TheBeaufort8ForegroundIsWaterAsSaturatedAsBeaufort4s) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const double t = 20.0;
  const gl::OceanSimulation b4 = preset_simulation(sea_preset(SeaPresetId::beaufort4), shaders, logger(), t);
  const gl::OceanSimulation b8 = preset_simulation(sea_preset(SeaPresetId::beaufort8), shaders, logger(), t);
  gl::OceanRenderSettings s = settings_for(*find_time_of_day("noon"));
  s.aerial_perspective = false;  // the haze would grey the distant sea
  Camera cam;
  cam.position = {0.0f, 10.0f, 0.0f};
  cam.pitch_deg = kPitch;
  cam.fov_y_deg = kFov;
  // Two headings: the sun behind (the sky's reflection and the body's
  // colour), and 30 degrees beside the sun ahead, as the CLI's default view.
  // Toward a 62-degree sun the Beaufort 8 glitter covers the foreground:
  // the facets that send the sun into a ray 8-35 degrees down tilt 13-27
  // degrees, slopes 0.24-0.51, within 2.3 sigma of Beaufort 8's slopes
  // (mss 0.10) but 2.6-5.3 sigma of Beaufort 4's (0.037). That whitens the
  // water as it should (its width is the waves', ocean_glitter_gl_test), so
  // there the comparison is of the water without the sun's lobe, and the
  // figure with it is printed.
  struct View {
    float yaw;
    bool glitter;
    const char* tag;
    bool asserted;
  };
  for (const View& vw : {View{0.0f, true, "sun_behind", true}, View{150.0f, false, "toward_sun_no_glitter", true},
                         View{150.0f, true, "toward_sun", false}}) {
    cam.yaw_deg = vw.yaw;
    gl::OceanRenderSettings sv = s;
    sv.sun_specular = vw.glitter;
    const std::string tag = vw.tag;
    const Foreground f4 = measure(ocean, cam, sv, b4, t, logger(), "ocean_foreground_b4_" + tag);
    const Foreground f8 = measure(ocean, cam, sv, b8, t, logger(), "ocean_foreground_b8_" + tag);
    ASSERT_GT(f4.n_all, 1000);
    ASSERT_GT(f8.n_all, 1000);
    std::printf("%s: Beaufort 8 / Beaufort 4 foreground saturation %.3f\n", tag.c_str(), f8.sat_all / f4.sat_all);
    if (vw.asserted) {
      EXPECT_NEAR(f8.sat_all / f4.sat_all, 1.0, 0.2) << tag;
    }
    // What a downward reflection shows is the sea at grazing: never greyer
    // than the sea seen there directly.
    if (f8.n_down >= 20) {
      EXPECT_GE(f8.sat_down, f8.sat_grazing) << tag;
    }
  }
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanSubHorizonGLTest, TheSkyMapIsRenderedAgainOnlyWhenTheSeaChanges) {
  // The sea's part of the map (its mss, body colour, ior, Fresnel model)
  // is fixed for a simulation and the light: steady frames reuse the map.
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  gl::OceanSimulation b4 = preset_simulation(sea_preset(SeaPresetId::beaufort4), shaders, logger(), 20.0, 32);
  const gl::OceanSimulation b8 = preset_simulation(sea_preset(SeaPresetId::beaufort8), shaders, logger(), 20.0, 32);
  gl::OceanRenderSettings s;
  const Camera cam;
  auto frame = [&](const gl::OceanSimulation& sim, double t) {
    auto rt = gl::RenderTarget::create(64, 36, logger());
    if (!rt) return false;
    rt->bind();
    const bool updated =
        ocean.render(cam, s, sim, t, {.viewport = {0, 0, 64, 36}, .clear = gl::ClearMode::all}).sky_updated;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return updated;
  };
  EXPECT_TRUE(frame(b4, 20.0)) << "the first frame renders the map";
  b4.update(20.5);
  EXPECT_FALSE(frame(b4, 20.5)) << "the same sea a moment later: the same map";
  EXPECT_TRUE(frame(b8, 20.5)) << "another sea state";
  s.water_turbidity = 2.0f;
  EXPECT_TRUE(frame(b8, 20.5)) << "another body colour";
  s.fresnel = gl::FresnelModel::exact;
  EXPECT_TRUE(frame(b8, 20.5)) << "another Fresnel model";
  EXPECT_FALSE(frame(b8, 20.5));
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanSubHorizonGLTest, TheSkyMapBelowTheHorizonHoldsTheSeaSeenThere) {
  // The radiance the sky map holds along a ray eps below the horizon (the
  // other wave such a reflected ray meets) against the sea the renderer
  // draws seen eps below the horizon: sky reflection and body colour only
  // (the map carries no sun, no foam; no haze), linear, Beaufort 8 and 4.
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  const double t = 20.0;
  gl::OceanRenderSettings s = settings_for(*find_time_of_day("noon"));
  s.sun_specular = s.foam = s.subsurface_scattering = s.aerial_perspective = false;
  constexpr float kFovSide = 30.0f;
  Camera cam;
  cam.position = {0.0f, 10.0f, 0.0f};
  cam.yaw_deg = 90.0f;  // toward +X: the map's +X face
  cam.pitch_deg = 0.0f;
  cam.fov_y_deg = kFovSide;
  const FrameView view = gl::OceanRenderer::frame_view(cam, static_cast<float>(kW) / kH);
  EngineTarget target(kW, kH, GL_RGBA32F);
  ASSERT_TRUE(target.complete());
  constexpr int kFace = 64;
  gl::Sky preetham(shaders, logger(), kFace);
  preetham.update({.sun_elevation_deg = s.sun_elevation_deg,
                   .sun_azimuth_deg = s.sun_azimuth_deg,
                   .turbidity = s.turbidity,
                   .ground_albedo = 0.2});
  gl::OceanSky map(shaders, logger(), kFace);
  const gl::detail::OceanRadiometry light =
      gl::detail::ocean_radiometry(s, preetham.model(), gl::overcast_irradiance_of(preetham.model()));
  const glm::vec3 body = glm::vec3(optics::body_radiance(gl::detail::water_optics_of(s.water_turbidity),
                                                         gl::detail::ocean_downwelling(light, s.ior)));
  auto lum = [](const float* c) {
    return 0.2126 * static_cast<double>(c[0]) + 0.7152 * static_cast<double>(c[1]) + 0.0722 * static_cast<double>(c[2]);
  };
  for (const SeaPresetId id : {SeaPresetId::beaufort4, SeaPresetId::beaufort8}) {
    constexpr int kTimes = 3;
    constexpr double kEps[3] = {2.0, 5.0, 10.0};
    double l_sea[3] = {0, 0, 0};
    glm::dvec3 c_sea[3] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    double mss = 0;
    for (int k = 0; k < kTimes; ++k) {
      // Three instants 7 s apart: the waves move on under the fixed rows.
      const double tk = t + 7.0 * k;
      const gl::OceanSimulation sim = preset_simulation(sea_preset(id), shaders, logger(), tk);
      target.bind();
      const gl::OceanFrameStats st =
          ocean.render(view, s, sim, tk, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
      mss = st.resolved_mss + st.sub_cascade_mss;
      const std::vector<float> img = target.read_colour();
      for (int e = 0; e < 3; ++e) {
        // The rows within 0.5 deg of eps below the horizon, every column.
        const double tan_half = std::tan(0.5 * static_cast<double>(kFovSide) * kPi / 180.0);
        const int y0 = static_cast<int>(0.5 * kH * (1.0 + std::tan((kEps[e] - 0.5) * kPi / 180.0) / tan_half));
        const int y1 = static_cast<int>(0.5 * kH * (1.0 + std::tan((kEps[e] + 0.5) * kPi / 180.0) / tan_half));
        double sum = 0;
        int n = 0;
        for (int yt = y0; yt <= y1; ++yt)
          for (int x = 0; x < kW; ++x, ++n) {
            const float* c = &img[(static_cast<size_t>(kH - 1 - yt) * kW + static_cast<size_t>(x)) * 4];
            sum += lum(c);
            c_sea[e] += glm::dvec3(c[0], c[1], c[2]);
          }
        // linear_hdr is radiance times the exposure.
        l_sea[e] += sum / n / static_cast<double>(light.exposure) / kTimes;
      }
    }
    ASSERT_TRUE(map.update(
        preetham, 0.0f, {.mss = static_cast<float>(mss), .body_radiance = body, .ior = s.ior, .fresnel_exact = false},
        true));
    std::vector<float> face(static_cast<size_t>(kFace) * kFace * 4);
    glBindTexture(GL_TEXTURE_CUBE_MAP, map.cubemap().id);
    glGetTexImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, GL_FLOAT, face.data());
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    for (int e = 0; e < 3; ++e) {
      // The map's +X face looks along (1, -v, -u): the row v = tan(eps), the middle columns.
      const int row = static_cast<int>((std::tan(kEps[e] * kPi / 180.0) + 1.0) * 0.5 * kFace);
      double l_map = 0;
      glm::dvec3 c_map(0.0);
      for (int u = kFace / 2 - 2; u < kFace / 2 + 2; ++u) {
        const float* c = &face[(static_cast<size_t>(row) * kFace + static_cast<size_t>(u)) * 4];
        l_map += lum(c) / 4.0;
        c_map += glm::dvec3(c[0], c[1], c[2]);
      }
      // Colour: the blue channel's share of the radiance (grey: 1/3).
      const double b_sea = c_sea[e].b / (c_sea[e].r + c_sea[e].g + c_sea[e].b);
      const double b_map = c_map.b / (c_map.r + c_map.g + c_map.b);
      std::printf(
          "%s (mss %.4f), %4.1f deg below the horizon: sea drawn %.3f, sky map %.3f kcd/m^2 (ratio %.3f); "
          "blue share %.3f drawn, %.3f map\n",
          sea_preset(id).name, mss, kEps[e], l_sea[e], l_map, l_map / l_sea[e], b_sea, b_map);
      // The colour is the sea's; the radiance a little below the drawn
      // sea's, which shows more sky at grazing views: normals the mip-mapped
      // slopes turn away from the eye are lifted to n.v = 0.02 (F ~ 0.9),
      // and the unresolved roughness blurs the bright horizon in.
      EXPECT_NEAR(b_map, b_sea, 0.03) << sea_preset(id).name << " " << kEps[e] << " deg";
      EXPECT_GT(l_map / l_sea[e], 0.5) << sea_preset(id).name << " " << kEps[e] << " deg";
      EXPECT_LT(l_map / l_sea[e], 1.1) << sea_preset(id).name << " " << kEps[e] << " deg";
    }
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
