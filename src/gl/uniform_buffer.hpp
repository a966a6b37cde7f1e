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

// Saves one uniform-buffer binding point (buffer, start, size) and the
// generic GL_UNIFORM_BUFFER binding, and puts them back when it ends: for
// public calls that upload a block outside the renderers' GlStateScope
// (Sky::update, Sky::draw, OceanSimulation::update).
class BlockBindingScope {
 public:
  explicit BlockBindingScope(GLuint binding) : binding_(binding) {
    glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &generic_);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, binding_, &buffer_);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_START, binding_, &start_);
    glGetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, binding_, &size_);
  }
  ~BlockBindingScope() {
    // A range binding again as a range; a whole-buffer (or empty) one as one.
    if (buffer_ != 0 && size_ > 0)
      glBindBufferRange(GL_UNIFORM_BUFFER, binding_, static_cast<GLuint>(buffer_), static_cast<GLintptr>(start_),
                        static_cast<GLsizeiptr>(size_));
    else
      glBindBufferBase(GL_UNIFORM_BUFFER, binding_, static_cast<GLuint>(buffer_));
    glBindBuffer(GL_UNIFORM_BUFFER, static_cast<GLuint>(generic_));
  }
  BlockBindingScope(const BlockBindingScope&) = delete;
  BlockBindingScope& operator=(const BlockBindingScope&) = delete;

 private:
  GLuint binding_;
  GLint generic_ = 0, buffer_ = 0;
  GLint64 start_ = 0, size_ = 0;
};

}  // namespace marea::gl::detail
