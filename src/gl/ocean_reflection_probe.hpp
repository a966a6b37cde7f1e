// The ocean's reflection with the caller's scene in it (internal to
// marea::gl): a mipmapped RGBA16F cube map captured from the eye mirrored in
// the mean sea level -- the ocean's sky cube map as the background, then
// whatever the caller's SceneHook draws above the water -- used in place of
// the sky cube map for the reflection lookups (exact for a flat sea, as the
// lake's DynamicCubemap; the rough mips blur it as they blur the sky).
// Only used while a hook is set, so renders without one are unchanged.
#pragma once

#include <glm/glm.hpp>

#include "marea/gl/gl_object.hpp"
#include "marea/gl/scene_hook.hpp"
#include "marea/gl/sky.hpp"

namespace marea::gl {

class OceanReflectionProbe {
 public:
  OceanReflectionProbe() = default;
  // Captures the six faces from `eye` mirrored in y = 0 (allocating on the
  // first call or a size change). Framebuffer binding and viewport are
  // restored; other state is left for the caller to reset.
  void capture(const Sky& sky, unsigned sky_cubemap, int face_size, const glm::vec3& eye, float exposure,
               const SceneHook& hook);
  unsigned cubemap() const { return cubemap_.id(); }
  int mip_levels() const { return levels_; }

 private:
  int face_size_ = 0, levels_ = 1;
  GlObject cubemap_, fbo_, depth_;
};

}  // namespace marea::gl
