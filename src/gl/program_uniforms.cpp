// Program's uniform setters: locations and types cached per name, unknown
// names and wrong types warned once, values set with glProgramUniform* so
// the program need not be bound.
#include <epoxy/gl.h>

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <glm/gtc/type_ptr.hpp>
#include <string>
#include <vector>

#include "marea/gl/program.hpp"
#include "program_impl.hpp"

namespace marea::gl {
namespace {

// What a setter writes; each accepts the GL uniform types listed in accepts().
enum class Kind { int1, float1, vec2, vec3, vec4, ivec2, mat3, mat4, sampler };

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::int1:
      return "int";
    case Kind::float1:
      return "float";
    case Kind::vec2:
      return "vec2";
    case Kind::vec3:
      return "vec3";
    case Kind::vec4:
      return "vec4";
    case Kind::ivec2:
      return "ivec2";
    case Kind::mat3:
      return "mat3";
    case Kind::mat4:
      return "mat4";
    case Kind::sampler:
      return "sampler";
  }
  return "?";
}

// Samplers, images and atomic counters: every type that is not a plain
// scalar, vector or matrix.
bool is_opaque(GLenum type) {
  switch (type) {
    case GL_FLOAT:
    case GL_FLOAT_VEC2:
    case GL_FLOAT_VEC3:
    case GL_FLOAT_VEC4:
    case GL_DOUBLE:
    case GL_DOUBLE_VEC2:
    case GL_DOUBLE_VEC3:
    case GL_DOUBLE_VEC4:
    case GL_INT:
    case GL_INT_VEC2:
    case GL_INT_VEC3:
    case GL_INT_VEC4:
    case GL_UNSIGNED_INT:
    case GL_UNSIGNED_INT_VEC2:
    case GL_UNSIGNED_INT_VEC3:
    case GL_UNSIGNED_INT_VEC4:
    case GL_BOOL:
    case GL_BOOL_VEC2:
    case GL_BOOL_VEC3:
    case GL_BOOL_VEC4:
    case GL_FLOAT_MAT2:
    case GL_FLOAT_MAT3:
    case GL_FLOAT_MAT4:
    case GL_FLOAT_MAT2x3:
    case GL_FLOAT_MAT2x4:
    case GL_FLOAT_MAT3x2:
    case GL_FLOAT_MAT3x4:
    case GL_FLOAT_MAT4x2:
    case GL_FLOAT_MAT4x3:
    case GL_DOUBLE_MAT2:
    case GL_DOUBLE_MAT3:
    case GL_DOUBLE_MAT4:
    case GL_DOUBLE_MAT2x3:
    case GL_DOUBLE_MAT2x4:
    case GL_DOUBLE_MAT3x2:
    case GL_DOUBLE_MAT3x4:
    case GL_DOUBLE_MAT4x2:
    case GL_DOUBLE_MAT4x3:
      return false;
    default:
      return true;
  }
}

// The glUniform* rules (GL 4.5 core, 7.6.1): bool uniforms take int and
// float setters of their size; samplers take glUniform1i only.
bool accepts(Kind k, GLenum type) {
  if (type == 0) return true;  // type unknown (e.g. an array element): let GL decide
  switch (k) {
    case Kind::int1:
      return type == GL_INT || type == GL_BOOL || is_opaque(type);
    case Kind::float1:
      return type == GL_FLOAT || type == GL_BOOL;
    case Kind::vec2:
      return type == GL_FLOAT_VEC2 || type == GL_BOOL_VEC2;
    case Kind::vec3:
      return type == GL_FLOAT_VEC3 || type == GL_BOOL_VEC3;
    case Kind::vec4:
      return type == GL_FLOAT_VEC4 || type == GL_BOOL_VEC4;
    case Kind::ivec2:
      return type == GL_INT_VEC2 || type == GL_BOOL_VEC2;
    case Kind::mat3:
      return type == GL_FLOAT_MAT3;
    case Kind::mat4:
      return type == GL_FLOAT_MAT4;
    case Kind::sampler:
      return is_opaque(type);
  }
  return false;
}

// The texture target a sampler type reads; 0 when not checked.
GLenum sampler_target(GLenum type) {
  switch (type) {
    case GL_SAMPLER_1D:
    case GL_SAMPLER_1D_SHADOW:
    case GL_INT_SAMPLER_1D:
    case GL_UNSIGNED_INT_SAMPLER_1D:
      return GL_TEXTURE_1D;
    case GL_SAMPLER_2D:
    case GL_SAMPLER_2D_SHADOW:
    case GL_INT_SAMPLER_2D:
    case GL_UNSIGNED_INT_SAMPLER_2D:
      return GL_TEXTURE_2D;
    case GL_SAMPLER_3D:
    case GL_INT_SAMPLER_3D:
    case GL_UNSIGNED_INT_SAMPLER_3D:
      return GL_TEXTURE_3D;
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_CUBE_SHADOW:
    case GL_INT_SAMPLER_CUBE:
    case GL_UNSIGNED_INT_SAMPLER_CUBE:
      return GL_TEXTURE_CUBE_MAP;
    case GL_SAMPLER_2D_ARRAY:
    case GL_SAMPLER_2D_ARRAY_SHADOW:
    case GL_INT_SAMPLER_2D_ARRAY:
    case GL_UNSIGNED_INT_SAMPLER_2D_ARRAY:
      return GL_TEXTURE_2D_ARRAY;
    case GL_SAMPLER_CUBE_MAP_ARRAY:
    case GL_SAMPLER_CUBE_MAP_ARRAY_SHADOW:
    case GL_INT_SAMPLER_CUBE_MAP_ARRAY:
    case GL_UNSIGNED_INT_SAMPLER_CUBE_MAP_ARRAY:
      return GL_TEXTURE_CUBE_MAP_ARRAY;
    case GL_SAMPLER_2D_MULTISAMPLE:
    case GL_INT_SAMPLER_2D_MULTISAMPLE:
    case GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE:
      return GL_TEXTURE_2D_MULTISAMPLE;
    case GL_SAMPLER_BUFFER:
    case GL_INT_SAMPLER_BUFFER:
    case GL_UNSIGNED_INT_SAMPLER_BUFFER:
      return GL_TEXTURE_BUFFER;
    default:
      return 0;
  }
}

std::string who(const detail::ProgramState& impl) {
  return "program '" + (impl.desc.name.empty() ? std::string("unnamed") : impl.desc.name) + "'";
}

// Logs once per (what, name) for this program build.
void warn_once(detail::ProgramState& impl, std::string_view what, std::string_view name, LogLevel level,
               const std::string& text) {
  std::string key = std::string(what) + ":" + std::string(name);
  if (impl.warned.count(key)) return;
  impl.warned.insert(std::move(key));
  impl.log.log(level, what, text);
}

// The cached uniform, or nullptr (warned once) when the program has no such
// active uniform or its type does not take a `k` value.
// The cache entry for `name`, queried on first use (location -1: no such
// active uniform). Warns about nothing.
const detail::ProgramState::Uniform& lookup(detail::ProgramState* impl, std::string_view name) {
  auto it = impl->uniforms.find(name);
  if (it == impl->uniforms.end()) {
    const std::string n(name);
    detail::ProgramState::Uniform u;
    u.location = glGetUniformLocation(impl->program.id(), n.c_str());
    const GLuint index = glGetProgramResourceIndex(impl->program.id(), GL_UNIFORM, n.c_str());
    if (u.location >= 0 && index != GL_INVALID_INDEX) {
      const GLenum prop = GL_TYPE;
      GLint type = 0;
      glGetProgramResourceiv(impl->program.id(), GL_UNIFORM, index, 1, &prop, 1, nullptr, &type);
      u.type = static_cast<unsigned>(type);
    }
    it = impl->uniforms.emplace(n, u).first;
  }
  return it->second;
}

const detail::ProgramState::Uniform* find(detail::ProgramState* impl, std::string_view name, Kind k) {
  if (!impl || !impl->program) return nullptr;
  const detail::ProgramState::Uniform& u = lookup(impl, name);
  if (u.location < 0) {
    // The fallback lacks the real program's uniforms by design: not worth a warning.
    warn_once(*impl, "shader.unknown_uniform", name, impl->ok ? LogLevel::warning : LogLevel::debug,
              who(*impl) + ": no active uniform '" + std::string(name) +
                  "' (not declared, misspelt, or optimised away); setting it does nothing");
    return nullptr;
  }
  if (!accepts(k, u.type)) {
    warn_once(
        *impl, "shader.uniform_type_mismatch", name, LogLevel::warning,
        who(*impl) + ": uniform '" + std::string(name) + "' (GL type 0x" +
            [&] {
              char hex[16];
              std::snprintf(hex, sizeof hex, "%04X", u.type);
              return std::string(hex);
            }() +
            ") cannot be set from a " + kind_name(k) + "; not set");
    return nullptr;
  }
  return &u;
}

// How to copy one uniform element: which glGetUniform*/glProgramUniform*
// family, how many components, and for matrices the column/row counts.
struct Layout {
  char base = 0;  // 'f' float, 'i' int/bool/opaque, 'u' unsigned; 0 = not copied (double)
  int components = 0;
  int columns = 0, rows = 0;  // matrices only
};

Layout layout_of(GLenum type) {
  switch (type) {
    case GL_FLOAT:
      return {'f', 1};
    case GL_FLOAT_VEC2:
      return {'f', 2};
    case GL_FLOAT_VEC3:
      return {'f', 3};
    case GL_FLOAT_VEC4:
      return {'f', 4};
    case GL_INT:
    case GL_BOOL:
      return {'i', 1};
    case GL_INT_VEC2:
    case GL_BOOL_VEC2:
      return {'i', 2};
    case GL_INT_VEC3:
    case GL_BOOL_VEC3:
      return {'i', 3};
    case GL_INT_VEC4:
    case GL_BOOL_VEC4:
      return {'i', 4};
    case GL_UNSIGNED_INT:
      return {'u', 1};
    case GL_UNSIGNED_INT_VEC2:
      return {'u', 2};
    case GL_UNSIGNED_INT_VEC3:
      return {'u', 3};
    case GL_UNSIGNED_INT_VEC4:
      return {'u', 4};
    case GL_FLOAT_MAT2:
      return {'f', 4, 2, 2};
    case GL_FLOAT_MAT3:
      return {'f', 9, 3, 3};
    case GL_FLOAT_MAT4:
      return {'f', 16, 4, 4};
    case GL_FLOAT_MAT2x3:
      return {'f', 6, 2, 3};
    case GL_FLOAT_MAT2x4:
      return {'f', 8, 2, 4};
    case GL_FLOAT_MAT3x2:
      return {'f', 6, 3, 2};
    case GL_FLOAT_MAT3x4:
      return {'f', 12, 3, 4};
    case GL_FLOAT_MAT4x2:
      return {'f', 8, 4, 2};
    case GL_FLOAT_MAT4x3:
      return {'f', 12, 4, 3};
    default:
      return is_opaque(type) ? Layout{'i', 1} : Layout{};
  }
}

void copy_element(GLuint from, GLint from_loc, GLuint to, GLint to_loc, const Layout& l) {
  if (l.base == 'i') {
    GLint v[4] = {};
    glGetUniformiv(from, from_loc, v);
    if (l.components == 1) glProgramUniform1iv(to, to_loc, 1, v);
    if (l.components == 2) glProgramUniform2iv(to, to_loc, 1, v);
    if (l.components == 3) glProgramUniform3iv(to, to_loc, 1, v);
    if (l.components == 4) glProgramUniform4iv(to, to_loc, 1, v);
  } else if (l.base == 'u') {
    GLuint v[4] = {};
    glGetUniformuiv(from, from_loc, v);
    if (l.components == 1) glProgramUniform1uiv(to, to_loc, 1, v);
    if (l.components == 2) glProgramUniform2uiv(to, to_loc, 1, v);
    if (l.components == 3) glProgramUniform3uiv(to, to_loc, 1, v);
    if (l.components == 4) glProgramUniform4uiv(to, to_loc, 1, v);
  } else if (l.base == 'f') {
    GLfloat v[16] = {};
    glGetUniformfv(from, from_loc, v);
    const int key = l.columns * 10 + l.rows;
    switch (key) {
      case 0:
        if (l.components == 1) glProgramUniform1fv(to, to_loc, 1, v);
        if (l.components == 2) glProgramUniform2fv(to, to_loc, 1, v);
        if (l.components == 3) glProgramUniform3fv(to, to_loc, 1, v);
        if (l.components == 4) glProgramUniform4fv(to, to_loc, 1, v);
        break;
      case 22:
        glProgramUniformMatrix2fv(to, to_loc, 1, GL_FALSE, v);
        break;
      case 33:
        glProgramUniformMatrix3fv(to, to_loc, 1, GL_FALSE, v);
        break;
      case 44:
        glProgramUniformMatrix4fv(to, to_loc, 1, GL_FALSE, v);
        break;
      case 23:
        glProgramUniformMatrix2x3fv(to, to_loc, 1, GL_FALSE, v);
        break;
      case 24:
        glProgramUniformMatrix2x4fv(to, to_loc, 1, GL_FALSE, v);
        break;
      case 32:
        glProgramUniformMatrix3x2fv(to, to_loc, 1, GL_FALSE, v);
        break;
      case 34:
        glProgramUniformMatrix3x4fv(to, to_loc, 1, GL_FALSE, v);
        break;
      case 42:
        glProgramUniformMatrix4x2fv(to, to_loc, 1, GL_FALSE, v);
        break;
      case 43:
        glProgramUniformMatrix4x3fv(to, to_loc, 1, GL_FALSE, v);
        break;
      default:
        break;
    }
  }
}

}  // namespace

namespace detail {

int copy_uniform_values(unsigned from, unsigned to, const std::vector<std::string>& names) {
  const auto type_of = [](GLuint program, const std::string& name) -> GLenum {
    const GLuint index = glGetProgramResourceIndex(program, GL_UNIFORM, name.c_str());
    if (index == GL_INVALID_INDEX) return 0;
    const GLenum prop = GL_TYPE;
    GLint type = 0;
    glGetProgramResourceiv(program, GL_UNIFORM, index, 1, &prop, 1, nullptr, &type);
    return static_cast<GLenum>(type);
  };
  int copied = 0;
  for (const std::string& name : names) {
    const GLint a = glGetUniformLocation(from, name.c_str()), b = glGetUniformLocation(to, name.c_str());
    if (a < 0 || b < 0) continue;
    const GLenum type = type_of(from, name);
    const Layout l = layout_of(type);
    if (type == 0 || type != type_of(to, name) || l.base == 0) continue;  // the type changed, or unknown
    copy_element(from, a, to, b, l);
    ++copied;
  }
  return copied;
}

}  // namespace detail

bool Program::has_uniform(std::string_view name) const {
  return impl_ && impl_->program && lookup(impl_.get(), name).location >= 0;
}

void Program::set(std::string_view name, int v) const {
  if (const auto* u = find(impl_.get(), name, Kind::int1)) glProgramUniform1i(impl_->program.id(), u->location, v);
}
void Program::set(std::string_view name, float v) const {
  if (const auto* u = find(impl_.get(), name, Kind::float1)) glProgramUniform1f(impl_->program.id(), u->location, v);
}
void Program::set(std::string_view name, const glm::vec2& v) const {
  if (const auto* u = find(impl_.get(), name, Kind::vec2))
    glProgramUniform2fv(impl_->program.id(), u->location, 1, glm::value_ptr(v));
}
void Program::set(std::string_view name, const glm::vec3& v) const {
  if (const auto* u = find(impl_.get(), name, Kind::vec3))
    glProgramUniform3fv(impl_->program.id(), u->location, 1, glm::value_ptr(v));
}
void Program::set(std::string_view name, const glm::vec4& v) const {
  if (const auto* u = find(impl_.get(), name, Kind::vec4))
    glProgramUniform4fv(impl_->program.id(), u->location, 1, glm::value_ptr(v));
}
void Program::set(std::string_view name, const glm::ivec2& v) const {
  if (const auto* u = find(impl_.get(), name, Kind::ivec2))
    glProgramUniform2iv(impl_->program.id(), u->location, 1, glm::value_ptr(v));
}
void Program::set(std::string_view name, const glm::mat3& v) const {
  // glm is column-major, as GLSL: no transpose.
  if (const auto* u = find(impl_.get(), name, Kind::mat3))
    glProgramUniformMatrix3fv(impl_->program.id(), u->location, 1, GL_FALSE, glm::value_ptr(v));
}
void Program::set(std::string_view name, const glm::mat4& v) const {
  if (const auto* u = find(impl_.get(), name, Kind::mat4))
    glProgramUniformMatrix4fv(impl_->program.id(), u->location, 1, GL_FALSE, glm::value_ptr(v));
}

void Program::set_texture(std::string_view name, int unit, unsigned target, unsigned texture) const {
  GLint max_units = impl_ ? impl_->max_texture_units : 0;
  if (max_units == 0) {
    glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &max_units);
    if (impl_) impl_->max_texture_units = max_units;
  }
  assert(unit >= 0 && unit < max_units && "Program::set_texture: texture unit out of range");
  if (unit < 0 || unit >= max_units) return;
  // The texture is bound even when the uniform is unknown: the unit is
  // context state, and the fallback simply does not read it.
  glBindTextureUnit(static_cast<GLuint>(unit), texture);
  const auto* u = find(impl_.get(), name, Kind::sampler);
  if (!u) return;
  const GLenum wanted = sampler_target(u->type);
  if (wanted != 0 && wanted != target) {
    char text[96];
    std::snprintf(text, sizeof text, "sampler type 0x%04X reads target 0x%04X, the texture is bound as 0x%04X", u->type,
                  wanted, target);
    warn_once(*impl_, "shader.sampler_target_mismatch", name, LogLevel::warning,
              who(*impl_) + ": uniform '" + std::string(name) + "': " + text);
  }
  glProgramUniform1i(impl_->program.id(), u->location, unit);
}

}  // namespace marea::gl
