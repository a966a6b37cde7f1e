// Waves in silhouette at the horizon: from 2 m above a Beaufort 8 sea
// (Hs 5.6 m) the crests nearer than a few kilometres stand above the eye,
// so the line where sea meets sky is broken by them; over a still sea it
// is straight. Measured on the renderer's distance output (OceanAov::
// foam_height_depth, the sky left black): per column, the topmost row the
// sea covers; its largest deviation from the least-squares straight line
// through them, in rows.
#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/ocean_render_support.hpp"

namespace marea::test {
namespace {

constexpr int kW = 320, kH = 180;
constexpr float kFovDeg = 4.0f;  // 45 rows per degree: a crest 1 m above the eye 300 m out stands ~8.6 rows

class OceanHorizonGLTest : public GLTest {};

struct HorizonLine {
  std::vector<double> top;  // per column: rows from the top of the image to the first sea pixel
  double max_dev = 0;       // largest |top - fitted line|, rows
  double std_dev = 0;       // rms about the line, rows
  double mean = 0;
};

HorizonLine horizon_line(const std::vector<float>& aov) {
  HorizonLine h;
  h.top.assign(kW, kH);
  for (int x = 0; x < kW; ++x) {
    for (int yt = 0; yt < kH; ++yt) {
      const int y = kH - 1 - yt;  // GL rows from the bottom
      const size_t i = (static_cast<size_t>(y) * kW + static_cast<size_t>(x)) * 4;
      if (aov[i + 2] > 0.0f) {  // a distance: the sea
        h.top[static_cast<size_t>(x)] = yt;
        break;
      }
    }
  }
  // Least-squares line top = a + b x.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int x = 0; x < kW; ++x) {
    sx += x;
    sy += h.top[static_cast<size_t>(x)];
    sxx += static_cast<double>(x) * x;
    sxy += x * h.top[static_cast<size_t>(x)];
  }
  const double n = kW, b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
  double ss = 0;
  for (int x = 0; x < kW; ++x) {
    const double d = h.top[static_cast<size_t>(x)] - (a + b * x);
    h.max_dev = std::max(h.max_dev, std::abs(d));
    ss += d * d;
  }
  h.std_dev = std::sqrt(ss / n);
  h.mean = sy / n;
  return h;
}

// The silhouette the simulation's own sea casts (the CPU twin, full
// resolution, no level of detail): per column, march the ground line under
// the column's ray from 3 m to 6 km and project every surface point
// (x, h(x, z), z); the topmost row any of them reaches. Flat geometry, as
// the renderer's (no Earth curvature: its dip from 2 m is 0.045 deg).
// `dist`: per column, how far out the point that makes it stands, m.
std::vector<double> cpu_silhouette(const Ocean& sea, const FrameView& v, std::vector<double>& dist) {
  const glm::dmat4 vp = glm::dmat4(v.projection) * glm::dmat4(v.view);
  const glm::dmat4 inv = glm::inverse(vp);
  std::vector<double> top(kW, kH);
  dist.assign(kW, 0.0);
  std::vector<QueryPoint> pts;
  std::vector<double> h;
  for (int x = 0; x < kW; ++x) {
    const double nx = 2.0 * (x + 0.5) / kW - 1.0;
    const glm::dvec4 a = inv * glm::dvec4(nx, 0.0, -1.0, 1.0), b = inv * glm::dvec4(nx, 0.0, 0.0, 1.0);
    glm::dvec3 d = glm::dvec3(b) / b.w - glm::dvec3(a) / a.w;
    d.y = 0.0;
    d = glm::normalize(d);
    pts.clear();
    for (double s = 3.0; s < 6000.0; s += std::max(0.5, s / 300.0))
      pts.push_back({.x_m = static_cast<double>(v.eye.x) + s * d.x, .z_m = static_cast<double>(v.eye.z) + s * d.z});
    h.assign(pts.size(), 0.0);
    if (!sea.query_heights(pts, h).ok()) return top;
    for (size_t i = 0; i < pts.size(); ++i) {
      const glm::dvec4 c = vp * glm::dvec4(pts[i].x_m, h[i], pts[i].z_m, 1.0);
      const double row = 0.5 * kH * (1.0 - c.y / c.w);  // rows from the top, continuous
      if (row < top[static_cast<size_t>(x)]) {
        top[static_cast<size_t>(x)] = row;
        dist[static_cast<size_t>(x)] =
            std::hypot(pts[i].x_m - static_cast<double>(v.eye.x), pts[i].z_m - static_cast<double>(v.eye.z));
      }
    }
  }
  return top;
}

TEST_F(OceanHorizonGLTest, CrestsBreakTheHorizonOfARoughSeaAndAStillSeaKeepsItStraight) {
  gl::ShaderLibrary shaders(logger());
  // The default mesh (M = 32): the crests that make the silhouette stand
  // 0.9-2.9 km out (quartiles of the simulation's, below), where the test
  // meshes' (M = 16) 64-128 m cells cannot carry a 148 m wave.
  gl::OceanRenderer ocean(shaders, logger(), gl::OceanSceneDesc{});
  Camera cam;
  cam.position = {0.0f, 2.0f, 0.0f};
  cam.yaw_deg = 0.0f;
  cam.pitch_deg = 0.0f;
  cam.fov_y_deg = kFovDeg;
  const FrameView view = gl::OceanRenderer::frame_view(cam, static_cast<float>(kW) / kH);
  EngineTarget target(kW, kH, GL_RGBA32F);
  ASSERT_TRUE(target.complete());
  const double t = 20.0;
  auto measure = [&](const gl::OceanSimulation& sim, const char* name) {
    gl::OceanRenderSettings s;
    s.draw_sky = false;
    s.aov = gl::OceanAov::foam_height_depth;
    target.bind();
    ocean.render(view, s, sim, t, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    const std::vector<float> aov = target.read_colour();
    const HorizonLine h = horizon_line(aov);
    // The picture, for the docs.
    s.aov = gl::OceanAov::none;
    s.draw_sky = true;
    target.bind();
    ocean.render(view, s, sim, t, {.clear = gl::ClearMode::all});
    target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name + ".png");
    std::printf(
        "%s: horizon row mean %.2f (geometric %.2f), std about the fitted line %.2f rows, max deviation %.2f rows\n",
        name, h.mean, horizon_row(0.0, kFovDeg, kH), h.std_dev, h.max_dev);
    return h;
  };
  const gl::OceanSimulation still;  // default-constructed: no textures, a flat sea
  const HorizonLine flat = measure(still, "ocean_horizon_still");
  // Flat: one straight row (rasterisation may split it between two).
  EXPECT_LE(flat.max_dev, 1.0);
  const gl::OceanSimulation b8 = preset_simulation(sea_preset(SeaPresetId::beaufort8), shaders, logger(), t);
  const HorizonLine rough = measure(b8, "ocean_horizon_beaufort8");
  ASSERT_NE(b8.ocean(), nullptr);
  std::vector<double> dist;
  const std::vector<double> cpu = cpu_silhouette(*b8.ocean(), view, dist);
  double cmin = kH, cmean = 0, rmean = 0;
  for (int x = 0; x < kW; ++x) {
    cmin = std::min(cmin, cpu[static_cast<size_t>(x)]);
    cmean += cpu[static_cast<size_t>(x)] / kW;
    rmean += rough.top[static_cast<size_t>(x)] / kW;
  }
  std::sort(dist.begin(), dist.end());
  std::printf("the simulation's silhouette crests stand %.0f / %.0f / %.0f m out (quartiles)\n", dist[kW / 4],
              dist[kW / 2], dist[3 * kW / 4]);
  double sxy = 0, sxx = 0, syy = 0;
  for (int x = 0; x < kW; ++x) {
    const double a = cpu[static_cast<size_t>(x)] - cmean, b = rough.top[static_cast<size_t>(x)] - rmean;
    sxy += a * b;
    sxx += a * a;
    syy += b * b;
  }
  std::printf(
      "simulation's silhouette: mean row %.2f, highest %.2f, std %.2f rows; rendered mean %.2f, highest %.2f; "
      "correlation %.3f\n",
      cmean, cmin, std::sqrt(sxx / kW), rmean, *std::min_element(rough.top.begin(), rough.top.end()),
      sxy / std::sqrt(sxx * syy + 1e-12));
  const double corr = sxy / std::sqrt(sxx * syy + 1e-12);
  // Broken: somewhere a crest stands more than the flat sea's rasterisation
  // (its largest deviation, 0-1 row) above the line, and the bumps are the
  // sea's own crests: the rendered line follows the simulation's silhouette.
  EXPECT_GT(rough.max_dev, flat.max_dev + 1.0);
  EXPECT_GT(rough.std_dev, 0.2);
  EXPECT_GT(corr, 0.5) << "the rendered horizon's bumps are not the simulation's crests";
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
