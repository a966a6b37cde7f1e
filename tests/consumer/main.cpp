// Uses the installed marea through its public headers only, for real: the
// simulation core (Ocean, spectrum: create, update, query) and marea::gl (an
// ocean rendered headless into the consumer's own framebuffer). The GL
// context is the consumer's own business -- marea::gl never creates one --
// so a minimal surfaceless EGL context is made here, as an engine with its
// own context would (the optional marea::platform component is not used).
//
// Exit 0 when every check passes; 1 when a check fails; 77 only when no
// EGL/GL 4.5 context can be made at all (the sim checks still ran).
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <marea/camera.hpp>
#include <marea/gl/frame.hpp>
#include <marea/gl/ocean_renderer.hpp>
#include <marea/gl/ocean_simulation.hpp>
#include <marea/gl/program.hpp>
#include <marea/gl/render_target.hpp>
#include <marea/log.hpp>
#include <marea/ocean.hpp>
#include <marea/spectrum.hpp>
#include <marea/version.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

int failures = 0;
void check(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}

// The simulation core: a JONSWAP sea of 12 m/s, its significant height and
// a height query at a few points.
marea::OceanDesc sea() {
  return {.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 100},
          .resolution = 64,
          .cascade_count = 2,
          .seed = 3};
}

void check_sim(const marea::Logger& log) {
  const marea::SpectrumDesc spec = sea().spectrum;
  check(marea::validate(spec).ok(), "the spectrum validates");
  const double wp = marea::wind_sea_peak_omega(spec);
  check(wp > 0.5 && wp < 1.5, "JONSWAP peak omega " + std::to_string(wp) + " rad/s at 12 m/s, 100 km");
  check(marea::frequency_spectrum(spec, wp) > marea::frequency_spectrum(spec, 2 * wp), "the spectrum peaks");

  auto ocean = marea::Ocean::create(sea(), log);
  check(ocean.ok(), "Ocean::create");
  if (!ocean.ok()) return;
  ocean->update(10.0);
  double sum_sq = 0;
  int finite = 0;
  for (int i = 0; i < 16; ++i) {
    const marea::SurfaceSample s = ocean->query(3.7 * i, -2.1 * i);
    if (std::isfinite(s.height_m)) ++finite;
    sum_sq += s.height_m * s.height_m;
  }
  const double rms = std::sqrt(sum_sq / 16);
  check(finite == 16, "16 finite query heights");
  // Hs of a 12 m/s, 100 km sea is ~2.5 m: heights of tens of centimetres to metres.
  check(rms > 0.05 && rms < 5.0, "RMS queried height " + std::to_string(rms) + " m");
}

// A surfaceless EGL display and a GL 4.5 core context, made current; the
// consumer owns them and releases them at the end (release_context), as an
// application must: marea never creates or destroys a context.
struct EglContext {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

bool make_context(EglContext& out) {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  EGLDisplay d = get_display ? get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                             : eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, nullptr, nullptr) || !eglBindAPI(EGL_OPENGL_API)) return false;
  out.display = d;
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  out.context = eglCreateContext(d, nullptr, EGL_NO_CONTEXT, attribs);
  return out.context != EGL_NO_CONTEXT && eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, out.context);
}

void release_context(EglContext& c) {
  if (c.display == EGL_NO_DISPLAY) return;
  eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (c.context != EGL_NO_CONTEXT) eglDestroyContext(c.display, c.context);
  eglTerminate(c.display);
  c = {};
}

void check_gl(const marea::Logger& log) {
  constexpr int kW = 96, kH = 64;
  {
    marea::gl::ShaderLibrary shaders(log);  // the embedded shaders: no shader directory is installed
    auto sim = marea::gl::OceanSimulation::create({.ocean = sea()}, shaders, log);
    marea::gl::OceanRenderer renderer(shaders, log);
    auto target = marea::gl::RenderTarget::create(kW, kH, log);
    check(target.ok(), "RenderTarget::create (the consumer's framebuffer)");
    if (!target.ok()) return;
    sim.update(10.0);
    target->bind();
    const auto camera = marea::Camera::look_at({0.0f, 6.0f, 0.0f}, {60.0f, 0.0f, -40.0f});
    // A frame of its own: the whole target, colour and depth cleared.
    renderer.render(camera, {}, sim, 10.0, {.viewport = {0, 0, kW, kH}, .clear = marea::gl::ClearMode::all});
    const std::vector<uint8_t> px = target->read_rgba8();
    check(px.size() == size_t{kW} * kH * 4, "read back " + std::to_string(px.size()) + " bytes");
    // Not uniform: sky above, water below, waves in the water.
    const auto [lo, hi] = std::minmax_element(px.begin(), px.end());
    check(*hi - *lo > 40, "the image has contrast (" + std::to_string(*lo) + ".." + std::to_string(*hi) + ")");
    // The camera looks at the horizon: the first and last rows (sky and sea,
    // in whichever order read_rgba8 stores them) differ.
    long first = 0, last = 0;
    for (int x = 0; x < kW; ++x) {
      first += px[static_cast<size_t>(x) * 4 + 2];
      last += px[(static_cast<size_t>(kH - 1) * kW + x) * 4 + 2];
    }
    check(first != last, "sky and sea differ (blue sums of the first and last rows " + std::to_string(first) + " vs " +
                             std::to_string(last) + ")");
    check(glGetError() == GL_NO_ERROR, "no GL error");
  }
}

}  // namespace

int main() {
  int errors = 0;
  marea::Logger log([&](const marea::LogMessage& m) {
    if (m.level == marea::LogLevel::error) {
      ++errors;
      std::printf("marea error: %s\n", std::string(m.text).c_str());
    }
  });
  std::printf("marea %s\n", marea::version_string());
  check_sim(log);
  EglContext egl;
  if (!make_context(egl)) {
    release_context(egl);
    std::printf("no EGL/GL 4.5 context: marea::gl not exercised\n");
    return failures ? 1 : 77;
  }
  check_gl(log);  // every marea GL object is gone when it returns
  release_context(egl);
  check(errors == 0, "no errors logged");
  return failures ? 1 : 0;
}
