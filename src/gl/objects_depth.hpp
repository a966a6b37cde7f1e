// The lake renderer's own objects (posts, rock, buoy) drawn alone into a
// depth texture of the main viewport, for their soft waterline
// (shaders/lake/object_edge.glsl, LakeDrawParams::objects_depth): internal
// to marea::gl.
//
// What it does NOT do: the caller's objects (they come through FrameTarget's
// scene textures) or the terrain (the water knows its depth from the
// height map).
//
// Thread safety: GL thread only.
#pragma once

#include <glm/glm.hpp>

#include "marea/gl/gl_object.hpp"
#include "marea/gl/scene.hpp"

namespace marea::gl::detail {

class ObjectsDepth {
 public:
  // Draws scene's objects with `pass` (the main view, its depth convention
  // and clip control as set for the main pass) into a DEPTH32F texture of
  // vp's size, cleared to the convention's far value. Restores the draw
  // framebuffer and the viewport; sets the depth state and clear depth.
  // Returns the texture, or none when the scene has no objects.
  TextureRef update(const LakeScene& scene, const ScenePass& pass, const glm::ivec4& vp);

 private:
  GlObject fbo_, depth_;
  glm::ivec2 size_{0};
};

}  // namespace marea::gl::detail
