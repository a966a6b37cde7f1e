// The caller's scene textures for refraction (scene_refraction.hpp).
#include "scene_refraction.hpp"

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

namespace marea::gl::detail {
namespace {

// True when `texture` is attached (colour 0..7 or depth/stencil) to the
// bound draw framebuffer: sampling it while drawing would be a feedback loop.
bool attached_to_draw_framebuffer(unsigned texture) {
  GLint fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
  if (fbo == 0) return false;  // the default framebuffer has no texture attachments
  const GLenum points[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3,
                           GL_COLOR_ATTACHMENT4, GL_COLOR_ATTACHMENT5, GL_COLOR_ATTACHMENT6, GL_COLOR_ATTACHMENT7,
                           GL_DEPTH_ATTACHMENT,  GL_STENCIL_ATTACHMENT};
  for (GLenum p : points) {
    GLint type = GL_NONE, name = 0;
    glGetNamedFramebufferAttachmentParameteriv(static_cast<GLuint>(fbo), p, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type != GL_TEXTURE) continue;
    glGetNamedFramebufferAttachmentParameteriv(static_cast<GLuint>(fbo), p, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
    if (static_cast<unsigned>(name) == texture) return true;
  }
  return false;
}

}  // namespace

bool bind_scene_refraction(const Program& p, TextureRef colour, TextureRef depth, const glm::mat4& view_proj,
                           const glm::vec3& eye, const DepthConvention& dc, int first_unit, const Logger& log,
                           SceneRefractionState& state) {
  auto refuse = [&](const char* id, const std::string& why) {
    if (state.logged.insert(std::string(id) + why).second) log.warning(id, why + "; no refraction of the scene (said once)");
    return false;
  };
  bool on = false;
  if (colour || depth) {
    if (!colour || !depth)
      on = refuse("frame.bad_scene_texture", "FrameTarget: scene_colour and scene_depth go together, one is missing");
    else if (colour.target != GL_TEXTURE_2D || depth.target != GL_TEXTURE_2D)
      on = refuse("frame.bad_scene_texture", "FrameTarget: scene_colour and scene_depth must be GL_TEXTURE_2D");
    else if (attached_to_draw_framebuffer(colour.id) || attached_to_draw_framebuffer(depth.id))
      on = refuse("frame.scene_texture_bound",
                  "FrameTarget: a scene texture is attached to the bound framebuffer (pass a copy)");
    else
      on = true;
  }
  GLint w = 0, h = 0;
  if (on) {
    glGetTextureLevelParameteriv(colour.id, 0, GL_TEXTURE_WIDTH, &w);
    glGetTextureLevelParameteriv(colour.id, 0, GL_TEXTURE_HEIGHT, &h);
    if (w < 1 || h < 1) on = refuse("frame.bad_scene_texture", "FrameTarget: scene_colour has no storage");
  }
  p.set_texture("u_scene_colour", first_unit, GL_TEXTURE_2D, on ? colour.id : 0);
  p.set_texture("u_scene_depth", first_unit + 1, GL_TEXTURE_2D, on ? depth.id : 0);
  SceneRefractionBlock b;  // off: the shader reads u_scene_refraction only
  if (on) {
    const glm::mat4 vp = view_proj * glm::translate(glm::mat4(1.0f), eye);
    b.u_scene_view_proj_rel = vp;
    b.u_scene_inv_view_proj_rel = glm::inverse(vp);
    b.u_scene_inv_size = glm::vec2(1.0f / static_cast<float>(w), 1.0f / static_cast<float>(h));
    b.u_scene_refraction = 1;
    b.u_scene_depth_zero_to_one = dc.range == DepthRange::zero_to_one ? 1 : 0;
    b.u_scene_far_depth = far_window_depth(dc);
  }
  state.block.upload(b);
  return on;
}

}  // namespace marea::gl::detail
