// Reading an override shader file from disk (shader_file.hpp). GL-free.
#include "shader_file.hpp"

#include <algorithm>
#include <fstream>
#include <string_view>
#include <system_error>

#include "glsl_preprocess.hpp"

namespace marea::detail {

std::optional<std::filesystem::path> resolve_override_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return std::nullopt;
  std::filesystem::path absolute = std::filesystem::absolute(dir, ec);
  return (ec ? dir : absolute).lexically_normal();
}

std::optional<Result<ShaderFileText>> read_shader_file_from_disk(const std::filesystem::path& disk,
                                                                 const std::string& rel) {
  std::error_code ec;
  const auto status = std::filesystem::status(disk, ec);
  if (!std::filesystem::exists(status)) return std::nullopt;
  const std::string where = "'" + rel + "' (" + disk.string() + ")";
  if (!std::filesystem::is_regular_file(status))
    return Error{"shader.file_unreadable", "shader file " + where + " is not a regular file"};
  // The mtime is taken before the read, so a write during the read is seen by the next reload.
  const auto mtime = std::filesystem::last_write_time(disk, ec);
  const auto size = std::filesystem::file_size(disk, ec);
  if (!ec && size > kMaxShaderBytes)
    return Error{"shader.file_too_large", "shader file " + where + " is " + std::to_string(size) +
                                              " bytes; shader sources are limited to " +
                                              std::to_string(kMaxShaderBytes) + " bytes"};
  std::ifstream in(disk, std::ios::binary);
  if (!in) return Error{"shader.file_unreadable", "shader file " + where + " cannot be opened for reading"};
  // Read what file_size promised, then whatever follows (a file growing under us).
  std::string text(ec ? 0 : static_cast<size_t>(size), '\0');
  // The first kShaderProbeBytes first: if their complete lines are not
  // text, that is the error, and the rest is never read.
  const size_t head = std::min(text.size(), kShaderProbeBytes);
  in.read(text.data(), static_cast<std::streamsize>(head));
  size_t got = static_cast<size_t>(std::max<std::streamsize>(in.gcount(), 0));
  if (got == head && head < text.size()) {
    const size_t lines = std::string_view(text.data(), got).rfind('\n');
    if (lines != std::string_view::npos)
      if (auto valid = validate_shader_text(std::string_view(text.data(), lines + 1), rel);
          !valid && valid.error().id == "shader.file_not_text") {
        Error e = valid.error();
        e.message += " (" + disk.string() + ", found in its first " + std::to_string(got) + " bytes)";
        return e;
      }
    in.read(text.data() + got, static_cast<std::streamsize>(text.size() - got));
    got += static_cast<size_t>(std::max<std::streamsize>(in.gcount(), 0));
  }
  text.resize(got);
  char chunk[4096];
  while (in && text.size() <= kMaxShaderBytes) {
    in.read(chunk, sizeof chunk);
    text.append(chunk, static_cast<size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  }
  if (in.bad()) return Error{"shader.file_unreadable", "shader file " + where + ": read error"};
  if (auto valid = validate_shader_text(text, rel); !valid) {
    Error e = valid.error();
    e.message += " (" + disk.string() + ")";
    return e;
  }
  return ShaderFileText{std::move(text), ec ? std::nullopt : std::optional<std::filesystem::file_time_type>(mtime)};
}

}  // namespace marea::detail
