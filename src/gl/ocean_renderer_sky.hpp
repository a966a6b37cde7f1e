// The ocean scene's sky cube map (internal to marea::gl): the Preetham cube
// map of a Sky blended toward the CIE overcast sky by the cloud cover, the
// lower hemisphere replaced by the sea's own radiance (the sea lies below it), with
// mipmaps for rough reflections and ambient light (shaders/ocean/sky_capture.frag).
#pragma once

#include <glm/glm.hpp>

#include "marea/gl/cube_capture.hpp"
#include "marea/gl/gl_object.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/sky.hpp"
#include "marea/log.hpp"
#include "uniform_blocks.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl {

// What the lower hemisphere shows (ocean/sea_below_horizon.glsl): the sea
// whose other waves a downward ray meets.
struct SeaBelowHorizon {
  float mss = 0.0f;               // total mean-square slope (both axes): resolved + unresolved
  glm::vec3 body_radiance{0.0f};  // the water body's radiance before (1 - F), kcd/m^2
  float ior = 1.333f;
  bool fresnel_exact = false;
  bool operator==(const SeaBelowHorizon&) const = default;
};

// Irradiance on a horizontal surface under the fully overcast sky over this
// clear sky, klux (7 pi / 9 Lz for the Moon & Spencer distribution).
glm::dvec3 overcast_irradiance_of(const SkyModel& sky);

class OceanSky {
 public:
  OceanSky(const ShaderLibrary& shaders, const Logger& log, int face_size);

  // Re-renders when the overcast or the sea changed, `force` is set, or on
  // the first call; returns true when it did. Leaves framebuffer state as found.
  bool update(const Sky& sky, float overcast, const SeaBelowHorizon& sea, bool force);
  void invalidate() { valid_ = false; }
  // Irradiance on a horizontal surface under the fully overcast sky, klux
  // (7 pi / 9 Lz for the Moon & Spencer distribution), as last rendered.
  glm::dvec3 overcast_irradiance() const { return overcast_irradiance_; }

  TextureRef cubemap() const { return {cubemap_.id(), 0x8513 /* GL_TEXTURE_CUBE_MAP */}; }
  int face_size() const { return face_size_; }
  int mip_levels() const { return levels_; }
  bool reload_if_changed();
  bool ok() const { return program_.ok(); }

 private:
  Logger log_;
  int face_size_ = 128, levels_ = 1;
  GlObject cubemap_, vao_;
  CubeCapture capture_;
  Program program_;
  detail::UniformBuffer<detail::OceanSkyCaptureBlock> capture_block_{detail::kOceanSkyCaptureBinding};
  detail::UniformBuffer<detail::SkyViewBlock> view_block_{detail::kSkyViewBinding};
  bool valid_ = false;
  float overcast_ = -1;
  SeaBelowHorizon sea_{};
  glm::dvec3 overcast_irradiance_{0};
};

}  // namespace marea::gl
