// The shader files of shaders/, embedded at build time (see
// cmake/embed_shaders_script.cmake). Paths are relative to shaders/, with
// forward slashes, e.g. "lake/lake.frag" or "common/fresnel.glsl".
#pragma once

#include <span>
#include <string_view>

namespace marea::gl::detail {

struct EmbeddedShader {
  std::string_view path;
  std::string_view text;
};

// All embedded shader files, sorted by path.
std::span<const EmbeddedShader> embedded_shaders();

}  // namespace marea::gl::detail
