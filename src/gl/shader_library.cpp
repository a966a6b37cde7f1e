// ShaderLibrary: shader files from the embedded table, overridden per file
// from a directory on disk. GL-free.
#include <algorithm>
#include <fstream>
#include <system_error>

#include "embedded_shaders.hpp"
#include "marea/gl/program.hpp"
#include "program_impl.hpp"
#include "sim/glsl_preprocess.hpp"

namespace marea::gl {
namespace {

// Shader sources are small; anything bigger is almost surely the wrong file.
constexpr std::uintmax_t kMaxShaderBytes = 4u << 20;
// The first bytes read and checked for text before the rest of a file is:
// an image or archive saved under a shader name is told from these.
constexpr size_t kShaderProbeBytes = 4096;

const detail::EmbeddedShader* find_embedded(std::string_view path) {
  const auto table = detail::embedded_shaders();
  // A linear scan: the table holds tens of files, and this does not depend
  // on the generator's sort order matching operator<.
  const auto it =
      std::find_if(table.begin(), table.end(), [&](const detail::EmbeddedShader& e) { return e.path == path; });
  return it != table.end() ? &*it : nullptr;
}

std::optional<std::filesystem::path> override_file(const ShaderLibrary& library, const std::string& normalized) {
  if (!library.override_dir()) return std::nullopt;
  return *library.override_dir() / std::filesystem::path(normalized);
}

}  // namespace

std::optional<ShaderStage> stage_from_path(std::string_view path) {
  const auto ends = [&](std::string_view ext) { return path.size() > ext.size() && path.ends_with(ext); };
  if (ends(".vert")) return ShaderStage::vertex;
  if (ends(".frag")) return ShaderStage::fragment;
  if (ends(".geom")) return ShaderStage::geometry;
  if (ends(".comp")) return ShaderStage::compute;
  return std::nullopt;
}

const char* to_string(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::vertex:
      return "vertex";
    case ShaderStage::fragment:
      return "fragment";
    case ShaderStage::geometry:
      return "geometry";
    case ShaderStage::compute:
      return "compute";
  }
  return "?";
}

ShaderLibrary::ShaderLibrary(Logger log) : log_(std::move(log)) {}

void ShaderLibrary::set_override_dir(const std::filesystem::path& dir) {
  if (dir.empty()) {
    override_dir_.reset();
    return;
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    log_.warning("shader.override_dir_missing", "shader override directory '" + dir.string() +
                                                    "' does not exist or is not a directory; using the embedded "
                                                    "shaders only");
    override_dir_.reset();
    return;
  }
  std::filesystem::path absolute = std::filesystem::absolute(dir, ec);
  override_dir_ = (ec ? dir : absolute).lexically_normal();
  log_.info("shader.override_dir", "shader files in '" + override_dir_->string() + "' override the embedded ones");
}

const std::optional<std::filesystem::path>& ShaderLibrary::override_dir() const { return override_dir_; }

const Logger& ShaderLibrary::logger() const { return log_; }

bool ShaderLibrary::exists(std::string_view path) const {
  auto normalized = marea::detail::normalize_shader_path(path);
  if (!normalized) return false;
  if (auto file = override_file(*this, *normalized)) {
    std::error_code ec;
    if (std::filesystem::exists(*file, ec)) return true;
  }
  return find_embedded(*normalized) != nullptr;
}

std::optional<std::filesystem::file_time_type> ShaderLibrary::mtime(std::string_view path) const {
  auto normalized = marea::detail::normalize_shader_path(path);
  if (!normalized) return std::nullopt;
  auto file = override_file(*this, *normalized);
  if (!file) return std::nullopt;
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(*file, ec);
  if (ec) return std::nullopt;
  return t;
}

Result<ShaderLibrary::File> ShaderLibrary::read(std::string_view path) const {
  auto r = detail::read_shader_file(*this, path);
  if (!r) log_.error(r.error().id, r.error().message);
  return r;
}

namespace detail {

Result<ShaderLibrary::File> read_shader_file(const ShaderLibrary& library, std::string_view path) {
  auto normalized = marea::detail::normalize_shader_path(path);
  if (!normalized) return normalized.error();
  const std::string& rel = *normalized;

  // The override directory first: a file there wins even when it is broken.
  if (auto disk = override_file(library, rel)) {
    std::error_code ec;
    const auto status = std::filesystem::status(*disk, ec);
    if (std::filesystem::exists(status)) {
      const std::string where = "'" + rel + "' (" + disk->string() + ")";
      if (!std::filesystem::is_regular_file(status))
        return Error{"shader.file_unreadable", "shader file " + where + " is not a regular file"};
      // The mtime is taken before the read, so a write during the read is seen by the next reload.
      const auto mtime = std::filesystem::last_write_time(*disk, ec);
      const auto size = std::filesystem::file_size(*disk, ec);
      if (!ec && size > kMaxShaderBytes)
        return Error{"shader.file_too_large", "shader file " + where + " is " + std::to_string(size) +
                                                  " bytes; shader sources are limited to " +
                                                  std::to_string(kMaxShaderBytes) + " bytes"};
      std::ifstream in(*disk, std::ios::binary);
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
          if (auto valid = marea::detail::validate_shader_text(std::string_view(text.data(), lines + 1), rel);
              !valid && valid.error().id == "shader.file_not_text") {
            Error e = valid.error();
            e.message += " (" + disk->string() + ", found in its first " + std::to_string(got) + " bytes)";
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
      if (auto valid = marea::detail::validate_shader_text(text, rel); !valid) {
        Error e = valid.error();
        e.message += " (" + disk->string() + ")";
        return e;
      }
      return ShaderLibrary::File{rel, disk->string(), std::move(text),
                                 ec ? std::nullopt : std::optional<std::filesystem::file_time_type>(mtime)};
    }
  }

  if (const EmbeddedShader* e = find_embedded(rel)) {
    if (auto valid = marea::detail::validate_shader_text(e->text, rel); !valid) {
      Error err = valid.error();
      err.message += " (embedded)";
      return err;
    }
    return ShaderLibrary::File{rel, "embedded:" + rel, std::string(e->text), std::nullopt};
  }

  std::string looked = "the " + std::to_string(embedded_shaders().size()) + " embedded shaders";
  if (library.override_dir()) looked = "override directory '" + library.override_dir()->string() + "' and " + looked;
  return Error{"shader.file_missing", "shader file '" + rel + "' not found (looked in " + looked + ")"};
}

}  // namespace detail
}  // namespace marea::gl
