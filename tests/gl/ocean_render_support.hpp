// Shared helpers of the ocean GL tests: a small simulation of a preset with
// foam built up over a few seconds, and a render into an offscreen target.
#pragma once

#include <epoxy/gl.h>

#include <cstdint>
#include <functional>

#include "gl/image_compare.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/ocean_simulation.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/ocean_presets.hpp"

namespace marea::test {

// A mesh that llvmpipe draws quickly (the default is four times denser).
inline gl::OceanSceneDesc small_ocean_scene() {
  gl::OceanSceneDesc d;
  d.mesh.ring_half_cells = 16;
  d.mesh.levels = 10;
  d.mesh.base_cell_m = 0.25;
  d.sky_face_size = 64;
  return d;
}

// The preset's sea on the CPU-upload path (deterministic), 64^2 x 4
// cascades, stepped from t - 4 s to t in 0.25 s so the foam has built up.
inline gl::OceanSimulation preset_simulation(const SeaPreset& sea, const gl::ShaderLibrary& shaders, const Logger& log,
                                             double t = 20.0, int resolution = 64) {
  gl::OceanSimDesc d;
  d.ocean = sea.ocean_desc(resolution, 4, 7);
  d.path = gl::OceanSimPath::cpu_upload;
  d.foam = sea.foam_desc();
  d.timers = false;
  gl::OceanSimulation sim = gl::OceanSimulation::create(d, shaders, log);
  for (int k = 16; k >= 0; --k) sim.update(t - 0.25 * k);
  return sim;
}

inline gl::OceanRenderSettings settings_for(const TimeOfDayPreset& tod) {
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = static_cast<float>(tod.sun_elevation_deg);
  s.sun_azimuth_deg = static_cast<float>(tod.sun_azimuth_deg);
  s.turbidity = static_cast<float>(tod.turbidity);
  s.exposure = static_cast<float>(tod.exposure);
  s.overcast = static_cast<float>(tod.overcast);
  return s;
}

inline Rgba8Image render_ocean_image(gl::OceanRenderer& r, const Camera& cam, const gl::OceanRenderSettings& s,
                                     const gl::OceanSimulation& sim, double t, int w, int h, const Logger& log,
                                     gl::OceanFrameStats* stats = nullptr) {
  auto rt = gl::RenderTarget::create(w, h, log);
  if (!rt) return {};
  rt->bind();
  const gl::OceanFrameStats st = r.render(cam, s, sim, t, {.viewport = {0, 0, w, h}, .clear = gl::ClearMode::all});
  if (stats) *stats = st;
  Rgba8Image img = read_render_target(*rt);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return img;
}

inline double luma(const Rgba8Image& img, int x, int y) {
  const uint8_t* p =
      &img.pixels[(static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 4];
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// Mean luma over rows [y0, y1).
inline double mean_luma_rows(const Rgba8Image& img, int y0, int y1) {
  double sum = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x, ++n) sum += luma(img, x, y);
  return n ? sum / n : 0.0;
}

// Row of the horizon (pitch 0) for a camera of pitch `pitch_deg` < 0 and
// vertical field of view `fov_deg`, image height h (row 0 at the top).
inline double horizon_row(double pitch_deg, double fov_deg, int h) {
  const double t = std::tan(-pitch_deg * 3.14159265358979 / 180) / std::tan(fov_deg * 0.5 * 3.14159265358979 / 180);
  return 0.5 * h * (1.0 - t);
}

}  // namespace marea::test
