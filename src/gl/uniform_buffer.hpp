// A uniform buffer holding one std140 block (uniform_blocks.hpp), bound to
// the block's fixed binding point (internal to marea::gl). The renderers'
// render() runs inside a GlStateScope, which restores the caller's
// GL_UNIFORM_BUFFER bindings (the generic one and marea's binding points).
#pragma once

#include <epoxy/gl.h>

#include "marea/gl/gl_object.hpp"

namespace marea::gl::detail {

template <class Block>
class UniformBuffer {
 public:
  explicit UniformBuffer(GLuint binding) : binding_(binding) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    glNamedBufferStorage(id, sizeof(Block), nullptr, GL_DYNAMIC_STORAGE_BIT);
    buffer_ = GlObject(id, GlObjectKind::buffer);
  }

  // Copies `block` into the buffer and binds the buffer to the binding
  // point (glBindBufferBase: the generic GL_UNIFORM_BUFFER binding changes
  // too). Draws issued before keep the values they were issued with.
  void upload(const Block& block) const {
    glNamedBufferSubData(buffer_.id(), 0, sizeof(Block), &block);
    glBindBufferBase(GL_UNIFORM_BUFFER, binding_, buffer_.id());
  }
  GLuint binding() const { return binding_; }
  unsigned id() const { return buffer_.id(); }

 private:
  GLuint binding_;
  GlObject buffer_;
};

}  // namespace marea::gl::detail
