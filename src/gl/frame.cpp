// Names of the frame options (marea/gl/frame.hpp), and the frame set-up
// the renderers share (frame_setup.hpp).
#include "marea/gl/frame.hpp"

#include <string>

#include "frame_setup.hpp"
#include "marea/gl/scene_hook.hpp"

namespace marea::gl {

const char* to_string(ClearMode m) {
  switch (m) {
    case ClearMode::none: return "none";
    case ClearMode::depth: return "depth";
    case ClearMode::all: return "all";
  }
  return "?";
}

const char* to_string(ScenePassKind k) {
  switch (k) {
    case ScenePassKind::main: return "main";
    case ScenePassKind::reflection: return "reflection";
    case ScenePassKind::refraction: return "refraction";
  }
  return "?";
}

const char* to_string(OutputEncoding e) { return e == OutputEncoding::linear_hdr ? "linear_hdr" : "display_srgb"; }

namespace detail {

std::optional<glm::ivec4> frame_viewport(const char* scene, const FrameView& view, const FrameTarget& target,
                                         const Logger& log) {
  const glm::ivec4 vp = resolve_viewport(target.viewport);
  if (vp.z < 1 || vp.w < 1) {
    log.error(std::string(scene) + ".bad_viewport",
              "render() viewport " + std::to_string(vp.z) + "x" + std::to_string(vp.w) + " is empty; nothing drawn");
    return std::nullopt;
  }
  if (std::string why; !valid_view(view, why)) {
    log.error(std::string(scene) + ".bad_view", "render(): " + why + "; nothing drawn");
    return std::nullopt;
  }
  return vp;
}

FrameTarget resolve_target(const FrameTarget& target, float& aspect) {
  FrameTarget t = target;
  t.viewport = resolve_viewport(target.viewport);
  aspect =
      t.viewport.w > 0 && t.viewport.z > 0 ? static_cast<float>(t.viewport.z) / static_cast<float>(t.viewport.w) : 1.0f;
  return t;
}

void begin_main_pass(const GlStateScope& scope, const glm::ivec4& vp, const FrameTarget& target,
                     const FrameView& view) {
  glViewport(vp.x, vp.y, vp.z, vp.w);
  scope.begin_main_pass(view.depth);
  scope.clear({vp.x, vp.y, vp.z, vp.w}, target.clear, view.depth);
  glDepthMask(GL_TRUE);
}

void call_hook_in_main_pass(const SceneHook& hook, const ScenePassRequest& request, const GlStateScope& scope,
                            const glm::ivec4& vp) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(depth_less(request.depth));
  glDepthMask(GL_TRUE);
  glEnable(GL_CLIP_DISTANCE0);
  hook(request);
  glDisable(GL_CLIP_DISTANCE0);
  set_internal_pass_state();
  glViewport(vp.x, vp.y, vp.z, vp.w);
  scope.begin_main_pass(request.depth);
}

}  // namespace detail

}  // namespace marea::gl
