// The ocean scene's sky cube map: Preetham blended toward the CIE overcast
// sky, the sea below the horizon (see ocean_renderer_sky.hpp).
#include "ocean_renderer_sky.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

#include "gl_util.hpp"
#include "sky_blocks.hpp"

namespace marea::gl {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A closed stratus deck transmits roughly a quarter to a third of the clear
// day's global illuminance (e.g. Kasten & Czeplak 1980: ~0.25-0.35 at 8/8
// cloud for stratus/stratocumulus); we take 0.3.
constexpr double kOvercastTransmittance = 0.3;
// Overcast daylight is close to neutral, slightly blue; luminance ~1.
const glm::vec3 kOvercastTint(0.96f, 1.0f, 1.08f);

double luminance(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

}  // namespace

namespace {

// The overcast sky carries the daylight that gets through the deck:
// E = tau (E_sun sin(elevation) + E_sky), klux.
double overcast_illuminance(const SkyModel& m) {
  const glm::dvec3 e_clear = m.sun_irradiance() * std::max(m.sun_direction().y, 0.0) + m.sky_irradiance();
  return kOvercastTransmittance * luminance(e_clear);
}

}  // namespace

glm::dvec3 overcast_irradiance_of(const SkyModel& m) { return glm::dvec3(kOvercastTint) * overcast_illuminance(m); }

OceanSky::OceanSky(const ShaderLibrary& shaders, const Logger& log, int face_size) : log_(log) {
  face_size_ = std::clamp(face_size, 16, 1024);
  levels_ = 1 + static_cast<int>(std::floor(std::log2(static_cast<double>(face_size_))));
  cubemap_ = detail::make_float_cubemap(face_size_, levels_);
  vao_ = detail::make_vertex_array();
  program_ = Program::build(
      {.name = "ocean_sky", .stages = {"sky/fullscreen.vert", "ocean/sky_capture.frag"}, .defines = {}}, shaders, log);
}

bool OceanSky::update(const Sky& sky, float overcast, const SeaBelowHorizon& sea, bool force) {
  if (valid_ && !force && overcast == overcast_ && sea == sea_) return false;
  valid_ = true;
  overcast_ = overcast;
  sea_ = sea;
  // Lz = 9 E / (7 pi) of the light through the deck.
  const double e = overcast_illuminance(sky.model());
  const double lz = 9.0 * e / (7.0 * kPi);
  overcast_irradiance_ = glm::dvec3(kOvercastTint) * e;

  const GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
  glDisable(GL_DEPTH_TEST);
  program_.use();
  program_.set_texture("u_clear", 0, sky.cubemap());
  // Inside the renderer's GlStateScope: the caller's block bindings come back.
  capture_block_.upload({.u_overcast_tint = kOvercastTint,
                         .u_overcast = overcast,
                         .u_overcast_zenith = static_cast<float>(lz),
                         .u_sea_mss = sea.mss,
                         .u_sea_ior = sea.ior,
                         .u_sea_fresnel_exact = sea.fresnel_exact ? 1 : 0,
                         .u_sea_body = sea.body_radiance});
  glBindVertexArray(vao_.id());
  capture_.render({.cubemap = cubemap(), .face_size = face_size_, .mip_levels = levels_},
                  [&](const CubeFace& face) {
                    view_block_.upload(detail::sky_view_block(face.projection * face.view));
                    glDrawArrays(GL_TRIANGLES, 0, 3);
                  });
  glBindVertexArray(0);
  if (depth) glEnable(GL_DEPTH_TEST);
  return true;
}

bool OceanSky::reload_if_changed() {
  const bool r = program_.reload_if_changed();
  if (r) valid_ = false;
  return r;
}

}  // namespace marea::gl
