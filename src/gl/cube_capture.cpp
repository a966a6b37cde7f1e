// CubeCapture: the one six-face render loop (cube_capture.hpp).
#include "marea/gl/cube_capture.hpp"

#include <epoxy/gl.h>

#include "gl_util.hpp"

namespace marea::gl {

void CubeCapture::render(const CubeCaptureDesc& desc, const std::function<void(const CubeFace&)>& draw_face) {
  if (!desc.cubemap || desc.cubemap.target != GL_TEXTURE_CUBE_MAP || desc.face_size < 1) return;
  if (!fbo_) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    fbo_ = GlObject(id, GlObjectKind::framebuffer);
  }
  if (desc.depth && depth_size_ != desc.face_size) {
    GLuint id = 0;
    glCreateRenderbuffers(1, &id);
    depth_ = GlObject(id, GlObjectKind::renderbuffer);
    glNamedRenderbufferStorage(id, GL_DEPTH_COMPONENT24, desc.face_size, desc.face_size);
    depth_size_ = desc.face_size;
  }
  glNamedFramebufferRenderbuffer(fbo_.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, desc.depth ? depth_.id() : 0);
  detail::FramebufferScope keep;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, desc.face_size, desc.face_size);
  const auto views = detail::cube_face_views(desc.origin);
  CubeFace face;
  face.projection = detail::cube_face_projection(desc.near_m, desc.far_m);
  for (int f = 0; f < 6; ++f) {
    glNamedFramebufferTextureLayer(fbo_.id(), GL_COLOR_ATTACHMENT0, desc.cubemap.id, 0, f);
    face.index = f;
    face.view = views[static_cast<size_t>(f)];
    draw_face(face);
  }
  if (desc.mip_levels > 1) glGenerateTextureMipmap(desc.cubemap.id);
}

}  // namespace marea::gl
