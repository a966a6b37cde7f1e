// marea/gl/sky.hpp -- the procedural sky on the GPU: the model
// SkyModelDesc::kind names (the physical sky of marea/atmosphere_sky.hpp by
// default, or Preetham's of marea/sky_model.hpp) rendered into a float cube
// map (RGBA16F, mipmapped: the low mips serve as the sky's ambient light),
// and drawn as the skybox with an analytic, limb-darkened sun disc.
//
// What it does NOT do: no clouds, no stars, no ray marching on the GPU (the
// physical sky's sky-view LUT is computed on the CPU and sampled). The
// cube map holds the sky without the sun disc (the disc's energy would swamp
// the ambient mips); the skybox and the water's glint add it analytically.
//
// Usage:
//   marea::gl::Sky sky(shaders, log, 128);
//   sky.update({.sun_elevation_deg = 18, .turbidity = 3});   // re-renders only on change
//   sky.draw(view, projection, {.exposure = 0.08f});          // into the bound framebuffer
//   glBindTextureUnit(0, sky.cubemap().id);                    // linear radiance, kcd/m^2
//
// Errors: shader failures fall back (program.hpp) and are logged. face_size
// is clamped to 16..1024. Thread safety: GL thread only.
#pragma once

#include <glm/glm.hpp>

#include <memory>

#include "marea/gl/frame.hpp"
#include "marea/gl/program.hpp"
#include "marea/log.hpp"
#include "marea/sky_model.hpp"
#include "marea/view.hpp"

namespace marea::gl {

struct SkyDrawParams {
  TextureRef environment = {};  // cube map to draw; empty = this sky's own cube map
  float environment_scale = 1;  // radiance units (kcd/m^2) per unit of `environment`
  bool sun_disc = true;
  bool display = true;               // true: final output as `output` says; false: linear radiance (captures)
  OutputEncoding output = OutputEncoding::display_srgb;  // with display: sRGB, or linear HDR times exposure
  float exposure = 0.08f;            // display value per kcd/m^2 (the renderers pass their own: lake 0.06, ocean 0.08 x settings)
  DepthConvention depth{};           // of the bound framebuffer's depth and of `projection`
  // Drawn radius of a model whose SunDisc has none (Preetham's: the real sun
  // is 0.27 deg, larger reads better on screen); the physical sky draws its
  // real 0.2666 deg.
  float sun_disc_radius_deg = 0.6f;
};

namespace detail {
struct SkyState;  // src/gl/sky.cpp
}  // namespace detail

class Sky {
 public:
  Sky(const ShaderLibrary& shaders, const Logger& log, int face_size = 128);
  ~Sky();
  Sky(Sky&&) noexcept;
  Sky& operator=(Sky&&) noexcept;

  // Re-renders the cube map when the model's description changed (or on the
  // first call); returns true when it did. A physical sky costs its LUTs
  // on the CPU (AtmosphereSky; a new sun with the same turbidity reuses
  // all but the sky-view LUT). Leaves framebuffer state and the
  // uniform buffer bindings it uses (points 12 and 13, the generic one) as
  // found.
  bool update(const SkyModelDesc& desc);
  const SkyModel& model() const;  // a Preetham sky until the first update
  TextureRef cubemap() const;  // GL_TEXTURE_CUBE_MAP, RGBA16F, mipmapped
  int face_size() const;
  int mip_levels() const;

  // Draws the sky behind everything into the bound framebuffer with the
  // view's rotation only: a full-screen triangle on the far plane of
  // params.depth, depth-tested LEQUAL (GEQUAL reversed) without depth write,
  // so it fills only pixels nothing nearer covers. Leaves depth test, func
  // and mask and the uniform buffer bindings it uses (points 11, 12 and 14,
  // the generic one) as found; sets the program and vertex array (unbound
  // after).
  void draw(const glm::mat4& view, const glm::mat4& projection, const SkyDrawParams& params) const;

  bool reload_if_changed();
  bool ok() const;

 private:
  std::unique_ptr<detail::SkyState> impl_;
};

}  // namespace marea::gl
