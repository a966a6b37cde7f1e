// marea/gl/program.hpp -- GLSL programs built from stage files (the thesis's
// CShader, done properly): shared #includes, prepended #defines, cached
// uniform locations, a visible fallback when a file is bad, hot reload.
//
// What it does NOT do: no SPIR-V, no pipeline state, no file watching thread
// (the app calls reload_if_changed() when it wants, e.g. once a frame), no
// #if evaluation (the driver does that), no uniform blocks or arrays setters.
// docs/shaders.md has the rules for shader authors and every log id.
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
// Thread safety: Program is GL-thread only (the thread whose context is
// current); ShaderLibrary does no GL and may be shared read-only.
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
// otherwise (.glsl is include-only). Thread safety: any thread.
std::optional<ShaderStage> stage_from_path(std::string_view path);
// "vertex", "fragment", "geometry", "compute".
const char* to_string(ShaderStage stage);

// Where shader files come from: the table embedded at build time, optionally
// overridden file by file from a directory on disk (same relative paths).
// A file present in the override directory always wins, even when it is
// broken (empty, not text): the user meant that file, and is told why it
// cannot be used. Paths are relative to the shaders root, '/'-separated, and
// may not leave it ("../x" is "shader.bad_path").
//
// Copyable and cheap (a Logger and a path); a Program keeps a copy of the
// library it was built from, so hot reload sees the override directory that
// was set at build time. Thread safety: a const ShaderLibrary may be used
// from several threads (it only reads files); no GL is involved.
class ShaderLibrary {
 public:
  explicit ShaderLibrary(Logger log = {});
  // Files found under `dir` take precedence over embedded ones. An empty
  // path removes the override. A missing directory is logged
  // ("shader.override_dir_missing") and ignored.
  void set_override_dir(const std::filesystem::path& dir);
  const std::optional<std::filesystem::path>& override_dir() const;

  struct File {
    std::string path;    // the relative path asked for
    std::string origin;  // "embedded:<path>" or the absolute disk path
    std::string text;
    std::optional<std::filesystem::file_time_type> mtime;  // disk files only
  };
  // Reads a file: override dir first, then the embedded table. Errors (also
  // logged as errors): "shader.bad_path", "shader.file_missing",
  // "shader.file_unreadable", "shader.file_too_large" (over 4 MiB),
  // "shader.file_empty" (0 bytes or only whitespace), "shader.file_not_text"
  // (NUL or control bytes, invalid UTF-8; the message gives line and offset).
  Result<File> read(std::string_view path) const;
  // True when `path` exists in the override dir or the embedded table (even
  // if it could not be read).
  bool exists(std::string_view path) const;
  // Current modification time of a disk-backed file (nullopt if embedded or gone).
  std::optional<std::filesystem::file_time_type> mtime(std::string_view path) const;
  const Logger& logger() const;

 private:
  Logger log_;
  std::optional<std::filesystem::path> override_dir_;
};

// What a program is made of. Defaults: no name ("" is logged as "unnamed"),
// no stages (an error), no defines.
//   stages: one file per stage; the stage comes from the extension. Either a
//           single .comp, or a .vert with optional .geom and .frag.
//   defines: "NAME" or "NAME VALUE", prepended after `#version 450 core` in
//           every stage, in this order.

// Source rules (docs/shaders.md): `#include "path"` resolves beside the
// including file first, then from the shaders root; each file is included
// once per stage; a cycle is an error naming the chain. A stage file may
// begin with `#version 450 [core]` (dropped); any other #version is an error.
struct ProgramDesc {
  std::string name;                  // for logs, e.g. "lake"
  std::vector<std::string> stages;   // relative paths; the stage comes from the extension
  std::vector<std::string> defines;  // "NAME" or "NAME VALUE", prepended after #version
};

namespace detail {
struct ProgramState;    // src/gl/program_impl.hpp
struct ProgramBuilder;  // src/gl/program_impl.hpp (tests reach the fallback path through it)
}  // namespace detail

class Program {
 public:
  // Always returns a usable Program. When any stage fails, the result is the
  // fallback program (magenta/black stripes for draw programs; a no-op for
  // compute) and ok() is false; the reason is logged as an error and kept in
  // last_error(), followed by a "shader.fallback_used" warning.
  // Errors (log ids): those of ShaderLibrary::read for each file, plus
  //   "shader.bad_extension"  a stage file without .vert/.frag/.geom/.comp
  //   "shader.bad_stages"     no stages, a stage twice, compute mixed with draw
  //   "shader.bad_define"     a define that is not NAME or NAME VALUE
  //   "shader.include_missing" / "shader.include_malformed" / "shader.include_cycle"
  //   "shader.version_directive"  a #version other than a leading 450 [core]
  //   "shader.compile_failed" the driver log, each line rewritten to
  //                           "<file>:<line>: <message>" through the includes
  //   "shader.link_failed"    the driver's link log
  //   "shader.fallback_failed" even the embedded fallback failed: id() is 0
  // A successful compile with a non-empty driver log logs it as info
  // ("shader.compile_log"). The ShaderLibrary is copied into the Program.
  // Thread safety: GL thread only.
  static Program build(const ProgramDesc& desc, const ShaderLibrary& library, const Logger& log);
  // The same with modules: more files of stages the program has, each
  // compiled as its own shader object and linked in (GLSL's separate
  // compilation units): a stage calls functions it declares and a module
  // defines, e.g. a reflection technique's lookups (marea/gl/reflection.hpp).
  // A module of a stage the program lacks (or a .comp) is
  // "shader.bad_stages"; modules are watched for hot reload as stages are.
  static Program build(const ProgramDesc& desc, const std::vector<std::string>& modules,
                       const ShaderLibrary& library, const Logger& log);
  Program();  // empty: ok() false, id() 0; defined out of line (ProgramState is incomplete here)
  Program(Program&&) noexcept;
  Program& operator=(Program&&) noexcept;
  ~Program();

  // False when the fallback is in use. After a failed reload of a program
  // that was good, ok() stays true (the last good program runs) and
  // last_error() says why the reload failed.
  bool ok() const;
  bool is_compute() const;
  const std::string& name() const;
  const std::optional<Error>& last_error() const;
  // The GL program name currently in use (changes on a successful reload
  // or to the fallback's): for GL queries such as glGetUniformBlockIndex.
  unsigned id() const;
  ProgramRef ref() const { return {id()}; }  // the same as a typed, non-owning handle

  void use() const;

  // Uniform setters (glProgramUniform*: the program need not be bound) with
  // locations cached per name. An unknown name warns once per name
  // ("shader.unknown_uniform"; only debug level while the fallback runs,
  // which lacks the real program's uniforms) and is otherwise a no-op. A
  // value of the wrong type for the uniform warns once
  // ("shader.uniform_type_mismatch") and is not set, rather than raising a
  // GL error. int also sets sampler and image uniforms.
  // True when the program has an active uniform `name` (no warning either
  // way): for code that serves programs which may not use all it could set.
  bool has_uniform(std::string_view name) const;
  void set(std::string_view name, int v) const;
  void set(std::string_view name, float v) const;
  void set(std::string_view name, const glm::vec2& v) const;
  void set(std::string_view name, const glm::vec3& v) const;
  void set(std::string_view name, const glm::vec4& v) const;
  void set(std::string_view name, const glm::ivec2& v) const;
  void set(std::string_view name, const glm::mat3& v) const;
  void set(std::string_view name, const glm::mat4& v) const;
  // Binds `texture` (a GL texture name of kind `target`, e.g.
  // GL_TEXTURE_CUBE_MAP) to texture `unit` and sets the sampler uniform to
  // it. A sampler whose type does not fit `target` warns once
  // ("shader.sampler_target_mismatch"). Precondition: 0 <= unit <
  // GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS (asserted; ignored in release).
  void set_texture(std::string_view name, int unit, unsigned target, unsigned texture) const;
  // The same with a typed handle (its target travels with it).
  void set_texture(std::string_view name, int unit, TextureRef texture) const {
    set_texture(name, unit, texture.target, texture.id);
  }

  // Hot reload: when any file the program was built from (stages and their
  // includes) changed on disk, rebuilds. On success switches to the new
  // program and returns true; on failure keeps the last good program (or the
  // fallback if there never was one), logs why and returns false.
  // Files are compared by modification time through the ShaderLibrary copy,
  // so only override-dir files can change; a file that appears in (or
  // disappears from) the override dir counts as a change too, and so does a
  // missing file or include that appears. Logs "shader.reloaded" (info) or
  // the build error plus "shader.reload_failed" (error).
  bool reload_if_changed();

 private:
  friend struct detail::ProgramBuilder;
  std::unique_ptr<detail::ProgramState> impl_;
};

}  // namespace marea::gl
