// The sun's glitter measured as Cox & Munk (1954) measured it. They
// photographed the glitter pattern from an aircraft and inverted it: each
// point of the image sees the sun only through facets of one slope (the one
// whose normal halves the sun and the eye), so the mean radiance there is
// proportional to the probability density of that slope,
//   L = E_sun rho(omega) p(zx, zy) / (4 cos(theta_v) cos^4(beta))
// (their Eq. 5; omega the angle of incidence on the facet, beta its tilt,
// theta_v the view's zenith angle). We render the sea in linear radiance
// looking straight down with the sun at the zenith, invert every pixel the
// same way, fit a Gaussian to ln p over slope space and compare its
// variance with the spectrum's total mean-square slope (resolved cascades
// plus the unresolved rest: marea/unresolved_slope.hpp), Elfouhaily et al.
// (1997) at three winds. The glitter is nothing but the waves: if the
// renderer fudged its width, this would fail.
#include <epoxy/gl.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "gl/engine_frame_support.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/optics.hpp"
#include "marea/unresolved_slope.hpp"

namespace marea::test {
namespace {

constexpr int kSize = 160;            // square image, px
constexpr float kFovDeg = 100.0f;     // +-50 deg from the nadir: facet tilts to 25 deg, slopes to 0.47
constexpr float kAltitudeM = 120.0f;  // as Cox & Munk's aircraft, high enough that a pixel averages waves
constexpr double kBin = 0.025;        // slope bin width
constexpr int kBins = 40;             // bins per axis, slopes -0.5..0.5

class OceanGlitterGLTest : public GLTest {};

// The sea of an Elfouhaily spectrum at `wind`, fully developed, 64^2 x 4
// cascades on the CPU path (deterministic).
gl::OceanSimulation elfouhaily_sea(double wind, const gl::ShaderLibrary& shaders, const Logger& log, double t) {
  gl::OceanSimDesc d;
  d.ocean.spectrum.type = SpectrumType::elfouhaily;
  d.ocean.spectrum.wind_speed_mps = wind;
  d.ocean.spectrum.inverse_wave_age = 0.84;
  d.ocean.spectrum.capillary = true;
  d.ocean.resolution = 64;
  d.ocean.cascade_count = 4;
  d.ocean.seed = 11;
  d.path = gl::OceanSimPath::cpu_upload;
  d.timers = false;
  gl::OceanSimulation sim = gl::OceanSimulation::create(d, shaders, log);
  sim.update(t);
  return sim;
}

// The unit ray from the eye through pixel (px, py) (GL rows from the bottom).
glm::dvec3 pixel_ray(const glm::dmat4& inv_vp, int px, int py) {
  const double nx = 2.0 * (px + 0.5) / kSize - 1.0, ny = 2.0 * (py + 0.5) / kSize - 1.0;
  const glm::dvec4 a = inv_vp * glm::dvec4(nx, ny, -1.0, 1.0), b = inv_vp * glm::dvec4(nx, ny, 0.0, 1.0);
  return glm::normalize(glm::dvec3(b) / b.w - glm::dvec3(a) / a.w);
}

struct SlopeHistogram {
  std::vector<double> sum = std::vector<double>(kBins * kBins, 0.0);  // of p over the bin's pixels
  std::vector<int> count = std::vector<int>(kBins * kBins, 0);
  double mean(int i) const { return count[i] ? sum[i] / count[i] : 0.0; }
};

// Cox & Munk's inversion of one linear-radiance image: per pixel, the slope
// that reflects the sun (zenith) into the eye and p from Eq. 5 with the
// Fresnel reflectance and the geometric factors divided out.
void accumulate(const std::vector<float>& rgba, const glm::dmat4& inv_vp, double ior, SlopeHistogram& hist) {
  const glm::dvec3 sun(0.0, 1.0, 0.0);
  for (int py = 0; py < kSize; ++py) {
    for (int px = 0; px < kSize; ++px) {
      const glm::dvec3 v = -pixel_ray(inv_vp, px, py);  // toward the eye
      const glm::dvec3 h = glm::normalize(sun + v);     // the reflecting facet's normal
      // n = (-zx, 1, -zy) / |..| -> zx = -h.x / h.y.
      const double zx = -h.x / h.y, zy = -h.z / h.y;
      const int bx = static_cast<int>(std::floor(zx / kBin + 0.5 * kBins));
      const int by = static_cast<int>(std::floor(zy / kBin + 0.5 * kBins));
      if (bx < 0 || by < 0 || bx >= kBins || by >= kBins) continue;
      const size_t i = (static_cast<size_t>(py) * kSize + static_cast<size_t>(px)) * 4;
      const double l = static_cast<double>(rgba[i] + rgba[i + 1] + rgba[i + 2]) / 3.0;
      const double rho = optics::fresnel_dielectric(glm::dot(v, h), 1.0, ior);
      const double cos_b = h.y, cos_v = v.y;
      hist.sum[by * kBins + bx] += l * cos_v * std::pow(cos_b, 4.0) / rho;
      hist.count[by * kBins + bx] += 1;
    }
  }
}

struct GaussianFit {
  double mss = 0;        // trace of the covariance (both axes)
  double var_major = 0;  // principal variances
  double var_minor = 0;
  std::array<double, 6> c{};  // ln p = c0 + c1 x + c2 y + c3 x^2 + c4 x y + c5 y^2
  int bins = 0;
  bool ok = false;
};

// Solves the 6x6 normal equations by Gaussian elimination with pivoting.
bool solve6(std::array<std::array<double, 7>, 6>& m, std::array<double, 6>& x) {
  for (int c = 0; c < 6; ++c) {
    int piv = c;
    for (int r = c + 1; r < 6; ++r)
      if (std::abs(m[r][c]) > std::abs(m[piv][c])) piv = r;
    if (std::abs(m[piv][c]) < 1e-300) return false;
    std::swap(m[c], m[piv]);
    for (int r = 0; r < 6; ++r) {
      if (r == c) continue;
      const double f = m[r][c] / m[c][c];
      for (int k = c; k < 7; ++k) m[r][k] -= f * m[c][k];
    }
  }
  for (int c = 0; c < 6; ++c) x[c] = m[c][6] / m[c][c];
  return true;
}

// Least squares of ln p against a quadratic in the slopes, each bin weighted
// by its pixel count, over bins whose density is at least `floor_frac` of
// the largest (the tails are few pixels and mostly noise of the resolved
// waves). ln p = const - 1/2 s^T S^-1 s + ..., so S = -1/2 Q^-1.
GaussianFit fit_gaussian(const SlopeHistogram& hist, double floor_frac) {
  GaussianFit f;
  double pmax = 0;
  for (int i = 0; i < kBins * kBins; ++i)
    if (hist.count[i] >= 4) pmax = std::max(pmax, hist.mean(i));
  std::array<std::array<double, 7>, 6> m{};
  for (int by = 0; by < kBins; ++by) {
    for (int bx = 0; bx < kBins; ++bx) {
      const int i = by * kBins + bx;
      const double p = hist.mean(i);
      if (hist.count[i] < 4 || p < floor_frac * pmax) continue;
      const double x = (bx + 0.5 - 0.5 * kBins) * kBin, y = (by + 0.5 - 0.5 * kBins) * kBin;
      const std::array<double, 6> b{1.0, x, y, x * x, x * y, y * y};
      const double w = hist.count[i], lp = std::log(p);
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) m[r][c] += w * b[r] * b[c];
        m[r][6] += w * b[r] * lp;
      }
      ++f.bins;
    }
  }
  if (f.bins < 12 || !solve6(m, f.c)) return f;
  // Q = [[c3, c4/2], [c4/2, c5]], S = -1/2 Q^-1.
  const double q11 = f.c[3], q12 = 0.5 * f.c[4], q22 = f.c[5];
  const double det = q11 * q22 - q12 * q12;
  if (!(det > 0) || !(q11 < 0)) return f;
  const double s11 = -0.5 * q22 / det, s22 = -0.5 * q11 / det, s12 = 0.5 * q12 / det;
  f.mss = s11 + s22;
  const double tr = 0.5 * (s11 + s22), d = std::sqrt(std::max(0.25 * (s11 - s22) * (s11 - s22) + s12 * s12, 0.0));
  f.var_major = tr + d;
  f.var_minor = tr - d;
  f.ok = true;
  return f;
}

// The figure: the measured density over slope space (left) and the fitted
// Gaussian (right), each bin a 4x4 block, grey levels of p / p_max.
Rgba8Image slope_figure(const SlopeHistogram& hist, const GaussianFit& f) {
  constexpr int kCell = 4, kGap = 8;
  Rgba8Image img;
  img.width = 2 * kBins * kCell + kGap;
  img.height = kBins * kCell;
  img.pixels.assign(static_cast<size_t>(img.width) * img.height * 4, 255);
  double pmax = 0;
  for (int i = 0; i < kBins * kBins; ++i)
    if (hist.count[i] >= 4) pmax = std::max(pmax, hist.mean(i));
  auto fitted = [&](double x, double y) {
    return std::exp(f.c[0] + f.c[1] * x + f.c[2] * y + f.c[3] * x * x + f.c[4] * x * y + f.c[5] * y * y);
  };
  for (int by = 0; by < kBins; ++by) {
    for (int bx = 0; bx < kBins; ++bx) {
      const double x = (bx + 0.5 - 0.5 * kBins) * kBin, y = (by + 0.5 - 0.5 * kBins) * kBin;
      const int i = by * kBins + bx;
      const double vals[2] = {hist.count[i] >= 4 ? hist.mean(i) / pmax : 0.0, f.ok ? fitted(x, y) / pmax : 0.0};
      for (int panel = 0; panel < 2; ++panel) {
        const auto g = static_cast<uint8_t>(std::clamp(vals[panel], 0.0, 1.0) * 255.0 + 0.5);
        for (int dy = 0; dy < kCell; ++dy)
          for (int dx = 0; dx < kCell; ++dx) {
            const int X = panel * (kBins * kCell + kGap) + bx * kCell + dx;
            const int Y = (kBins - 1 - by) * kCell + dy;  // +zy up
            uint8_t* p = &img.pixels[(static_cast<size_t>(Y) * img.width + X) * 4];
            p[0] = p[1] = p[2] = g;
          }
      }
    }
  }
  return img;
}

TEST_F(OceanGlitterGLTest, GlitterSlopeVarianceIsTheSpectrumsMeanSquareSlope) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 90.0f;  // the glitter's centre at the nadir
  s.fresnel = gl::FresnelModel::exact;
  // Only the sun's reflection: nothing else lights the image.
  s.draw_sky = false;
  s.sky_reflection = false;
  s.body_colour = false;
  s.subsurface_scattering = false;
  s.foam = false;
  s.aerial_perspective = false;
  Camera cam;
  cam.position = {0.0f, kAltitudeM, 0.0f};
  cam.pitch_deg = -90.0f;
  cam.fov_y_deg = kFovDeg;
  const FrameView view = gl::OceanRenderer::frame_view(cam, 1.0f);
  const glm::dmat4 inv_vp = glm::inverse(glm::dmat4(view.projection) * glm::dmat4(view.view));
  EngineTarget target(kSize, kSize, GL_RGBA32F);
  ASSERT_TRUE(target.complete());

  std::printf("wind  resolved  unresolved  spectrum total  glitter fit (major, minor)  fit/total\n");
  for (const double wind : {3.0, 7.0, 12.0}) {
    SlopeHistogram hist;
    double resolved = 0, unresolved = 0;
    SpectrumDesc spec;
    // Three instants a wave period or more apart: the resolved waves'
    // pattern moves on, as Cox & Munk averaged over their photographs.
    for (const double t : {20.0, 31.0, 43.0}) {
      const gl::OceanSimulation sim = elfouhaily_sea(wind, shaders, logger(), t);
      target.bind();
      const gl::OceanFrameStats st =
          ocean.render(view, s, sim, t, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
      resolved = st.resolved_mss;
      unresolved = st.sub_cascade_mss;
      accumulate(target.read_colour(), inv_vp, s.ior, hist);
      if (t == 20.0) {
        char name[64];
        std::snprintf(name, sizeof name, "/ocean_glitter_nadir_u%02d.png", static_cast<int>(wind));
        // Display copy: the same render, tone-mapped.
        target.bind();
        ocean.render(view, s, sim, t, {.clear = gl::ClearMode::all});
        target.save_png(std::string(MAREA_TEST_OUTPUT_DIR) + name);
      }
    }
    spec.type = SpectrumType::elfouhaily;
    spec.wind_speed_mps = wind;
    spec.inverse_wave_age = 0.84;
    spec.capillary = true;
    const double total = mean_square_slope_between(spec, 1e-4, kSpectrumEndWavenumber);
    const GaussianFit fit = fit_gaussian(hist, 0.05);
    ASSERT_TRUE(fit.ok) << "wind " << wind << ": no Gaussian fits the glitter (" << fit.bins << " bins)";
    std::printf("%4.0f  %8.4f  %10.4f  %14.4f  %11.4f (%.4f, %.4f)  %9.3f\n", wind, resolved, unresolved, total,
                fit.mss, fit.var_major, fit.var_minor, fit.mss / total);
    char name[64];
    std::snprintf(name, sizeof name, "/ocean_glitter_slopes_u%02d.png", static_cast<int>(wind));
    write_png(std::string(MAREA_TEST_OUTPUT_DIR) + name, slope_figure(hist, fit));
    // The renderer's own bookkeeping holds the spectrum (what the fit tests
    // is the image, this is the input).
    EXPECT_NEAR(resolved + unresolved, total, 0.05 * total) << "wind " << wind;
    EXPECT_NEAR(fit.mss, total, 0.2 * total) << "wind " << wind << ": the glitter's slope variance";
  }
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(OceanGlitterGLTest, WithoutTheUnresolvedRoughnessTheGlitterIsTooNarrow) {
  // The same measurement can fail: without the slope variance the mips
  // average away (and the capillary rest), 120 m up the glitter holds only
  // what survives in the pixels' normals.
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = 90.0f;
  s.fresnel = gl::FresnelModel::exact;
  s.draw_sky = s.sky_reflection = s.body_colour = s.subsurface_scattering = s.foam = s.aerial_perspective = false;
  s.unresolved_roughness = false;
  Camera cam;
  cam.position = {0.0f, kAltitudeM, 0.0f};
  cam.pitch_deg = -90.0f;
  cam.fov_y_deg = kFovDeg;
  const FrameView view = gl::OceanRenderer::frame_view(cam, 1.0f);
  const glm::dmat4 inv_vp = glm::inverse(glm::dmat4(view.projection) * glm::dmat4(view.view));
  EngineTarget target(kSize, kSize, GL_RGBA32F);
  ASSERT_TRUE(target.complete());
  SlopeHistogram hist;
  double total = 0;
  for (const double t : {20.0, 31.0, 43.0}) {
    const gl::OceanSimulation sim = elfouhaily_sea(7.0, shaders, logger(), t);
    target.bind();
    const gl::OceanFrameStats st =
        ocean.render(view, s, sim, t, {.clear = gl::ClearMode::all, .output = gl::OutputEncoding::linear_hdr});
    total = st.resolved_mss + st.sub_cascade_mss;
    accumulate(target.read_colour(), inv_vp, s.ior, hist);
  }
  const GaussianFit fit = fit_gaussian(hist, 0.05);
  std::printf("wind 7 without the unresolved roughness: glitter fit %.4f of total %.4f (%.3f)\n", fit.mss, total,
              fit.mss / total);
  EXPECT_LT(fit.mss, 0.8 * total);
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
