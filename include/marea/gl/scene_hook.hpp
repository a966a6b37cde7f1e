// marea/gl/scene_hook.hpp -- how the caller's scene takes part in the
// water's optics: when the lake renders a reflection (or refraction)
// capture, it asks each registered SceneHook to draw its objects for that
// pass, with the pass's view, projection, eye and clip plane, into the
// capture's framebuffer. The lake's own terrain and objects are drawn
// through the same hook type (for captures and for the main view), so a
// caller's scene is treated exactly like the built-in one.
//
// The ocean uses the same hook for its reflection (OceanRenderer::
// set_scene_hook: reflection requests only, from the mirrored eye).
//
// What it does NOT do: no refraction from the caller's scene colour/depth
// textures yet (the ocean shows no refraction of the caller's scene); with
// ReflectionMode::static_environment the lake has no captures, so no hook
// is called.
//
// Usage:
//   lake.set_scene_hook([&](const marea::gl::ScenePassRequest& r) {  // captures only
//     engine.draw_opaque(r.view, r.projection, r.clip_plane,    // keep dot(plane, (p, 1)) >= 0
//                        1.0f / r.exposure);                    // colour -> linear radiance, kcd/m^2
//   });
//
// Thread safety: called on the GL thread from inside render().
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <functional>

#include "marea/gl/frame.hpp"
#include "marea/view.hpp"

namespace marea::gl {

enum class ScenePassKind {
  main,        // the caller's view: only the lake's own objects (the engine drew its own already)
  reflection,  // a face of the reflection capture: the mirrored eye, the camera's side of the water kept
  refraction,  // a face of the refraction capture: just below the surface, the far side kept
};
const char* to_string(ScenePassKind k);

struct ScenePassRequest {
  ScenePassKind kind = ScenePassKind::main;
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 eye{0.0f};
  // World-space plane: draw only where dot(clip_plane, (p, 1)) >= 0; write
  // it to gl_ClipDistance[0] (GL_CLIP_DISTANCE0 is enabled). Main: keeps all.
  glm::vec4 clip_plane{0.0f, 0.0f, 0.0f, 1.0f};
  // Captures: GL -1..1, normal Z (LESS, cleared to 1), whatever the
  // caller's main convention. Main: the caller's FrameView::depth.
  DepthConvention depth{};
  // Captures (kind != main) want linear radiance in kcd/m^2 (the sky
  // model's unit): an engine colour c that displays like marea's exposed
  // value writes c / exposure. Main: the frame's output encoding.
  float exposure = 0.08f;  // display value per kcd/m^2 of the main view
  OutputEncoding output = OutputEncoding::display_srgb;
};

// Draws into the bound framebuffer and viewport with depth testing as the
// request says. It may change any state but must leave the framebuffer
// binding and the viewport as given; the renderer re-sets what it needs.
using SceneHook = std::function<void(const ScenePassRequest&)>;

}  // namespace marea::gl
