// marea/gl/program.hpp -- GLSL programs built from stage files (the thesis's
// CShader, done properly): shared #includes, prepended #defines, cached
// uniform locations, a visible fallback when a file is bad, hot reload.
//
// What it does NOT do: no SPIR-V, no pipeline state, no file watching thread
// (the app calls reload_if_changed() when it wants, e.g. once a frame).
//
// The business rule (thesis): a stage file that is missing, has the wrong
// extension for its stage, is empty, is binary / not UTF-8, does not compile
// or does not link never stops the application. No code of that file runs:
// the Program holds a visible fallback program instead, and the Logger is
// told which file, which line and why ("shader.*" ids), with compile-log
// line numbers mapped back through #include to the original file:line.
//
// Usage:
//   marea::gl::ShaderLibrary shaders(log);          // embedded defaults
//   shaders.set_override_dir("shaders/");            // optional, for dev
//   marea::gl::Program lake = marea::gl::Program::build(
//       {.name = "lake", .stages = {"lake/lake.vert", "lake/lake.frag"},
//        .defines = {"FRESNEL_EXACT 1"}}, shaders, log);
//   lake.use();
//   lake.set("u_time", t);                           // unknown name: warns once
//   if (lake.reload_if_changed()) { /* rebuilt; on failure the last good one stays */ }
//
// Thread safety: GL thread only (the thread whose context is current).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "marea/gl/gl_object.hpp"
#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea::gl {

enum class ShaderStage { vertex, fragment, geometry, compute };
// The stage a file's extension names: .vert .frag .geom .comp; nullopt
// otherwise (.glsl is include-only).
std::optional<ShaderStage> stage_from_path(std::string_view path);

// Where shader files come from: the table embedded at build time, optionally
// overridden file by file from a directory on disk (same relative paths).
class ShaderLibrary {
 public:
  explicit ShaderLibrary(Logger log = {});
  // Files found under `dir` take precedence over embedded ones. An empty
  // path removes the override. A missing directory is logged
  // ("shader.override_dir_missing") and ignored.
  void set_override_dir(const std::filesystem::path& dir);
  const std::optional<std::filesystem::path>& override_dir() const;

  struct File {
    std::string path;   // the relative path asked for
    std::string origin; // "embedded:<path>" or the absolute disk path
    std::string text;
    std::optional<std::filesystem::file_time_type> mtime;  // disk files only
  };
  // Reads a file: override dir first, then the embedded table. Errors:
  // "shader.file_missing", "shader.file_empty", "shader.file_not_text".
  Result<File> read(std::string_view path) const;
  // Current modification time of a disk-backed file (nullopt if embedded or gone).
  std::optional<std::filesystem::file_time_type> mtime(std::string_view path) const;
  const Logger& logger() const;

 private:
  Logger log_;
  std::optional<std::filesystem::path> override_dir_;
};

struct ProgramDesc {
  std::string name;                  // for logs, e.g. "lake"
  std::vector<std::string> stages;   // relative paths; the stage comes from the extension
  std::vector<std::string> defines;  // "NAME" or "NAME VALUE", prepended after #version
};

class Program {
 public:
  // Always returns a usable Program. When any stage fails, the result is the
  // fallback program (magenta for draw programs; a no-op for compute) and
  // ok() is false; the reason is logged and kept in last_error().
  static Program build(const ProgramDesc& desc, const ShaderLibrary& library, const Logger& log);
  Program() = default;
  Program(Program&&) noexcept;
  Program& operator=(Program&&) noexcept;
  ~Program();

  bool ok() const;                   // false when the fallback is in use
  bool is_compute() const;
  const std::string& name() const;
  const std::optional<Error>& last_error() const;
  unsigned id() const;               // the GL program name currently in use

  void use() const;

  // Uniform setters with cached locations; an unknown name warns once per
  // name ("shader.unknown_uniform") and is otherwise a no-op.
  void set(std::string_view name, int v) const;
  void set(std::string_view name, float v) const;
  void set(std::string_view name, const glm::vec2& v) const;
  void set(std::string_view name, const glm::vec3& v) const;
  void set(std::string_view name, const glm::vec4& v) const;
  void set(std::string_view name, const glm::ivec2& v) const;
  void set(std::string_view name, const glm::mat3& v) const;
  void set(std::string_view name, const glm::mat4& v) const;
  // Binds `texture` (a GL texture name) to `unit` and sets the sampler uniform.
  void set_texture(std::string_view name, int unit, unsigned target, unsigned texture) const;

  // Hot reload: when any file the program was built from (stages and their
  // includes) changed on disk, rebuilds. On success switches to the new
  // program and returns true; on failure keeps the last good program (or the
  // fallback if there never was one), logs why and returns false.
  bool reload_if_changed();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marea::gl
