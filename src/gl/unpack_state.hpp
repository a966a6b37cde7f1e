// The pixel-unpack state an embedding engine may have changed (a bound
// PBO, row length, alignment, skips): set to tightly packed client memory
// for our uploads, put back as found when the scope ends, so an upload
// disturbs nothing (internal to marea::gl).
#pragma once

#include <epoxy/gl.h>

#include <array>

namespace marea::gl::detail {

class UnpackState {
 public:
  UnpackState() {
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &buffer_);
    for (size_t i = 0; i < kNames.size(); ++i) glGetIntegerv(kNames[i], &values_[i]);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    for (size_t i = 0; i < kNames.size(); ++i) glPixelStorei(kNames[i], kNames[i] == GL_UNPACK_ALIGNMENT ? 1 : 0);
  }
  ~UnpackState() {
    for (size_t i = 0; i < kNames.size(); ++i) glPixelStorei(kNames[i], values_[i]);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(buffer_));
  }
  UnpackState(const UnpackState&) = delete;
  UnpackState& operator=(const UnpackState&) = delete;

 private:
  static constexpr std::array<GLenum, 8> kNames = {GL_UNPACK_ALIGNMENT,    GL_UNPACK_ROW_LENGTH,  GL_UNPACK_SKIP_ROWS,
                                                   GL_UNPACK_SKIP_PIXELS,  GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
                                                   GL_UNPACK_SWAP_BYTES,   GL_UNPACK_LSB_FIRST};
  GLint buffer_ = 0;
  std::array<GLint, 8> values_{};
};

}  // namespace marea::gl::detail
