// marea/gl/gl_object.hpp -- move-only RAII ownership of one GL object name
// (texture, buffer, framebuffer, ...), without including any GL header.
//
// What it does NOT do: no binding, no state tracking. The context that
// created the object must be current when the owner is destroyed.
//
// Usage (inside marea::gl, where GL is available):
//   GLuint id; glCreateTextures(GL_TEXTURE_2D, 1, &id);
//   GlObject tex(id, GlObjectKind::texture);   // glDeleteTextures on destruction
#pragma once

#include <utility>

namespace marea::gl {

// A GL texture by name and target, not owned: a typed handle, so the target
// travels with the name and a receiver can check what it is given.
struct TextureRef {
  unsigned id = 0;
  unsigned target = 0;  // e.g. GL_TEXTURE_2D (0x0DE1), GL_TEXTURE_2D_ARRAY (0x8C1A), GL_TEXTURE_CUBE_MAP (0x8513)
  explicit operator bool() const { return id != 0; }
};

// Framebuffer, vertex array and program names, not owned: typed handles, so
// a name of one kind is not passed where another is expected (the kind is
// the type; these objects have no target). Use `.id` with GL calls:
//   glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target.framebuffer().id);
struct FramebufferRef {
  unsigned id = 0;
  explicit operator bool() const { return id != 0; }
};

struct VertexArrayRef {
  unsigned id = 0;
  explicit operator bool() const { return id != 0; }
};

struct ProgramRef {
  unsigned id = 0;
  explicit operator bool() const { return id != 0; }
};

enum class GlObjectKind { texture, buffer, framebuffer, renderbuffer, vertex_array, program, shader, query, sampler };

class GlObject {
 public:
  GlObject() = default;
  GlObject(unsigned id, GlObjectKind kind) : id_(id), kind_(kind) {}
  ~GlObject() { reset(); }
  GlObject(GlObject&& o) noexcept : id_(std::exchange(o.id_, 0u)), kind_(o.kind_) {}
  GlObject& operator=(GlObject&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0u);
      kind_ = o.kind_;
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  unsigned id() const { return id_; }
  GlObjectKind kind() const { return kind_; }
  explicit operator bool() const { return id_ != 0; }
  // Deletes the GL object (if any) and leaves this empty.
  void reset();
  // Gives up ownership without deleting.
  unsigned release() { return std::exchange(id_, 0u); }

 private:
  unsigned id_ = 0;
  GlObjectKind kind_ = GlObjectKind::texture;
};

}  // namespace marea::gl
