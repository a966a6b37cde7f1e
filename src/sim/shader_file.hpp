// Reading one shader source file from disk, for marea::gl::ShaderLibrary's
// override directory (marea/gl/program.hpp). It needs no GL, so it lives in
// marea::sim (internal: not installed) beside the GLSL preprocessor and is
// tested without a context (tests/sim/shader_file_test.cpp).
//
// What it does NOT do: no embedded table (that is generated into marea::gl
// with the shaders) and no logging: errors come back as values, and the
// ShaderLibrary logs them.
//
// Rules: a file over kMaxShaderBytes is refused from its size
// ("shader.file_too_large") without reading it; the first kShaderProbeBytes
// are read first and their complete lines checked for text, so an image
// saved under a shader name is refused from those ("shader.file_not_text",
// the message says "found in its first N bytes"); then the whole text is
// checked (validate_shader_text). Something that is not a regular file, or
// cannot be opened or read, is "shader.file_unreadable". Messages name the
// relative path and the disk path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "marea/result.hpp"

namespace marea::detail {

// Shader sources are small; anything bigger is almost surely the wrong file.
inline constexpr std::uintmax_t kMaxShaderBytes = 4u << 20;
// The first bytes read and checked for text before the rest of a file is.
inline constexpr std::size_t kShaderProbeBytes = 4096;

struct ShaderFileText {
  std::string text;
  std::optional<std::filesystem::file_time_type> mtime;  // taken before the read
};

// The override directory as a ShaderLibrary keeps it: absolute and
// lexically normal. nullopt when `dir` is not an existing directory.
std::optional<std::filesystem::path> resolve_override_dir(const std::filesystem::path& dir);

// Reads `disk`, the override file of shader path `rel` (already
// normalized: normalize_shader_path). nullopt when nothing exists at
// `disk` (the caller falls back to the embedded table); otherwise the text
// or the Error that says why it cannot be used (an existing but broken
// file wins over an embedded one: the user meant that file).
std::optional<Result<ShaderFileText>> read_shader_file_from_disk(const std::filesystem::path& disk,
                                                                 const std::string& rel);

}  // namespace marea::detail
