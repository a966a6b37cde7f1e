// marea/gl/reflection.hpp -- reflection techniques behind one interface, so
// the lake never knows which one it uses (the thesis: "the reflection
// technique can be changed without changing the module's structure").
//
// Two implementations:
//   StaticEnvironment  the environment cube map as it is (the procedural sky
//                      or the user's panorama): the sky in the water, no scene.
//   DynamicCubemap     "Generar mapa de reflexion": the scene (sky, terrain,
//                      objects) rendered into a float cube map from the
//                      camera mirrored in the water plane, so that a lookup
//                      along the reflected vector R is exactly the planar
//                      mirror image for a flat surface; plus a refraction cube
//                      map of what lies under the water, captured just below
//                      the surface under the camera (the lake corrects the
//                      lookup for parallax with the water depth). Updated
//                      every N frames.
// Planar reflection (a mirrored render to a 2D texture) can come later as a
// third implementation of the same interface.
//
// What it does NOT do: no screen-space reflections, no box projection.
//
// Usage:
//   std::unique_ptr<ReflectionTechnique> r = std::make_unique<DynamicCubemap>(256, 1);
//   r->update(ctx);                               // once a frame, before the lake
//   lake_program.set_texture("u_reflection", 1, GL_TEXTURE_CUBE_MAP, r->cubemap());
//
// Thread safety: GL thread only.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <optional>

#include "marea/gl/gl_object.hpp"
#include "marea/gl/scene.hpp"

namespace marea::gl {

// What a technique may use to bring its maps up to date.
struct ReflectionUpdate {
  glm::vec3 eye{0.0f};  // the camera, m
  float water_level_m = 0.0f;
  uint64_t frame = 0;  // the renderer's frame counter
  ScenePass lighting;  // sun, sky, exposure; view_proj/eye/clip are set by the technique
  // Draws sky, terrain and objects for a pass into the bound framebuffer
  // (linear radiance when pass.display is false). Sky: rotation of
  // view_proj only.
  std::function<void(const ScenePass& pass, const glm::mat4& view, const glm::mat4& projection)> draw_scene;
};

class ReflectionTechnique {
 public:
  virtual ~ReflectionTechnique() = default;
  virtual const char* name() const = 0;
  // Brings the maps up to date; returns true when it re-rendered them.
  virtual bool update(const ReflectionUpdate& ctx) = 0;
  // Reflection cube map (linear radiance times radiance_scale()).
  virtual unsigned cubemap() const = 0;
  // What is seen through the surface (cube map, same units).
  virtual unsigned refraction_cubemap() const = 0;
  // Scale from the maps' values to kcd/m^2 (a user LDR/HDR panorama has its own units).
  virtual float radiance_scale() const { return 1.0f; }
  // Where the refraction map was captured, when lookups must be corrected
  // for parallax; nullopt: directions are used as they are (at infinity).
  virtual std::optional<glm::vec3> refraction_origin() const { return std::nullopt; }
  // Forces the next update() to re-render (a no-op for static maps).
  virtual void invalidate() {}
};

class StaticEnvironment final : public ReflectionTechnique {
 public:
  // `cubemap` is not owned; scale converts its values to kcd/m^2.
  explicit StaticEnvironment(unsigned cubemap = 0, float radiance_scale = 1.0f);
  void set(unsigned cubemap, float radiance_scale);
  const char* name() const override { return "static"; }
  bool update(const ReflectionUpdate&) override { return false; }
  unsigned cubemap() const override { return cubemap_; }
  unsigned refraction_cubemap() const override { return cubemap_; }
  float radiance_scale() const override { return scale_; }

 private:
  unsigned cubemap_ = 0;
  float scale_ = 1.0f;
};

class DynamicCubemap final : public ReflectionTechnique {
 public:
  // face_size clamped to 16..2048; update_every clamped to 1..1000 frames.
  explicit DynamicCubemap(int face_size = 256, int update_every = 1);
  const char* name() const override { return "dynamic"; }
  bool update(const ReflectionUpdate& ctx) override;
  unsigned cubemap() const override { return reflection_.id(); }
  unsigned refraction_cubemap() const override { return refraction_.id(); }
  std::optional<glm::vec3> refraction_origin() const override { return refraction_origin_; }
  void invalidate() override { stale_ = true; }
  void set_update_every(int frames);
  int update_every() const { return update_every_; }
  int face_size() const { return face_size_; }
  // Where the last reflection capture was taken (the mirrored camera).
  glm::vec3 reflection_origin() const { return reflection_origin_; }

 private:
  void capture(unsigned cubemap, int size, const glm::vec3& origin, const glm::vec4& clip, const ReflectionUpdate& ctx);
  int face_size_ = 256, refraction_size_ = 128, update_every_ = 1;
  bool stale_ = true;
  uint64_t last_frame_ = 0;
  GlObject reflection_, refraction_, fbo_, depth_, depth_small_;
  glm::vec3 reflection_origin_{0.0f}, refraction_origin_{0.0f};
};

}  // namespace marea::gl
