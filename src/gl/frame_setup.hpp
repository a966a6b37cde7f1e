// The frame set-up both renderers share (internal to marea::gl): the
// checks of the caller's viewport and view, the aspect render(Camera) uses,
// and the start of the main pass in the caller's framebuffer -- viewport,
// the caller's scissor, clip control for the depth convention, the clear
// FrameTarget asks for -- inside a GlStateScope (marea/gl/frame.hpp).
#pragma once

#include <glm/vec4.hpp>

#include <optional>

#include "gl_state.hpp"
#include "marea/gl/frame.hpp"
#include "marea/gl/scene_hook.hpp"
#include "marea/log.hpp"
#include "marea/view.hpp"

namespace marea::gl::detail {

// The viewport a frame draws into (target.viewport or the bound
// GL_VIEWPORT), or nullopt when nothing may be drawn: an empty viewport
// logs "<scene>.bad_viewport", a non-finite view "<scene>.bad_view" (errors).
std::optional<glm::ivec4> frame_viewport(const char* scene, const FrameView& view, const FrameTarget& target,
                                         const Logger& log);

// render(Camera)'s target: the viewport resolved (so the FrameView render
// draws into the rectangle the aspect was taken from), and its aspect
// (width / height; 1 for an empty viewport, which render then rejects).
FrameTarget resolve_target(const FrameTarget& target, float& aspect);

// Starts the main pass after the renderer's internal passes: the viewport
// `vp`, the caller's scissor, clip control with the caller's origin and the
// view's depth range, the clear `target.clear` asks for (inside vp), depth
// writes on.
void begin_main_pass(const GlStateScope& scope, const glm::ivec4& vp, const FrameTarget& target, const FrameView& view);

// Calls a caller's scene hook inside the main pass (SceneHookPasses::
// captures_and_main): depth test and writes on as `request.depth` says, the
// clip plane enabled; then the main pass's state again (the hook may have
// changed anything but the framebuffer and the viewport).
void call_hook_in_main_pass(const SceneHook& hook, const ScenePassRequest& request, const GlStateScope& scope,
                            const glm::ivec4& vp);

}  // namespace marea::gl::detail
