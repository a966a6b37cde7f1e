// libFuzzer target: the GLSL preprocessor (marea::detail::assemble_glsl)
// and the info-log mapper over arbitrary shader trees.
//
// Input: up to six files separated by NUL bytes, named in order
//   main.frag, a.glsl, lib/b.glsl, lib/c.glsl, ../up.glsl (never reachable), d/e.glsl
// and read through the same text check the ShaderLibrary applies
// (validate_shader_text). The last chunk is also fed to map_info_log() as a
// driver log against the assembled source, and each chunk's first line to
// normalize_shader_path(). Errors are fine; crashes, hangs, UB, leaks and
// an inconsistent line map are not.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "sim/glsl_preprocess.hpp"

using marea::detail::AssembledSource;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const kNames[] = {"main.frag", "a.glsl", "lib/b.glsl", "lib/c.glsl", "../up.glsl", "d/e.glsl"};
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::map<std::string, std::string> files;
  std::vector<std::string> chunks;
  size_t pos = 0;
  while (chunks.size() < 6) {
    const size_t end = input.find('\0', pos);
    chunks.push_back(input.substr(pos, end == std::string::npos ? std::string::npos : end - pos));
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  for (size_t i = 0; i < chunks.size(); ++i) files[kNames[i]] = chunks[i];

  marea::detail::SourceReader reader{.exists = [&](const std::string& p) { return files.count(p) != 0; },
                                     .read = [&](const std::string& p) -> marea::Result<std::string> {
                                       const auto it = files.find(p);
                                       if (it == files.end()) return marea::Error{"shader.file_missing", p};
                                       if (auto ok = marea::detail::validate_shader_text(it->second, p); !ok)
                                         return ok.error();
                                       return it->second;
                                     }};
  std::vector<std::string> touched;
  auto source = marea::detail::assemble_glsl("main.frag", {"FUZZ", "FUZZ_VALUE 2"}, reader, &touched);
  AssembledSource empty;
  if (source) {
    // The line map covers every assembled line and points into files[].
    size_t newlines = 0;
    for (char c : source->text) newlines += c == '\n';
    if (newlines != source->lines.size()) std::abort();
    for (const auto& o : source->lines)
      if (o.file >= static_cast<int>(source->files.size()) || o.line < 1) std::abort();
  } else if (source.error().id.empty()) {
    std::abort();
  }
  (void)marea::detail::map_info_log(chunks.back(), source ? *source : empty);
  for (const std::string& c : chunks) (void)marea::detail::normalize_shader_path(c.substr(0, c.find('\n')));
  return 0;
}
