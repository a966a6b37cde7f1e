// Internals of marea::gl::Program shared by program.cpp (build, fallback,
// hot reload) and program_uniforms.cpp (uniform setters). Not installed.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "marea/gl/gl_object.hpp"
#include "marea/gl/program.hpp"

namespace marea::gl::detail {

struct ProgramState {
  ProgramDesc desc;
  std::vector<std::string> modules;  // Program::build's extra compilation units
  ShaderLibrary library;  // a copy: the override dir as it was at build time
  Logger log;
  GlObject program;  // the good program, or the fallback; empty when even the fallback failed
  bool ok = false;
  bool compute = false;
  std::optional<Error> last_error;

  // Every file the last build looked at (stages, includes, include
  // candidates that were missing) with its mtime then; nullopt = embedded or absent.
  struct Stamp {
    std::string path;
    std::optional<std::filesystem::file_time_type> mtime;
  };
  std::vector<Stamp> watched;

  // Uniform cache: location (-1 when unknown) and GL type (0 when the
  // resource query could not tell, e.g. "u_array[3]").
  struct Uniform {
    int location = -1;
    unsigned type = 0;
  };
  std::map<std::string, Uniform, std::less<>> uniforms;
  std::set<std::string, std::less<>> warned;  // "<kind>:<name>" warned once
  int max_texture_units = 0;                  // GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, queried on first use

  // Names the application set that exist in the program.
  std::vector<std::string> set_names() const {
    std::vector<std::string> names;
    for (const auto& [name, u] : uniforms)
      if (u.location >= 0) names.push_back(name);
    return names;
  }

  void forget_uniforms() {
    uniforms.clear();
    warned.clear();
  }
};

// Reads a shader file as ShaderLibrary::read does, without logging (the
// Program logs with the program's name as context).
Result<ShaderLibrary::File> read_shader_file(const ShaderLibrary& library, std::string_view path);

// Copies the values of the uniforms `names` from program `from` to program
// `to`, where both have the uniform with the same type; returns how many were
// copied. Hot reload passes the names the application set through the
// Program, so a rebuilt program keeps values set once (sampler units,
// constants) while an initializer edited in the shader still takes effect
// for uniforms the application never set.
int copy_uniform_values(unsigned from, unsigned to, const std::vector<std::string>& names);

struct ProgramBuilder {
  // Program::build with the fallback taken from `fallback_library` instead
  // of the embedded-only library: lets a test break the fallback on purpose.
  static Program build(const ProgramDesc& desc, const ShaderLibrary& library, const ShaderLibrary& fallback_library,
                       const Logger& log, const std::vector<std::string>& modules = {});
};

}  // namespace marea::gl::detail
