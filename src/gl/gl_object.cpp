#include "marea/gl/gl_object.hpp"

#include <epoxy/gl.h>

namespace marea::gl {

void GlObject::reset() {
  if (id_ == 0) return;
  const GLuint id = id_;
  switch (kind_) {
    case GlObjectKind::texture: glDeleteTextures(1, &id); break;
    case GlObjectKind::buffer: glDeleteBuffers(1, &id); break;
    case GlObjectKind::framebuffer: glDeleteFramebuffers(1, &id); break;
    case GlObjectKind::renderbuffer: glDeleteRenderbuffers(1, &id); break;
    case GlObjectKind::vertex_array: glDeleteVertexArrays(1, &id); break;
    case GlObjectKind::program: glDeleteProgram(id); break;
    case GlObjectKind::shader: glDeleteShader(id); break;
    case GlObjectKind::query: glDeleteQueries(1, &id); break;
    case GlObjectKind::sampler: glDeleteSamplers(1, &id); break;
  }
  id_ = 0;
}

}  // namespace marea::gl
