// marea/gl/lake.hpp -- the water plane of the lake ("Crear Lago"): a grid at
// the water level whose vertex stage computes world position, incidence
// vector, normal, Fresnel term, reflection and refraction vectors (R9-R13),
// and whose fragment stage looks both up in cube maps and mixes them by the
// Fresnel term (R14-R15, R18), with animated capillary ripples, a sun glint,
// the water's absorption and body colour over what is seen through it
// (marea/water_optics.hpp), and its shores: an edge that fades into what
// lies under it, swash foam in the shallows (docs/optics.md).
//
// Seen from below (an eye under the water) it shows Snell's window
// (shaders/common/underwater_surface.glsl, docs/optics.md).
//
// What it does NOT do: no waves that move the geometry (that is the ocean),
// no caustics, no whitecaps of its own (foam comes from the surface layers
// and the shore). The lake talks only to a
// ReflectionTechnique (marea/gl/reflection.hpp), never to a concrete one.
//
// Usage:
//   marea::gl::LakeSurface lake(shaders, log, {.half_extent_m = 120});
//   lake.draw({.view_proj = vp, .eye = cam.position, .reflection = technique.get(), ...});
//
// Errors: shader failures fall back (program.hpp). Thread safety: GL thread only.
#pragma once

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <vector>

#include "marea/gl/frame.hpp"
#include "marea/gl/gust_layer.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/reflection.hpp"
#include "marea/gl/surface_inputs.hpp"
#include "marea/log.hpp"
#include "marea/view.hpp"

namespace marea::gl {

struct LakeSurfaceDesc {
  float half_extent_m = 120.0f;  // the water square spans [-e, e]^2 around the origin (hidden under the shore)
  int grid = 96;                 // 2..1024 vertices per side
  // The reflection technique's GLSL module built in first (others are built
  // when a draw first uses them): marea/gl/reflection.hpp.
  std::string reflection_module = StaticEnvironment::module_path();
};

struct LakeDrawParams {
  glm::mat4 view_proj{1.0f};
  glm::vec3 eye{0.0f};
  float water_level_m = 0.0f;
  float ior = 1.333f;
  bool exact_fresnel = false;
  float ripple_strength = 1.0f;  // 1 = RMS slope 0.1; LakeRenderer passes LakeSettings::ripple_strength (0.6 default)
  glm::vec2 wind_dir{0.6f, -0.8f};  // unit, direction the ripples travel
  double time_s = 0.0;
  const ReflectionTechnique* reflection = nullptr;
  std::vector<SurfaceLayer> layers;  // extra displacement layers (marea/gl/surface_inputs.hpp), usable ones
  SurfaceGusts gusts;                // wind gusts (marea/gl/gust_layer.hpp), a usable one, or none
  TextureRef scene_colour, scene_depth;  // the caller's scene for refraction (FrameTarget), or none
  // The renderer's own objects (posts, rock, buoy) drawn alone into a depth
  // texture of the viewport with view_proj and `depth`'s convention, or
  // none: where they pierce the water its edge fades into them as into the
  // terrain (shaders/lake/object_edge.glsl). objects_viewport: the window
  // rectangle the texture covers (x, y, w, h), px.
  TextureRef objects_depth;
  glm::vec4 objects_viewport{0.0f};
  TextureRef heightmap;            // GL_TEXTURE_2D, R32F terrain heights, m
  glm::vec4 heightmap_rect{0.0f};  // uv = (xz - rect.xy) * rect.zw
  // The water's optics (marea/water_optics.hpp; LakeRenderer passes its
  // LakeSettings::water_turbidity's): beam attenuation per channel, the deep
  // body's radiance through the surface before the view's (1 - F), and the
  // share of the downwelling light that enters the water.
  glm::vec3 extinction_per_m{0.60f, 0.39f, 0.52f};  // 1/m; default: turbidity 1
  glm::vec3 water_radiance{0.0f};                   // kcd/m^2
  float down_transmission = 0.97f;                  // E_d(0-) / E_d(0+)
  glm::vec3 sun_dir{0.0f, 1.0f, 0.0f};
  glm::vec3 sun_irradiance{0.0f};  // klux
  bool sun_glint = true;
  bool display = true;  // final output as `output` says; false: linear radiance
  OutputEncoding output = OutputEncoding::display_srgb;
  DepthConvention depth{};  // of view_proj and the bound depth buffer
  float exposure = 0.08f;  // display value per kcd/m^2; LakeRenderer passes LakeSettings::exposure x 0.06
};

namespace detail {
struct LakeSurfaceState;  // src/gl/lake.cpp
}  // namespace detail

class LakeSurface {
 public:
  LakeSurface(const ShaderLibrary& shaders, const Logger& log, const LakeSurfaceDesc& desc = {});
  ~LakeSurface();
  LakeSurface(LakeSurface&&) noexcept;
  LakeSurface& operator=(LakeSurface&&) noexcept;

  // Draws the water with depth testing (LESS, GREATER reversed) and depth
  // writes into the bound framebuffer, blended over it (src alpha) where
  // the shore's edge fades. Sets depth test and func, blending and its
  // factors and equation, the
  // program, texture units 0.., the vertex array (unbound after) and
  // uniform buffer bindings 8 and 10 (the ScenePass and LakeWater blocks;
  // and the generic GL_UNIFORM_BUFFER binding) without restoring them;
  // LakeRenderer::render() restores all.
  // Links the program with params.reflection's fragment module (built the
  // first time a module is seen, then kept) and binds the technique to
  // texture units 9.. (the terrain height map is unit 0, the layers 1..4,
  // the scene textures 5..6, the gusts 7, the objects' depth 8:
  // src/gl/gust_binding.hpp).
  void draw(const LakeDrawParams& params);
  // Builds (or picks) the program for a reflection module ahead of a draw.
  void use_reflection_module(const std::string& module);
  bool reload_if_changed();
  bool ok() const;

 private:
  std::unique_ptr<detail::LakeSurfaceState> impl_;
};

}  // namespace marea::gl
