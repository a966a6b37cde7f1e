// Program: build from stage files, the visible fallback, hot reload.
// Uniform setters live in program_uniforms.cpp.
#include <epoxy/gl.h>

#include <algorithm>
#include <map>

#include "marea/gl/program.hpp"
#include "program_impl.hpp"
#include "sim/glsl_preprocess.hpp"

namespace marea::gl {
namespace {

using Stamps = std::vector<detail::ProgramState::Stamp>;

const ProgramDesc kDrawFallback{
    .name = "fallback", .stages = {"fallback/fallback.vert", "fallback/fallback.frag"}, .defines = {}};
const ProgramDesc kComputeFallback{.name = "fallback", .stages = {"fallback/fallback.comp"}, .defines = {}};

std::string display_name(const ProgramDesc& desc) {
  return "program '" + (desc.name.empty() ? "unnamed" : desc.name) + "'";
}

GLenum gl_stage(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::vertex:
      return GL_VERTEX_SHADER;
    case ShaderStage::fragment:
      return GL_FRAGMENT_SHADER;
    case ShaderStage::geometry:
      return GL_GEOMETRY_SHADER;
    case ShaderStage::compute:
      return GL_COMPUTE_SHADER;
  }
  return GL_VERTEX_SHADER;
}

// A compute program is one whose stages name a .comp file; it decides which
// fallback stands in when the description itself is broken.
bool wants_compute(const ProgramDesc& desc) {
  return std::any_of(desc.stages.begin(), desc.stages.end(),
                     [](const std::string& s) { return stage_from_path(s) == ShaderStage::compute; });
}

std::string shader_info_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 0)), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string program_info_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 0)), '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

// The stage list must make one valid program: one .comp, or a .vert with
// optional .geom and .frag, each at most once.
Result<std::vector<ShaderStage>> check_stages(const ProgramDesc& desc, const std::vector<std::string>& modules) {
  const std::string who = display_name(desc);
  if (desc.stages.empty()) return Error{"shader.bad_stages", who + ": no stage files given"};
  std::vector<ShaderStage> stages;
  for (const std::string& path : desc.stages) {
    auto stage = stage_from_path(path);
    if (!stage) {
      const bool include_only = path.ends_with(".glsl");
      return Error{"shader.bad_extension", who + ": '" + path + "' " +
                                               (include_only ? "is an include file (.glsl) and cannot be a stage"
                                                             : "has no shader stage extension") +
                                               "; stage files end in .vert, .frag, .geom or .comp"};
    }
    if (std::find(stages.begin(), stages.end(), *stage) != stages.end())
      return Error{"shader.bad_stages",
                   who + ": more than one " + std::string(to_string(*stage)) + " stage ('" + path + "')"};
    stages.push_back(*stage);
  }
  const auto contains = [&](ShaderStage s) { return std::find(stages.begin(), stages.end(), s) != stages.end(); };
  if (contains(ShaderStage::compute) && stages.size() > 1)
    return Error{"shader.bad_stages", who + ": a compute stage cannot be combined with other stages"};
  if (!contains(ShaderStage::compute) && !contains(ShaderStage::vertex))
    return Error{"shader.bad_stages", who + ": a draw program needs a vertex stage (.vert)"};
  // Modules: more compilation units of a stage the program has (GLSL links
  // several shader objects of one stage; exactly one of them has main()).
  for (const std::string& path : modules) {
    auto stage = stage_from_path(path);
    if (!stage || *stage == ShaderStage::compute || !contains(*stage))
      return Error{"shader.bad_stages", who + ": module '" + path +
                                            "' must be a .vert, .geom or .frag of a stage the program has"};
    stages.push_back(*stage);
  }
  return stages;
}

// While marea compiles, the driver's own KHR_debug copies of compile errors
// (source SHADER_COMPILER, with line numbers of the assembled source) are
// muted: marea logs the same errors mapped to file:line. The debug group
// restores the application's message filter on exit (KHR_debug 5.5.6).
class MuteCompilerDebugOutput {
 public:
  MuteCompilerDebugOutput() {
    GLint depth = 0, max_depth = 0;
    glGetIntegerv(GL_DEBUG_GROUP_STACK_DEPTH, &depth);
    glGetIntegerv(GL_MAX_DEBUG_GROUP_STACK_DEPTH, &max_depth);
    if (depth <= 0 || depth >= max_depth) return;  // no KHR_debug, or the stack is full
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, "marea: building a shader program");
    glDebugMessageControl(GL_DEBUG_SOURCE_SHADER_COMPILER, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
    pushed_ = true;
  }
  ~MuteCompilerDebugOutput() {
    if (pushed_) glPopDebugGroup();
  }
  MuteCompilerDebugOutput(const MuteCompilerDebugOutput&) = delete;
  MuteCompilerDebugOutput& operator=(const MuteCompilerDebugOutput&) = delete;

 private:
  bool pushed_ = false;
};

// One Error for every stage that failed. The id is the first failure's (so a
// single bad stage reads as before); with several, the message lists each,
// the stages that did not compile together under one heading as before:
//   program 'x': 2 stages failed:
//   shader.file_empty: 'a.vert' is empty (0 bytes)
//   shader.compile_failed: 'b.frag' does not compile:
//   b.frag:3: error: ...
Error combine_stage_failures(const std::string& who, const std::vector<Error>& failures) {
  if (failures.size() == 1) return Error{failures[0].id, who + ": " + failures[0].message};
  std::string message = who + ": " + std::to_string(failures.size()) + " stages failed:";
  for (const Error& f : failures) message += "\n" + f.id + ": " + f.message;
  return Error{failures[0].id, message};
}

struct Built {
  GlObject program;
  bool compute = false;
};

// Builds `desc` from `library` without any fallback. Records in `stamps` every
// file looked at, found or not, for hot reload. Logs nothing but the
// compile logs of stages that did compile; the caller logs the error.
Result<Built> try_build(const ProgramDesc& desc, const std::vector<std::string>& modules, const ShaderLibrary& library,
                        const Logger& log, Stamps& stamps) {
  const std::string who = display_name(desc);
  stamps.clear();
  std::map<std::string, std::optional<std::filesystem::file_time_type>> read_mtimes;
  std::vector<std::string> touched;
  std::vector<std::string> files = desc.stages;  // stages, then modules, in the order check_stages() gives
  files.insert(files.end(), modules.begin(), modules.end());
  for (const std::string& path : files) touched.push_back(path);
  // Whatever happens below, the stamps say what to watch.
  struct StampOnExit {
    Stamps& out;
    std::vector<std::string>& touched;
    std::map<std::string, std::optional<std::filesystem::file_time_type>>& read_mtimes;
    const ShaderLibrary& library;
    ~StampOnExit() {
      for (const std::string& p : touched) {
        if (std::any_of(out.begin(), out.end(), [&](const detail::ProgramState::Stamp& s) { return s.path == p; }))
          continue;
        const auto it = read_mtimes.find(p);
        out.push_back({p, it != read_mtimes.end() ? it->second : library.mtime(p)});
      }
    }
  } stamp_on_exit{stamps, touched, read_mtimes, library};

  auto stages = check_stages(desc, modules);
  if (!stages) return stages.error();

  marea::detail::SourceReader reader{.exists = [&](const std::string& p) { return library.exists(p); },
                                     .read = [&](const std::string& p) -> Result<std::string> {
                                       read_mtimes[p] = library.mtime(p);  // before the read (see read_shader_file)
                                       auto file = detail::read_shader_file(library, p);
                                       if (!file) return file.error();
                                       read_mtimes[p] = file->mtime;
                                       return std::move(file->text);
                                     }};

  // Assemble and compile every stage, so that one build reports all of them:
  // a stage file that cannot be read or assembled does not hide a compile
  // error (or a second bad file) in the next stage.
  const MuteCompilerDebugOutput mute;
  std::vector<GlObject> shaders;
  std::vector<Error> failures;  // one per failing stage, in stage order
  for (size_t i = 0; i < files.size(); ++i) {
    auto source = marea::detail::assemble_glsl(files[i], desc.defines, reader, &touched);
    if (!source) {
      failures.push_back(source.error());
      continue;
    }
    GlObject shader(glCreateShader(gl_stage((*stages)[i])), GlObjectKind::shader);
    const GLchar* text = source->text.c_str();
    const auto length = static_cast<GLint>(source->text.size());
    glShaderSource(shader.id(), 1, &text, &length);
    glCompileShader(shader.id());
    GLint status = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &status);
    const std::string mapped = marea::detail::map_info_log(shader_info_log(shader.id()), *source);
    if (status != GL_TRUE) {
      failures.push_back(Error{"shader.compile_failed", "'" + source->files[0] + "' does not compile:\n" +
                                                            (mapped.empty() ? "(no log)" : mapped)});
      continue;
    }
    if (!mapped.empty()) log.info("shader.compile_log", who + ": '" + source->files[0] + "' compiled with:\n" + mapped);
    shaders.push_back(std::move(shader));
  }
  if (!failures.empty()) return combine_stage_failures(who, failures);

  GlObject program(glCreateProgram(), GlObjectKind::program);
  for (const GlObject& s : shaders) glAttachShader(program.id(), s.id());
  glLinkProgram(program.id());
  for (const GlObject& s : shaders) glDetachShader(program.id(), s.id());
  GLint linked = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  const std::string link_log = program_info_log(program.id());
  if (linked != GL_TRUE) {
    std::string names;
    for (const std::string& f : files) names += (names.empty() ? "" : ", ") + f;
    return Error{"shader.link_failed",
                 who + " (" + names + ") does not link:\n" + (link_log.empty() ? "(no log)" : link_log)};
  }
  if (!link_log.empty()) log.info("shader.compile_log", who + ": linked with:\n" + link_log);
  return Built{std::move(program), (*stages)[0] == ShaderStage::compute};
}

bool changed(const Stamps& stamps, const ShaderLibrary& library) {
  return std::any_of(stamps.begin(), stamps.end(),
                     [&](const detail::ProgramState::Stamp& s) { return library.mtime(s.path) != s.mtime; });
}

}  // namespace

Program detail::ProgramBuilder::build(const ProgramDesc& desc, const ShaderLibrary& library,
                                      const ShaderLibrary& fallback_library, const Logger& log,
                                      const std::vector<std::string>& modules) {
  Program p;
  p.impl_ = std::make_unique<detail::ProgramState>();
  p.impl_->desc = desc;
  p.impl_->modules = modules;
  p.impl_->library = library;
  p.impl_->log = log;
  detail::ProgramState& impl = *p.impl_;
  auto built = try_build(desc, modules, library, log, impl.watched);
  if (built) {
    impl.program = std::move(built->program);
    impl.compute = built->compute;
    impl.ok = true;
    return p;
  }
  // The business rule: no code of a bad file runs; the fallback stands in.
  log.error(built.error().id, built.error().message);
  impl.last_error = built.error();
  impl.compute = wants_compute(desc);
  Stamps ignored;
  auto fallback = try_build(impl.compute ? kComputeFallback : kDrawFallback, {}, fallback_library, log, ignored);
  if (fallback) {
    impl.program = std::move(fallback->program);
    log.warning("shader.fallback_used",
                display_name(desc) + " uses the fallback " +
                    (impl.compute ? "(a compute shader that does nothing)" : "(magenta/black stripes)") +
                    " because of " + built.error().id);
  } else {
    log.error("shader.fallback_failed", display_name(desc) + ": even the embedded fallback program failed (" +
                                            fallback.error().message + "); using program 0");
  }
  return p;
}

Program Program::build(const ProgramDesc& desc, const ShaderLibrary& library, const Logger& log) {
  // The fallback comes from the embedded table only: an override dir cannot break it.
  return detail::ProgramBuilder::build(desc, library, ShaderLibrary(), log);
}

Program Program::build(const ProgramDesc& desc, const std::vector<std::string>& modules, const ShaderLibrary& library,
                       const Logger& log) {
  return detail::ProgramBuilder::build(desc, library, ShaderLibrary(), log, modules);
}

Program::Program() = default;
Program::Program(Program&&) noexcept = default;
Program& Program::operator=(Program&&) noexcept = default;
Program::~Program() = default;

bool Program::ok() const { return impl_ && impl_->ok; }
bool Program::is_compute() const { return impl_ && impl_->compute; }
const std::string& Program::name() const {
  static const std::string kEmpty;
  return impl_ ? impl_->desc.name : kEmpty;
}
const std::optional<Error>& Program::last_error() const {
  static const std::optional<Error> kNone;
  return impl_ ? impl_->last_error : kNone;
}
unsigned Program::id() const { return impl_ ? impl_->program.id() : 0u; }

void Program::use() const { glUseProgram(id()); }

bool Program::reload_if_changed() {
  if (!impl_ || !changed(impl_->watched, impl_->library)) return false;
  detail::ProgramState& impl = *impl_;
  const std::string who = display_name(impl.desc);
  auto built = try_build(impl.desc, impl.modules, impl.library, impl.log, impl.watched);
  if (!built) {
    impl.log.error(built.error().id, built.error().message);
    impl.log.error("shader.reload_failed", who + ": reload failed (" + built.error().id + "); keeping " +
                                               (impl.ok ? "the last good program" : "the fallback"));
    impl.last_error = built.error();
    return false;
  }
  // Success: switch over; the old program (good or fallback) is deleted.
  // The values the application set on the last good program carry over
  // wherever name and type still match (not from the fallback, which lacks
  // the application's uniforms).
  if (impl.ok && impl.program) detail::copy_uniform_values(impl.program.id(), built->program.id(), impl.set_names());
  impl.program = std::move(built->program);
  impl.compute = built->compute;
  impl.ok = true;
  impl.last_error.reset();
  impl.forget_uniforms();
  impl.log.info("shader.reloaded", who + " reloaded");
  return true;
}

}  // namespace marea::gl
