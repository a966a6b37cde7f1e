// GLSL source assembly for marea::gl::Program. It needs no GL, so it lives in
// marea::sim (internal: not installed) and is unit tested
// (tests/sim/glsl_preprocess_test.cpp) and fuzzed without a context:
// #include expansion (nested, once per file, with cycle detection), the
// #version line and #defines prepended, and a line map from the assembled
// source back to each original file:line, used to rewrite driver compile
// logs ("0:12(3): error: ..." -> "lake/lake.frag:12: error: ...").
//
// What it does NOT do: no macro expansion and no #if evaluation (the GLSL
// compiler does that); an #include under `#if 0` is still expanded, so the
// file it names must exist. No file access: files come through SourceReader.
//
// Rules (docs/shaders.md says the same for shader authors):
//   - `#include "path"` resolves against the including file's folder first,
//     then against the shaders root. Paths are relative, '/'-separated, and
//     may not leave the root. Each file is included at most once per stage
//     (an implicit `#pragma once`); including a file that is still being
//     expanded is a cycle, reported with the whole chain.
//   - The library prepends `#version 450 core`. A stage file may carry its own
//     `#version 450` / `#version 450 core` as its first directive (only
//     comments and blank lines before it); it is dropped. Any other #version
//     is an error ("shader.version_directive").
//   - Defines are "NAME" or "NAME VALUE" and are prepended after #version.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "marea/result.hpp"

namespace marea::detail {

// Where the preprocessor gets files from (the ShaderLibrary in practice).
struct SourceReader {
  // True when a file exists at `path` (relative to the shaders root), even if
  // it cannot be read or is empty: include resolution picks the first
  // candidate that exists and then reports that file's own error.
  std::function<bool(const std::string& path)> exists;
  // The file's text, or the Error that says why not (missing, empty, ...).
  std::function<Result<std::string>(const std::string& path)> read;
};

// One line of assembled source comes from line `line` (1-based) of
// files[file]; file == -1 marks the lines the library generated.
struct LineOrigin {
  int file = -1;
  int line = 0;
};

struct AssembledSource {
  std::string text;                // what goes to glShaderSource
  std::vector<std::string> files;  // files[0] is the stage file; then includes in order of first use
  std::vector<LineOrigin> lines;   // lines[i] is the origin of assembled line i + 1
};

// Assembles the stage file `stage_path` with its includes and `defines`.
// Every path the preprocessor looked at (found or not) is appended to
// `touched` when given, so that hot reload can watch even a file that is
// missing now. Errors: "shader.bad_define", "shader.include_malformed",
// "shader.include_missing", "shader.include_cycle", "shader.bad_path",
// "shader.include_too_deep" (more than 32 files nested),
// "shader.version_directive", and whatever `reader.read` returns.
Result<AssembledSource> assemble_glsl(const std::string& stage_path, const std::vector<std::string>& defines,
                                      const SourceReader& reader, std::vector<std::string>* touched = nullptr);

// Normalises a shader path ("a/./b/../c.glsl" -> "a/c.glsl"); an Error
// ("shader.bad_path") for an empty or absolute path or one that leaves the
// shaders root.
Result<std::string> normalize_shader_path(std::string_view path);

// Rewrites the line references of a driver's info log through `source`'s line
// map. Understands Mesa ("0:12(3): error: x"), NVIDIA ("0(12) : error C0000: x")
// and AMD/Intel-on-Windows ("ERROR: 0:12: x"); other lines are kept as they are.
// Each rewritten line starts "<file>:<line>: ".
std::string map_info_log(std::string_view log, const AssembledSource& source);

// The original "<file>:<line>" of assembled line `line` (1-based).
std::string describe_line(const AssembledSource& source, int line);

// Checks that `bytes` is shader text: non-empty, not only whitespace, valid
// UTF-8, no NUL or other control bytes besides tab, CR, LF, VT and FF.
// `name` is used in the message. Errors: "shader.file_empty",
// "shader.file_not_text". A UTF-8 byte order mark is accepted.
Result<void> validate_shader_text(std::string_view bytes, std::string_view name);

}  // namespace marea::detail
