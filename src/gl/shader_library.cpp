// ShaderLibrary: shader files from the embedded table, overridden per file
// from a directory on disk. GL-free; what needs no embedded table (the
// override directory's resolution, reading and checking a disk file) is
// marea::sim's src/sim/shader_file.cpp. It stays in marea::gl because the
// embedded table is generated into this target with the shaders, and
// ShaderLibrary is part of the public marea/gl/program.hpp.
#include <algorithm>
#include <system_error>

#include "embedded_shaders.hpp"
#include "marea/gl/program.hpp"
#include "program_impl.hpp"
#include "sim/glsl_preprocess.hpp"
#include "sim/shader_file.hpp"

namespace marea::gl {
namespace {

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
  override_dir_ = marea::detail::resolve_override_dir(dir);
  if (!override_dir_) {
    log_.warning("shader.override_dir_missing", "shader override directory '" + dir.string() +
                                                    "' does not exist or is not a directory; using the embedded "
                                                    "shaders only");
    return;
  }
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
  if (auto disk = override_file(library, rel))
    if (auto r = marea::detail::read_shader_file_from_disk(*disk, rel)) {
      if (!*r) return r->error();
      return ShaderLibrary::File{rel, disk->string(), std::move((*r)->text), (*r)->mtime};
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
