// marea/gl/scene_hook.hpp -- how the caller's scene takes part in the
// water's optics: when the lake renders a reflection (or refraction)
// capture, it asks each registered SceneHook to draw its objects for that
// pass, with the pass's view, projection, eye and clip plane, into the
// capture's framebuffer. The lake's own terrain and objects are drawn
// through the same hook type (for captures and for the main view), so a
// caller's scene is treated exactly like the built-in one.
//
// The ocean uses the same hook for its reflection (OceanRenderer::
// set_scene_hook: reflection requests from the mirrored eye, and the main
// view with SceneHookPasses::captures_and_main).
//
// What it does NOT do: no refraction from the caller's scene colour/depth
// textures yet (the ocean shows no refraction of the caller's scene); with
// ReflectionMode::static_environment the lake has no captures, so no hook
// is called.
//
// With SceneHookPasses::captures_and_main the main view calls the hook too
// (kind main, the caller's depth convention and output encoding).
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
#include "marea/gl/gl_object.hpp"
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
  // The light the renderer's own objects get, so a hook can light its
  // objects the same (marea/gl/scene.hpp's ScenePass takes these as they are).
  glm::vec3 sun_dir{0.0f, 1.0f, 0.0f};  // unit, toward the sun
  glm::vec3 sun_irradiance{0.0f};       // klux, linear sRGB
  TextureRef sky_cubemap;               // the sky, mipmapped: ambient from a low mip
  float sky_ambient_lod = 5.0f;
  float visibility_m = 25000.0f;        // meteorological visibility (haze)
};

// Which passes call a caller's hook: the captures only (the engine drew its
// own objects in its opaque pass), or also the main view, right after the
// renderer's sky and own objects and before the water -- for a caller that
// lets marea draw its opaque objects with marea's light (the CLI's bodies).
enum class SceneHookPasses { captures, captures_and_main };

// Draws into the bound framebuffer and viewport with depth testing as the
// request says. It may change any state but must leave the framebuffer
// binding and the viewport as given; the renderer re-sets what it needs.
using SceneHook = std::function<void(const ScenePassRequest&)>;

}  // namespace marea::gl
