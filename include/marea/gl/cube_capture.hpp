// marea/gl/cube_capture.hpp -- the one routine for every render into the
// six faces of a cube map: the Preetham sky, the ocean's sky, the
// reflection captures, and a caller's own probe (a ReflectionTechnique of
// its own, marea/gl/reflection.hpp). It owns a framebuffer (and a depth
// buffer when asked), binds each face in GL order (+X, -X, +Y, -Y, +Z, -Z)
// with the 90-degree view of that face from `origin`, calls `draw_face`,
// and regenerates the mipmaps when the cube map has them.
//
// What it does NOT do: no clearing (draw_face decides; a pass that draws a
// full-screen sky needs none), no state beyond the framebuffer binding and
// the viewport, which it restores as found.
#pragma once

#include <glm/glm.hpp>

#include <functional>

#include "marea/gl/gl_object.hpp"

namespace marea::gl {

struct CubeFace {
  int index = 0;  // 0..5, GL face order
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};  // GL -1..1 depth, normal Z
};

struct CubeCaptureDesc {
  TextureRef cubemap;  // GL_TEXTURE_CUBE_MAP to render into (an RGBA16F or other colour-renderable format)
  int face_size = 0;     // its level-0 size
  int mip_levels = 1;    // >1: glGenerateTextureMipmap after the six faces
  glm::vec3 origin{0.0f};
  float near_m = 0.1f, far_m = 10.0f;
  bool depth = false;  // attach a DEPTH_COMPONENT24 buffer of face_size
};

// Usage:
//   marea::gl::CubeCapture capture;  // GL objects made on first use
//   capture.render({.cubemap = cube, .face_size = 128, .origin = eye, .near_m = 0.05f, .far_m = 3000,
//                   .depth = true},
//                  [&](const marea::gl::CubeFace& f) { glClear(...); draw(f.projection * f.view); });
// Thread safety: GL thread only; construct and destroy with the context current.
class CubeCapture {
 public:
  CubeCapture() = default;
  void render(const CubeCaptureDesc& desc, const std::function<void(const CubeFace&)>& draw_face);

 private:
  GlObject fbo_, depth_;
  int depth_size_ = 0;
};

}  // namespace marea::gl
