// ObjectsDepth (objects_depth.hpp): the lake's own objects' depth alone.
#include "objects_depth.hpp"

#include <epoxy/gl.h>

#include <algorithm>

#include "gl_util.hpp"

namespace marea::gl::detail {

TextureRef ObjectsDepth::update(const LakeScene& scene, const ScenePass& pass, const glm::ivec4& vp) {
  if (!scene.has_objects() || vp.z <= 0 || vp.w <= 0) return {};
  const glm::ivec2 size(vp.z, vp.w);
  if (size != size_ || !depth_) {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, 1, GL_DEPTH_COMPONENT32F, size.x, size.y);
    // Read at each pixel's own position: nearest is what a depth means.
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    depth_ = GlObject(id, GlObjectKind::texture);
    if (!fbo_) {
      GLuint f = 0;
      glCreateFramebuffers(1, &f);
      fbo_ = GlObject(f, GlObjectKind::framebuffer);
    }
    glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, id, 0);
    glNamedFramebufferDrawBuffer(fbo_.id(), GL_NONE);
    size_ = size;
  }
  const FramebufferScope keep;  // the main pass's framebuffer and viewport come back
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, size.x, size.y);
  const float far_depth = pass.depth.reversed ? 0.0f : 1.0f;
  glDepthMask(GL_TRUE);
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  scene.draw_objects(pass);
  return {depth_.id(), GL_TEXTURE_2D};
}

}  // namespace marea::gl::detail
