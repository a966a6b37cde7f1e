// marea/gl/planar_reflection.hpp -- planar reflection, a third
// ReflectionTechnique (marea/gl/reflection.hpp): the world rendered once a
// frame from the camera mirrored in the water plane y = water_level into a
// screen-sized texture, the near plane of that capture made oblique so that
// it lies in the water plane (Lengyel 2005), and looked up in the water's
// fragment stage at the pixel's own screen position, moved by the
// per-pixel normal's distortion. With a flat surface that lookup is the
// exact mirror image of everything drawn (sky, terrain, objects, the
// caller's SceneHook), sharper than a cube map of the same memory.
//
// The distortion model (shaders/reflection/planar.frag): the flat mirror
// sends the view ray at the surface point p along r0 to the reflected point
// Q0 = p + d r0, d read from the capture's depth. The rippled normal sends
// it along r instead; the lookup follows r for the same distance,
// Q = p + d r, and samples the capture where the mirror image of Q lies on
// the screen. To first order the screen offset is the projection of
// d (r - r0), and r - r0 = 2 [(n.i) n - (y.i) y] for a unit incident i: it
// grows with the normal's horizontal tilt and the distance to what is
// reflected (exact for a reflector at one distance, the usual screen-space
// step). Where the reflected point is the sky (nothing drawn at p's pixel),
// d is infinite and the lookup reads the capture at the vanishing point of
// r's mirror image, the sky along r. Where Q's mirror image leaves the
// screen, it reads the sky cube map along r (ReflectionContext::
// environment), which at infinity is the exact reflection; without one it
// clamps to the screen's edge. Model and measurements: docs/optics.md.
//
// Refraction (the lake's lookup of what lies under the water): with
// PlanarReflectionDesc::refraction, a second capture from the main camera
// itself, its near plane oblique in the water plane on the far side, keeps
// what is under the water (the bed, the posts' and the rock's submerged
// parts); the lookup projects the point where the refracted ray meets the
// bed, p + path_m t, and reads it there (clamped to the screen's edge).
// Without it the refraction is the sky along t, as StaticEnvironment's.
//
// What it does NOT do: no blur by roughness (the ocean's alpha is ignored:
// the unresolved slopes of a rough sea show a sharp reflection), no
// reflection of anything under the water when the camera is above it, and
// from under the water only the underwater mirror (total internal
// reflection); rays that cross the surface read the sky. One plane: waves
// high enough to see their own sides in the reflection are not mirrored
// about their local height.
//
// Usage:
//   auto planar = std::make_shared<marea::gl::PlanarReflection>(
//       marea::gl::PlanarReflectionDesc{.resolution_scale = 0.5f});
//   lake.set_reflection_technique(planar);   // or ocean.set_reflection_technique
//
// Errors: out-of-range description values are clamped (documented below).
// Thread safety: GL thread only.
#pragma once

#include <glm/glm.hpp>

#include "marea/gl/gl_object.hpp"
#include "marea/gl/reflection.hpp"

namespace marea::gl {

struct PlanarReflectionDesc {
  float resolution_scale = 0.5f;  // 0.25..1, capture size per side as a fraction of the main viewport's
  bool refraction = true;         // also capture what lies under the water (the lake's refraction)
  float near_m = 0.05f;           // 0.001..10, near plane of the captures before it is made oblique
  float far_m = 3000.0f;          // 10..1e6, far plane of the captures (the ocean's horizon: ~20 km)
  // Re-render the captures on every update_every-th update() only (the
  // viewer's "planar_update_every"); in between the last captures are read
  // with the camera they were taken from, so a moving camera sees them lag
  // (a parallax error), never misplaced. 1..1000.
  int update_every = 1;
};

// The reflection about the plane y = level: (x, y, z) -> (x, 2 level - y, z).
glm::mat4 mirror_matrix(float level_m);

// Lengyel's oblique near plane (E. Lengyel, "Oblique View Frustum Depth
// Projection and Clipping", Journal of Game Development 1(2), 2005): the
// GL (-1..1 clip depth) projection `projection` with its third row
// replaced so that the near plane is `plane_view` (a plane in eye space,
// dot(plane_view, (p, 1)) >= 0 on the kept side, the eye on the other side)
// and the far plane passes through the far corner of the original frustum.
// Clip z = -w on the plane; x, y and w rows are untouched, so pixels keep
// their rays. The depth is no longer linear in 1/z but stays monotonic
// along each ray.
glm::mat4 oblique_near_plane(const glm::mat4& projection, const glm::vec4& plane_view);

class PlanarReflection final : public ReflectionTechnique {
 public:
  static constexpr unsigned kTexture2D = 0x0DE1;  // GL_TEXTURE_2D (no GL header here)
  explicit PlanarReflection(const PlanarReflectionDesc& desc = {});
  const char* name() const override { return "planar"; }
  static constexpr const char* module_path() { return "reflection/planar.frag"; }
  std::string fragment_module() const override { return module_path(); }
  // Re-renders on every update_every-th call (the captures follow the
  // camera; true when it did); the first call
  // and a viewport or scale change (re)allocate the textures.
  bool update(const ReflectionContext& ctx) override;
  // Units first..first+2 (reflection colour, depth, sky), +3 the refraction
  // capture where the program samples it (the lake).
  int bind(const Program& program, int first_unit) const override;

  // 0.25..1 (clamped); the textures follow on the next update().
  void set_resolution_scale(float scale);
  // 1..1000 (clamped): from the next update() on.
  void set_update_every(int every);
  const PlanarReflectionDesc& desc() const { return desc_; }
  // The capture's size, texels (0 before the first update()).
  glm::ivec2 size() const { return size_; }
  // RGBA16F, linear radiance in kcd/m^2: the mirrored camera's image, in the
  // main view's orientation (the mirror matrix flips handedness, so texel
  // (x, y) lies under the main view's pixel (x, y) scaled), row 0 at the bottom.
  TextureRef reflection_texture() const { return {reflection_.id(), kTexture2D}; }
  TextureRef reflection_depth() const { return {reflection_depth_.id(), kTexture2D}; }
  // Empty without PlanarReflectionDesc::refraction.
  TextureRef refraction_texture() const { return {refraction_.id(), refraction_ ? kTexture2D : 0u}; }
  // The last reflection capture's view (main view x mirror) and oblique projection.
  const glm::mat4& reflection_view() const { return reflection_view_; }
  const glm::mat4& reflection_projection() const { return reflection_projection_; }

 private:
  void allocate(glm::ivec2 size);

  PlanarReflectionDesc desc_;
  glm::ivec2 size_{0};
  GlObject fbo_, reflection_, reflection_depth_, refraction_, refraction_depth_;
  glm::mat4 reflection_view_{1.0f}, reflection_projection_{1.0f};
  glm::mat4 main_view_proj_{1.0f};
  glm::vec3 eye_{0.0f};
  float level_ = 0.0f;
  int side_ = 1;  // +1: the camera is above the water (the capture keeps what is above)
  long long updates_ = 0;  // update() calls since the last capture
  float texel_angle_ = 1e-3f;  // rad per capture texel at the view's centre
  TextureRef environment_;
  float environment_scale_ = 1.0f;
};

}  // namespace marea::gl
