// marea::gl::Program and ShaderLibrary in a headless context: the business
// rule on bad shader files (each case: not ok(), the fallback draws, the log
// names id, file, line and reason, and a good program still works after),
// uniforms, defines, includes, the embedded library and its override, hot
// reload, and compute programs.
#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "gl/embedded_shaders.hpp"
#include "gl/program_impl.hpp"
#include "gl/program_test_support.hpp"
#include "marea/gl/program.hpp"
#include "sim/glsl_preprocess.hpp"

namespace marea::test {
namespace {

namespace fs = std::filesystem;
using gl::Program;
using gl::ProgramDesc;
using gl::ShaderLibrary;

const std::string kShaders = std::string(MAREA_TEST_DATA_DIR) + "/shaders";

// A fresh, empty folder under the test output directory.
fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(MAREA_TEST_OUTPUT_DIR) / "program_gl_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_file(const fs::path& path, std::string_view bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Moves a file's mtime forward, so a reload sees a change however coarse the
// file system's clock is.
void bump_mtime(const fs::path& path, int seconds) {
  fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(seconds));
}

std::string read_text(const fs::path& path) {
  // Sized read: istreambuf_iterator trips GCC 12's -Wnull-dereference.
  std::string text(static_cast<size_t>(fs::file_size(path)), '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  return text;
}

class ProgramGLTest : public ProgramTest {
 protected:
  ShaderLibrary test_library() {
    ShaderLibrary lib(logger());
    lib.set_override_dir(kShaders);
    return lib;
  }
  Program build(std::vector<std::string> stages, std::vector<std::string> defines = {}) {
    return Program::build({.name = "test", .stages = std::move(stages), .defines = std::move(defines)}, test_library(),
                          logger());
  }

  // The business rule, measured: not ok(), the error id, the log names the
  // file (and line and reason where given), the fallback's stripes are what
  // is drawn, and a good program built afterwards still draws its colour.
  void expect_fallback(const Program& p, const std::string& id, const std::vector<std::string>& needles) {
    EXPECT_FALSE(p.ok());
    ASSERT_TRUE(p.last_error().has_value());
    EXPECT_EQ(p.last_error()->id, id) << p.last_error()->message;
    for (const std::string& needle : needles)
      EXPECT_TRUE(captured.has(id, needle)) << "no " << id << " message containing '" << needle << "':\n"
                                            << captured.dump();
    EXPECT_TRUE(captured.has("shader.fallback_used", id)) << captured.dump();
    EXPECT_NE(p.id(), 0u);
    const Rgba8Image image = draw(p);
    EXPECT_TRUE(is_fallback_stripes(image)) << describe(image);
    forget_provoked_shader_errors();

    // The application keeps running: a valid program works afterwards.
    Program good = build({"test/fullscreen.vert", "test/solid.frag"});
    ASSERT_TRUE(good.ok()) << captured.dump();
    good.set("u_color", glm::vec4(0, 0, 1, 1));
    EXPECT_TRUE(is_solid(draw(good), {0, 0, 255, 255})) << describe(draw(good));
  }
};

TEST_F(ProgramGLTest, GoodProgramDrawsItsColourThroughAnInclude) {
  Program p = build({"test/fullscreen.vert", "test/solid.frag"});
  ASSERT_TRUE(p.ok()) << captured.dump();
  EXPECT_FALSE(p.last_error().has_value());
  EXPECT_FALSE(p.is_compute());
  EXPECT_EQ(p.name(), "test");
  EXPECT_TRUE(is_solid(draw(p), {0, 255, 0, 255}));  // u_color's initializer
  p.set("u_color", glm::vec4(1, 0, 0, 1));
  EXPECT_TRUE(is_solid(draw(p), {255, 0, 0, 255}));
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
}

TEST_F(ProgramGLTest, MissingFileFallsBack) {
  Program p = build({"test/fullscreen.vert", "test/not_there.frag"});
  expect_fallback(p, "shader.file_missing", {"test/not_there.frag", "not found"});
}

TEST_F(ProgramGLTest, WrongExtensionFallsBack) {
  Program txt = build({"test/fullscreen.vert", "test/foo.txt"});
  expect_fallback(txt, "shader.bad_extension", {"test/foo.txt", ".vert, .frag, .geom or .comp"});
  Program unknown = build({"test/fullscreen.vert", "test/solid.shader"});
  expect_fallback(unknown, "shader.bad_extension", {"test/solid.shader"});
  Program include_only = build({"test/fullscreen.vert", "test/color.glsl"});
  expect_fallback(include_only, "shader.bad_extension", {"test/color.glsl", "include file"});
}

TEST_F(ProgramGLTest, EmptyAndWhitespaceOnlyFilesFallBack) {
  Program empty = build({"test/fullscreen.vert", "test/empty.frag"});
  expect_fallback(empty, "shader.file_empty", {"test/empty.frag", "0 bytes"});
  Program blank = build({"test/fullscreen.vert", "test/whitespace.frag"});
  expect_fallback(blank, "shader.file_empty", {"test/whitespace.frag", "only whitespace"});
}

TEST_F(ProgramGLTest, BinaryGarbageInvalidUtf8AndNulBytesFallBack) {
  // Written at run time: binary files do not belong in the shader folder.
  const fs::path dir = scratch_dir("binary");
  write_file(dir / "fullscreen.vert", read_text(kShaders + "/test/fullscreen.vert"));
  // A PNG signature and header, then pseudo-random bytes: an image saved as .frag.
  std::string garbage("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16);
  for (int i = 0; i < 256; ++i) garbage.push_back(static_cast<char>((i * 73 + 11) & 0xFF));
  write_file(dir / "garbage.frag", garbage);
  write_file(dir / "latin1.frag", "// caf\xE9 in Latin-1, not UTF-8\nvoid main() {}\n");
  write_file(dir / "nul.frag", std::string("void main() {}\n// trailing\0junk\n", 32));
  write_file(dir / "control.frag", "void main() {}\n\x01\x02\n");
  ShaderLibrary lib(logger());
  lib.set_override_dir(dir);

  const struct {
    const char* file;
    const char* reason;
  } cases[] = {{"garbage.frag", "not UTF-8 text: invalid byte at line 1, byte offset 0"},
               {"latin1.frag", "not UTF-8 text"},
               {"nul.frag", "NUL byte at line 2"},
               {"control.frag", "control byte 0x01 at line 2"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    Program p = Program::build({.name = "binary", .stages = {"fullscreen.vert", c.file}, .defines = {}}, lib, logger());
    expect_fallback(p, "shader.file_not_text", {c.file, c.reason});
  }
}

TEST_F(ProgramGLTest, CompileErrorIsMappedToTheIncludedFileAndLine) {
  Program p = build({"test/fullscreen.vert", "test/broken_compile.frag"});
  // The driver's own KHR_debug copy (unmapped "0:7(13): error") is muted while marea builds.
  EXPECT_FALSE(captured.has("gl.debug")) << captured.dump();
  // Mesa: "0:N(C): error: `undeclared_factor' undeclared", rewritten to the include's own line 5.
  expect_fallback(
      p, "shader.compile_failed",
      {"test/broken_compile.frag' does not compile", "test/broken_helper.glsl:5: error", "undeclared_factor"});
}

TEST_F(ProgramGLTest, BothBrokenStageFilesAreNamedInOneBuild) {
  // Two compile errors: each file, and the line each error maps to.
  Program both = build({"test/broken_compile.vert", "test/broken_compile.frag"});
  expect_fallback(
      both, "shader.compile_failed",
      {"2 stages failed", "test/broken_compile.vert' does not compile", "test/broken_compile.vert:5: error",
       "undeclared_position", "test/broken_compile.frag' does not compile", "test/broken_helper.glsl:5: error"});
  // A compile error and a file that does not assemble: both still reported.
  Program mixed = build({"test/broken_compile.vert", "test/include_missing.frag"});
  expect_fallback(mixed, "shader.compile_failed",
                  {"test/broken_compile.vert:5: error", "shader.include_missing: test/include_missing.frag:3",
                   "does_not_exist.glsl"});
  // Two files that cannot be read: the first's id, both named.
  Program unreadable = build({"test/not_there.vert", "test/empty.frag"});
  expect_fallback(unreadable, "shader.file_missing",
                  {"test/not_there.vert' not found", "shader.file_empty: 'test/empty.frag' is empty"});
}

TEST_F(ProgramGLTest, LinkErrorsFallBack) {
  Program mismatch = build({"test/link_mismatch.vert", "test/link_mismatch.frag"});
  expect_fallback(mismatch, "shader.link_failed", {"test/link_mismatch.vert", "test/link_mismatch.frag", "v_value"});
  Program no_main = build({"test/fullscreen.vert", "test/no_main.frag"});
  expect_fallback(no_main, "shader.link_failed", {"test/no_main.frag", "main"});
}

TEST_F(ProgramGLTest, MissingIncludeFallsBack) {
  Program p = build({"test/fullscreen.vert", "test/include_missing.frag"});
  expect_fallback(p, "shader.include_missing",
                  {"test/include_missing.frag:3", "does_not_exist.glsl", "test/does_not_exist.glsl"});
}

TEST_F(ProgramGLTest, IncludeCycleFallsBackNamingTheChain) {
  Program p = build({"test/fullscreen.vert", "test/cycle_a.frag"});
  expect_fallback(p, "shader.include_cycle",
                  {"test/cycle_a.frag -> test/cycle_b.glsl -> test/cycle_c.glsl -> test/cycle_b.glsl"});
}

TEST_F(ProgramGLTest, VersionDirectiveRules) {
  Program ok = build({"test/fullscreen.vert", "test/version_ok.frag"});
  ASSERT_TRUE(ok.ok()) << captured.dump();
  EXPECT_TRUE(is_solid(draw(ok), {255, 255, 0, 255}));
  Program bad = build({"test/fullscreen.vert", "test/version_bad.frag"});
  expect_fallback(bad, "shader.version_directive", {"test/version_bad.frag:3", "#version 330 core"});
}

TEST_F(ProgramGLTest, BadStageListsFallBack) {
  Program none = build({});
  expect_fallback(none, "shader.bad_stages", {"no stage files"});
  Program twice = build({"test/fullscreen.vert", "test/solid.frag", "test/define.frag"});
  expect_fallback(twice, "shader.bad_stages", {"more than one fragment stage", "test/define.frag"});
  Program no_vertex = build({"test/solid.frag"});
  expect_fallback(no_vertex, "shader.bad_stages", {"needs a vertex stage"});
  Program escape = build({"test/fullscreen.vert", "../outside.frag"});
  expect_fallback(escape, "shader.bad_path", {"../outside.frag"});
}

TEST_F(ProgramGLTest, ModulesAreLinkedBesideTheirStage) {
  // The stage declares module_colour(); the module defines it (and reads a
  // uniform the program can set).
  Program p = Program::build({.name = "test", .stages = {"test/fullscreen.vert", "test/module_main.frag"}, .defines = {}},
                             {"test/module_red.frag"}, test_library(), logger());
  ASSERT_TRUE(p.ok()) << captured.dump();
  EXPECT_TRUE(is_solid(draw(p), {0, 255, 0, 255})) << describe(draw(p));
  EXPECT_TRUE(p.has_uniform("u_color"));
  EXPECT_FALSE(p.has_uniform("u_not_there"));
  EXPECT_FALSE(captured.has("shader.unknown_uniform")) << "has_uniform() warns about nothing";
  p.set("u_color", glm::vec4(1, 0, 0, 1));
  EXPECT_TRUE(is_solid(draw(p), {255, 0, 0, 255}));
  // Without the module the stage does not link, and the log says so.
  Program alone = build({"test/fullscreen.vert", "test/module_main.frag"});
  expect_fallback(alone, "shader.link_failed", {"test/module_main.frag", "module_colour"});
  // A module must belong to a stage the program has.
  Program compute_module =
      Program::build({.name = "test", .stages = {"test/fullscreen.vert", "test/module_main.frag"}, .defines = {}},
                     {"test/fill.comp"}, test_library(), logger());
  expect_fallback(compute_module, "shader.bad_stages", {"module 'test/fill.comp'"});
  Program no_such_stage = Program::build({.name = "test", .stages = {"test/fullscreen.vert"}, .defines = {}},
                                         {"test/module_red.frag"}, test_library(), logger());
  expect_fallback(no_such_stage, "shader.bad_stages", {"module 'test/module_red.frag'"});
}

TEST_F(ProgramGLTest, DefinesArePrependedAfterVersion) {
  Program blue = build({"test/fullscreen.vert", "test/define.frag"});
  ASSERT_TRUE(blue.ok()) << captured.dump();
  EXPECT_TRUE(is_solid(draw(blue), {0, 0, 255, 255}));
  Program red = build({"test/fullscreen.vert", "test/define.frag"}, {"TEST_RED", "TEST_SCALE 2.0"});
  ASSERT_TRUE(red.ok()) << captured.dump();
  EXPECT_TRUE(is_solid(draw(red), {255, 0, 0, 255}));
  Program bad = build({"test/fullscreen.vert", "test/define.frag"}, {"1NOT_A_NAME"});
  expect_fallback(bad, "shader.bad_define", {"1NOT_A_NAME"});
}

TEST_F(ProgramGLTest, DiamondIncludeIsExpandedOnce) {
  Program p = build({"test/fullscreen.vert", "test/diamond.frag"});
  ASSERT_TRUE(p.ok()) << captured.dump();
  EXPECT_TRUE(is_solid(draw(p), {0, 255, 255, 255}));
}

TEST_F(ProgramGLTest, UniformsReadBackAndUnknownNamesWarnOnce) {
  Program p = build({"test/fullscreen.vert", "test/uniforms.frag"});
  ASSERT_TRUE(p.ok()) << captured.dump();
  const GLuint id = p.id();
  const auto loc = [&](const char* n) { return glGetUniformLocation(id, n); };

  p.set("u_int", 7);
  p.set("u_float", 2.5f);
  p.set("u_vec2", glm::vec2(1, 2));
  p.set("u_vec3", glm::vec3(3, 4, 5));
  p.set("u_vec4", glm::vec4(6, 7, 8, 9));
  p.set("u_ivec2", glm::ivec2(-3, 11));
  glm::mat3 m3(0.0f);
  glm::mat4 m4(0.0f);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m3[c][r] = static_cast<float>(10 * c + r);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m4[c][r] = static_cast<float>(100 + 10 * c + r);
  p.set("u_mat3", m3);
  p.set("u_mat4", m4);

  GLint i = 0;
  glGetUniformiv(id, loc("u_int"), &i);
  EXPECT_EQ(i, 7);
  GLfloat f[16] = {};
  glGetUniformfv(id, loc("u_float"), f);
  EXPECT_EQ(f[0], 2.5f);
  glGetUniformfv(id, loc("u_vec2"), f);
  EXPECT_EQ(glm::vec2(f[0], f[1]), glm::vec2(1, 2));
  glGetUniformfv(id, loc("u_vec3"), f);
  EXPECT_EQ(glm::vec3(f[0], f[1], f[2]), glm::vec3(3, 4, 5));
  glGetUniformfv(id, loc("u_vec4"), f);
  EXPECT_EQ(glm::vec4(f[0], f[1], f[2], f[3]), glm::vec4(6, 7, 8, 9));
  GLint iv[2] = {};
  glGetUniformiv(id, loc("u_ivec2"), iv);
  EXPECT_EQ(glm::ivec2(iv[0], iv[1]), glm::ivec2(-3, 11));
  glGetUniformfv(id, loc("u_mat3"), f);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(f[k], m3[k / 3][k % 3]) << "mat3 element " << k;  // column-major
  glGetUniformfv(id, loc("u_mat4"), f);
  for (int k = 0; k < 16; ++k) EXPECT_EQ(f[k], m4[k / 4][k % 4]) << "mat4 element " << k;

  // Unknown name: one warning across two calls, nothing set, no GL error.
  p.set("u_nope", 1.0f);
  p.set("u_nope", 2.0f);
  size_t warnings = 0;
  for (const auto& e : captured.entries) warnings += e.id == "shader.unknown_uniform" ? 1 : 0;
  EXPECT_EQ(warnings, 1u) << captured.dump();
  EXPECT_TRUE(captured.has("shader.unknown_uniform", "u_nope"));
  EXPECT_TRUE(p.ok());

  // Wrong type: a warning, the value untouched, no GL error.
  p.set("u_int", 3.0f);
  p.set("u_int", 4.0f);
  glGetUniformiv(id, loc("u_int"), &i);
  EXPECT_EQ(i, 7);
  size_t mismatches = 0;
  for (const auto& e : captured.entries) mismatches += e.id == "shader.uniform_type_mismatch" ? 1 : 0;
  EXPECT_EQ(mismatches, 1u) << captured.dump();
  EXPECT_EQ(drain_gl_errors(), "");
}

TEST_F(ProgramGLTest, SetTextureBindsTheUnitAndSetsTheSampler) {
  Program p = build({"test/fullscreen.vert", "test/textured.frag"});
  ASSERT_TRUE(p.ok()) << captured.dump();
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  gl::GlObject owned(tex, gl::GlObjectKind::texture);
  const unsigned char orange[4] = {255, 128, 0, 255};
  glTextureStorage2D(tex, 1, GL_RGBA8, 1, 1);
  glTextureSubImage2D(tex, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, orange);
  p.set_texture("u_tex", 3, GL_TEXTURE_2D, tex);
  GLint unit = -1;
  glGetUniformiv(p.id(), glGetUniformLocation(p.id(), "u_tex"), &unit);
  EXPECT_EQ(unit, 3);
  EXPECT_TRUE(is_solid(draw(p), {255, 128, 0, 255}, 1)) << describe(draw(p));

  // A cubemap target for a sampler2D is warned about, once.
  p.set_texture("u_tex", 3, GL_TEXTURE_CUBE_MAP, tex);
  p.set_texture("u_tex", 3, GL_TEXTURE_CUBE_MAP, tex);
  size_t n = 0;
  for (const auto& e : captured.entries) n += e.id == "shader.sampler_target_mismatch" ? 1 : 0;
  EXPECT_EQ(n, 1u) << captured.dump();
  glBindTextureUnit(3, 0);
}

TEST_F(ProgramGLTest, EmbeddedFallbackFilesAndOverrideDirectory) {
  // The embedded table has the fallback program, and it builds by itself.
  ShaderLibrary embedded(logger());
  EXPECT_FALSE(embedded.override_dir().has_value());
  for (const char* f : {"fallback/fallback.vert", "fallback/fallback.frag", "fallback/fallback.comp"}) {
    auto file = embedded.read(f);
    ASSERT_TRUE(file.ok()) << f;
    EXPECT_EQ(file->origin, std::string("embedded:") + f);
    EXPECT_FALSE(file->mtime.has_value());
    EXPECT_FALSE(embedded.mtime(f).has_value());
  }
  Program fallback =
      Program::build({.name = "fb", .stages = {"fallback/fallback.vert", "fallback/fallback.frag"}, .defines = {}},
                     embedded, logger());
  ASSERT_TRUE(fallback.ok()) << captured.dump();
  EXPECT_TRUE(is_fallback_stripes(draw(fallback)));

  // An override file beats the embedded one of the same path.
  const fs::path dir = scratch_dir("override");
  write_file(dir / "fallback/fallback.frag",
             "layout(location = 0) out vec4 o_color;\nvoid main() { o_color = vec4(0.0, 1.0, 1.0, 1.0); }\n");
  ShaderLibrary over(logger());
  over.set_override_dir(dir);
  ASSERT_TRUE(over.override_dir().has_value());
  auto file = over.read("fallback/fallback.frag");
  ASSERT_TRUE(file.ok());
  EXPECT_NE(file->origin.find("override"), std::string::npos) << file->origin;
  EXPECT_TRUE(file->mtime.has_value());
  EXPECT_EQ(over.read("fallback/fallback.vert")->origin, "embedded:fallback/fallback.vert");  // per file
  Program overridden = Program::build(
      {.name = "over", .stages = {"fallback/fallback.vert", "fallback/fallback.frag"}, .defines = {}}, over, logger());
  ASSERT_TRUE(overridden.ok()) << captured.dump();
  EXPECT_TRUE(is_solid(draw(overridden), {0, 255, 255, 255}));

  // A missing override directory is logged and ignored.
  ShaderLibrary missing(logger());
  missing.set_override_dir(dir / "no_such_dir");
  EXPECT_TRUE(captured.has("shader.override_dir_missing", "no_such_dir")) << captured.dump();
  EXPECT_FALSE(missing.override_dir().has_value());
  EXPECT_TRUE(missing.read("fallback/fallback.frag").ok());
  // read() logs its errors too.
  EXPECT_FALSE(missing.read("nothing/here.frag").ok());
  EXPECT_TRUE(captured.has("shader.file_missing", "nothing/here.frag"));
}

TEST_F(ProgramGLTest, HotReloadKeepsTheLastGoodProgram) {
  const fs::path dir = scratch_dir("reload");
  write_file(dir / "fullscreen.vert", read_text(kShaders + "/test/fullscreen.vert"));
  write_file(
      dir / "reload.frag",
      "#include \"reload_color.glsl\"\nlayout(location = 0) out vec4 o_color;\nvoid main() { o_color = kColor; }\n");
  write_file(dir / "reload_color.glsl", "const vec4 kColor = vec4(0.0, 1.0, 0.0, 1.0);\n");
  ShaderLibrary lib(logger());
  lib.set_override_dir(dir);
  Program p =
      Program::build({.name = "reload", .stages = {"fullscreen.vert", "reload.frag"}, .defines = {}}, lib, logger());
  ASSERT_TRUE(p.ok()) << captured.dump();
  EXPECT_TRUE(is_solid(draw(p), {0, 255, 0, 255}));
  EXPECT_FALSE(p.reload_if_changed());  // nothing changed: no rebuild
  EXPECT_FALSE(captured.has("shader.reloaded"));

  // Break the include: the reload fails, the good program keeps drawing green.
  write_file(dir / "reload_color.glsl", "const vec4 kColor = vec4(0.0, 1.0, 0.0, 1.0) +;\n");
  bump_mtime(dir / "reload_color.glsl", 2);
  EXPECT_FALSE(p.reload_if_changed());
  EXPECT_TRUE(p.ok());
  ASSERT_TRUE(p.last_error().has_value());
  EXPECT_EQ(p.last_error()->id, "shader.compile_failed");
  EXPECT_TRUE(captured.has("shader.compile_failed", "reload_color.glsl:1:")) << captured.dump();
  EXPECT_TRUE(captured.has("shader.reload_failed", "last good program")) << captured.dump();
  EXPECT_TRUE(is_solid(draw(p), {0, 255, 0, 255}));
  forget_provoked_shader_errors();
  EXPECT_FALSE(p.reload_if_changed());  // the failure is not retried until the file changes again

  // Fix it with a new colour: the reload succeeds and draws blue.
  write_file(dir / "reload_color.glsl", "const vec4 kColor = vec4(0.0, 0.0, 1.0, 1.0);\n");
  bump_mtime(dir / "reload_color.glsl", 4);
  EXPECT_TRUE(p.reload_if_changed()) << captured.dump();
  EXPECT_TRUE(p.ok());
  EXPECT_FALSE(p.last_error().has_value());
  EXPECT_TRUE(captured.has("shader.reloaded"));
  EXPECT_TRUE(is_solid(draw(p), {0, 0, 255, 255}));

  // Deleting the stage file is a change too; it fails and keeps blue.
  fs::remove(dir / "reload.frag");
  EXPECT_FALSE(p.reload_if_changed());
  EXPECT_TRUE(captured.has("shader.file_missing", "reload.frag"));
  EXPECT_TRUE(is_solid(draw(p), {0, 0, 255, 255}));
}

TEST_F(ProgramGLTest, HotReloadKeepsTheValuesTheApplicationSet) {
  const fs::path dir = scratch_dir("reload_values");
  write_file(dir / "fullscreen.vert", read_text(kShaders + "/test/fullscreen.vert"));
  const auto shader = [](const char* declarations, const char* colour) {
    return std::string(declarations) + "\nlayout(location = 0) out vec4 o_color;\nvoid main() { o_color = " + colour +
           "; }\n";
  };
  write_file(dir / "carry.frag",
             shader("uniform vec4 u_color = vec4(0, 1, 0, 1);\nuniform float u_gain = 1.0;", "u_color * u_gain"));
  ShaderLibrary lib(logger());
  lib.set_override_dir(dir);
  Program p =
      Program::build({.name = "carry", .stages = {"fullscreen.vert", "carry.frag"}, .defines = {}}, lib, logger());
  ASSERT_TRUE(p.ok()) << captured.dump();
  p.set("u_color", glm::vec4(1, 0, 0, 1));  // set once, never again
  EXPECT_TRUE(is_solid(draw(p), {255, 0, 0, 255}));

  // The artist edits u_gain's initializer (never set by the application): the
  // reload keeps u_color's value and takes the new initializer.
  write_file(dir / "carry.frag",
             shader("uniform vec4 u_color = vec4(0, 1, 0, 1);\nuniform float u_gain = 0.5;", "u_color * u_gain"));
  bump_mtime(dir / "carry.frag", 2);
  ASSERT_TRUE(p.reload_if_changed()) << captured.dump();
  EXPECT_TRUE(is_solid(draw(p), {128, 0, 0, 128}, 1)) << describe(draw(p));

  // A uniform whose type changed is not carried over: its initializer shows.
  write_file(dir / "carry.frag", shader("uniform vec3 u_color = vec3(0, 0, 1);", "vec4(u_color, 1)"));
  bump_mtime(dir / "carry.frag", 4);
  ASSERT_TRUE(p.reload_if_changed()) << captured.dump();
  EXPECT_TRUE(is_solid(draw(p), {0, 0, 255, 255})) << describe(draw(p));
  EXPECT_EQ(drain_gl_errors(), "");
}

TEST_F(ProgramGLTest, HotReloadTurnsAFallbackIntoTheFixedProgram) {
  const fs::path dir = scratch_dir("reload_missing");
  write_file(dir / "fullscreen.vert", read_text(kShaders + "/test/fullscreen.vert"));
  ShaderLibrary lib(logger());
  lib.set_override_dir(dir);
  Program p =
      Program::build({.name = "later", .stages = {"fullscreen.vert", "later.frag"}, .defines = {}}, lib, logger());
  EXPECT_FALSE(p.ok());
  EXPECT_TRUE(is_fallback_stripes(draw(p)));
  EXPECT_FALSE(p.reload_if_changed());
  // The missing file appears: the program becomes the real one.
  write_file(dir / "later.frag",
             "layout(location = 0) out vec4 o_color;\nvoid main() { o_color = vec4(1, 0, 0, 1); }\n");
  EXPECT_TRUE(p.reload_if_changed()) << captured.dump();
  EXPECT_TRUE(p.ok());
  EXPECT_TRUE(is_solid(draw(p), {255, 0, 0, 255}));
}

TEST_F(ProgramGLTest, ComputeProgramRunsAndABrokenOneIsANoOp) {
  GLuint buffer = 0;
  glCreateBuffers(1, &buffer);
  gl::GlObject owned(buffer, gl::GlObjectKind::buffer);
  const std::vector<GLint> sentinel(8, -1);
  glNamedBufferData(buffer, static_cast<GLsizeiptr>(sentinel.size() * sizeof(GLint)), sentinel.data(), GL_DYNAMIC_COPY);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer);
  const auto run = [&](const Program& p) {
    p.use();
    glDispatchCompute(2, 1, 1);  // 2 groups of 4 = 8 elements
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<GLint> out(8);
    glGetNamedBufferSubData(buffer, 0, static_cast<GLsizeiptr>(out.size() * sizeof(GLint)), out.data());
    glUseProgram(0);
    return out;
  };

  Program broken = build({"test/broken.comp"});
  EXPECT_FALSE(broken.ok());
  EXPECT_TRUE(broken.is_compute());
  EXPECT_TRUE(captured.has("shader.compile_failed", "test/broken.comp:6: error")) << captured.dump();
  EXPECT_TRUE(captured.has("shader.fallback_used", "does nothing"));
  EXPECT_EQ(run(broken), sentinel);  // no code of the broken file ran
  forget_provoked_shader_errors();

  Program fill = build({"test/fill.comp"});
  ASSERT_TRUE(fill.ok()) << captured.dump();
  EXPECT_TRUE(fill.is_compute());
  fill.set("u_value", 42);
  EXPECT_EQ(run(fill), std::vector<GLint>(8, 42));
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
}

TEST_F(ProgramGLTest, EvenABrokenFallbackDoesNotCrash) {
  const fs::path dir = scratch_dir("broken_fallback");
  write_file(dir / "fallback/fallback.frag", "this is not GLSL\n");
  ShaderLibrary broken_fallbacks(logger());
  broken_fallbacks.set_override_dir(dir);
  Program p = gl::detail::ProgramBuilder::build(
      {.name = "doomed", .stages = {"test/fullscreen.vert", "test/empty.frag"}, .defines = {}}, test_library(),
      broken_fallbacks, logger());
  EXPECT_FALSE(p.ok());
  EXPECT_EQ(p.id(), 0u);
  EXPECT_TRUE(captured.has("shader.file_empty"));
  EXPECT_TRUE(captured.has("shader.fallback_failed", "program 0")) << captured.dump();
  p.use();  // program 0: no crash, no GL error
  p.set("u_color", glm::vec4(1));
  EXPECT_EQ(drain_gl_errors(), "");
  forget_provoked_shader_errors();
}

TEST_F(ProgramGLTest, GeometryStageIsSupported) {
  Program p = build({"test/fullscreen.vert", "test/passthrough.geom", "test/solid.frag"});
  ASSERT_TRUE(p.ok()) << captured.dump();
  p.set("u_color", glm::vec4(1, 0, 1, 1) * 0.5f);
  EXPECT_TRUE(is_solid(draw(p), {128, 0, 128, 128}, 1)) << describe(draw(p));
}

TEST_F(ProgramGLTest, FallbackTakesTheShapeOfTheCallersGeometry) {
  // Attribute 0 holds the lower-left half-screen triangle; the fallback must
  // draw stripes there and leave the clear colour elsewhere.
  const float positions[] = {-1, -1, 0, 1, -1, 0, -1, 1, 0};
  GLuint vbo = 0;
  glCreateBuffers(1, &vbo);
  gl::GlObject owned(vbo, gl::GlObjectKind::buffer);
  glNamedBufferData(vbo, sizeof positions, positions, GL_STATIC_DRAW);
  glVertexArrayVertexBuffer(vao_.id(), 0, vbo, 0, 3 * sizeof(float));
  glVertexArrayAttribFormat(vao_.id(), 0, 3, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(vao_.id(), 0, 0);
  glEnableVertexArrayAttrib(vao_.id(), 0);

  Program p = build({"test/fullscreen.vert", "test/not_there.frag"});
  ASSERT_FALSE(p.ok());
  // Pixels of the half above the anti-diagonal (x + y > size) are untouched.
  const auto split = [&](const Rgba8Image& image, bool mirrored) {
    size_t stripes = 0, clear = 0, other = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const int gx = mirrored ? kSize - 1 - x : x, gy = kSize - 1 - y;  // GL coordinates, bottom-up
        if (gx + gy == kSize - 1) continue;                               // the diagonal itself
        const Rgba c = pixel(image, static_cast<size_t>(y * kSize + x));
        const bool inside = gx + gy < kSize - 1;
        const bool striped = c == Rgba{255, 0, 255, 255} || c == Rgba{0, 0, 0, 255};
        if (inside && striped)
          ++stripes;
        else if (!inside && c == Rgba{128, 128, 128, 255})
          ++clear;
        else
          ++other;
      }
    return std::array<size_t, 3>{stripes, clear, other};
  };
  auto counts = split(draw(p), false);
  EXPECT_EQ(counts[2], 0u) << describe(draw(p));
  EXPECT_GT(counts[0], 400u);
  EXPECT_GT(counts[1], 400u);
  // The caller's matrix applies: mirrored in x, the stripes move to the lower right.
  p.set("u_mvp",
        glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1)));
  counts = split(draw(p), true);
  EXPECT_EQ(counts[2], 0u) << describe(draw(p));
  EXPECT_GT(counts[0], 400u);
  glDisableVertexArrayAttrib(vao_.id(), 0);
  forget_provoked_shader_errors();
}

TEST_F(ProgramGLTest, EveryEmbeddedStageAssemblesAndTheFallbackCompiles) {
  // Each stage file of shaders/ (as embedded) assembles from the embedded
  // table alone: its includes resolve, no cycles, no #version misuse, valid
  // text. Catches a broken include in any shader before a renderer test has
  // to. Only the fallback's stages are also compiled here: other stages may
  // need the defines their owner's ProgramDesc passes (e.g. the ocean's
  // MAX_CASCADES), so their owners' tests build them as whole programs.
  ShaderLibrary embedded;
  marea::detail::SourceReader reader{.exists = [&](const std::string& p) { return embedded.exists(p); },
                                     .read = [&](const std::string& p) -> Result<std::string> {
                                       auto f = gl::detail::read_shader_file(embedded, p);
                                       if (!f) return f.error();
                                       return f->text;
                                     }};
  int assembled = 0, compiled = 0;
  for (const auto& e : gl::detail::embedded_shaders()) {
    const auto stage = gl::stage_from_path(e.path);
    if (!stage) continue;
    SCOPED_TRACE(std::string(e.path));
    auto source = marea::detail::assemble_glsl(std::string(e.path), {}, reader);
    ASSERT_TRUE(source.ok()) << source.error().message;
    ++assembled;
    if (!e.path.starts_with("fallback/")) continue;
    const GLenum kind = *stage == gl::ShaderStage::vertex     ? GL_VERTEX_SHADER
                        : *stage == gl::ShaderStage::fragment ? GL_FRAGMENT_SHADER
                                                              : GL_COMPUTE_SHADER;
    gl::GlObject shader(glCreateShader(kind), gl::GlObjectKind::shader);
    const char* text = source->text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = 0, length = 0;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader.id(), length, nullptr, log.data());
    EXPECT_EQ(ok, GL_TRUE) << marea::detail::map_info_log(log.c_str(), *source);
    ++compiled;
  }
  EXPECT_EQ(compiled, 3);  // fallback.vert, .frag, .comp
  EXPECT_GE(assembled, compiled);
}

TEST_F(ProgramGLTest, MovedFromAndDefaultProgramsAreHarmless) {
  Program empty;
  EXPECT_FALSE(empty.ok());
  EXPECT_EQ(empty.id(), 0u);
  EXPECT_FALSE(empty.reload_if_changed());
  empty.set("u_x", 1);
  Program a = build({"test/fullscreen.vert", "test/solid.frag"});
  const unsigned id = a.id();
  Program b = std::move(a);
  EXPECT_EQ(b.id(), id);
  EXPECT_TRUE(b.ok());
  EXPECT_TRUE(is_solid(draw(b), {0, 255, 0, 255}));
  EXPECT_EQ(drain_gl_errors(), "");
}

}  // namespace
}  // namespace marea::test
