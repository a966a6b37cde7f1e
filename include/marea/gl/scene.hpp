// marea/gl/scene.hpp -- the things around the lake: the terrain basin
// (a heightfield mesh with material bands) and a few objects standing in and
// beside the water (wooden posts, a rock, a red buoy), drawn for one pass:
// the main view, or a face of a reflection/refraction capture.
//
// What it does NOT do: no shadows, no instancing, no scene graph; the
// objects are one static mesh generated at construction.
//
// Usage:
//   marea::gl::LakeScene scene(shaders, log, {});      // builds meshes and programs
//   marea::gl::ScenePass pass{.view_proj = p * v, .eye = cam.position, ...};
//   scene.draw(pass);
//
// Errors: shader failures fall back (program.hpp) and are logged.
// Thread safety: GL thread only.
#pragma once

#include <glm/glm.hpp>

#include <memory>

#include "marea/gl/frame.hpp"
#include "marea/gl/program.hpp"
#include "marea/log.hpp"
#include "marea/terrain.hpp"
#include "marea/view.hpp"

namespace marea::gl {

// Everything a scene program needs for one pass.
struct ScenePass {
  glm::mat4 view_proj{1.0f};
  glm::vec3 eye{0.0f};                           // camera or capture point, m
  glm::vec4 clip_plane{0.0f, 0.0f, 0.0f, 1.0f};  // keep dot(plane, (p, 1)) >= 0; default keeps all
  bool display = true;                           // final output (as `output` says) vs linear radiance (captures)
  OutputEncoding output = OutputEncoding::display_srgb;
  DepthConvention depth{};                       // of view_proj and the bound depth buffer (LESS or GREATER)
  float exposure = 0.08f;  // display value per kcd/m^2; LakeRenderer passes LakeSettings::exposure x 0.06
  glm::vec3 sun_dir{0.0f, 1.0f, 0.0f};  // unit, toward the sun
  glm::vec3 sun_irradiance{0.0f};       // klux, linear sRGB
  TextureRef sky_cubemap;               // ambient source (mipmapped GL_TEXTURE_CUBE_MAP)
  float sky_ambient_lod = 5.0f;         // mip level sampled for ambient light
  float visibility_m = 25000.0f;        // meteorological visibility (haze)
  // Caustics on what lies under the water (marea/gl/caustics.hpp): the
  // direct sun there is multiplied by the texture; none by default.
  TextureRef caustics;            // R32F E / E_flat, or none
  glm::vec4 caustics_rect{0.0f};  // uv = (xz - rect.xy) * rect.zw
  float caustics_water_level_m = 0.0f;
};

struct SceneObjectsDesc {
  bool posts = true;
  bool rock = true;
  bool buoy = true;
};

namespace detail {
struct LakeSceneState;  // src/gl/scene.cpp
}  // namespace detail

class LakeScene {
 public:
  LakeScene(const ShaderLibrary& shaders, const Logger& log, const LakeBasinDesc& basin,
            const SceneObjectsDesc& objects = {});
  ~LakeScene();
  LakeScene(LakeScene&&) noexcept;
  LakeScene& operator=(LakeScene&&) noexcept;

  // Draws terrain and objects with depth testing (LESS, GREATER reversed)
  // and depth writes into the bound framebuffer. Sets depth test, func and
  // mask, the programs, texture units 0 and 1 (the caustics), GL_CLIP_DISTANCE0 (disabled after)
  // and uniform buffer binding 8 (the ScenePass block; and the generic
  // GL_UNIFORM_BUFFER binding) without restoring them; the renderers'
  // render() restores all.
  void draw(const ScenePass& pass) const;
  // The objects alone (posts, rock, buoy), as draw() does them: the
  // renderer's depth of them for their soft waterline (shaders/lake/
  // object_edge.glsl). Same state contract; nothing without objects.
  void draw_objects(const ScenePass& pass) const;
  bool has_objects() const;

  const Heightfield& heightfield() const;
  // R32F texture of the heightfield (metres) and the mapping from world
  // (x, z) to its texture coordinates: uv = (xz - rect.xy) * rect.zw.
  TextureRef heightmap_texture() const;  // GL_TEXTURE_2D, R32F heights, m
  glm::vec4 heightmap_rect() const;
  int object_triangles() const;
  int terrain_triangles() const;

  bool reload_if_changed();
  bool ok() const;

 private:
  std::unique_ptr<detail::LakeSceneState> impl_;
};

}  // namespace marea::gl
