// Reading an override shader file without a GL context
// (src/sim/shader_file.hpp): nothing there falls through to the embedded
// table; a directory, a file over the size limit, a binary head and a
// late NUL are refused with their ids, naming the shader path and the disk
// path; a good file comes back whole with the mtime it had before the read;
// the override directory resolves to an absolute, normal path or to none.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/shader_file.hpp"

namespace marea::test {
namespace {

namespace fs = std::filesystem;
using detail::read_shader_file_from_disk;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(MAREA_TEST_OUTPUT_DIR) / "shader_file_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void expect_refused(const fs::path& disk, const std::string& rel, const std::string& id, const std::string& needle) {
  const auto r = read_shader_file_from_disk(disk, rel);
  ASSERT_TRUE(r.has_value()) << disk << " exists: it must not fall through to the embedded table";
  ASSERT_FALSE(*r) << disk << " was accepted";
  EXPECT_EQ(r->error().id, id) << r->error().message;
  EXPECT_NE(r->error().message.find("'" + rel + "'"), std::string::npos) << r->error().message;
  EXPECT_NE(r->error().message.find(disk.string()), std::string::npos) << r->error().message;
  EXPECT_NE(r->error().message.find(needle), std::string::npos) << "no '" << needle << "' in " << r->error().message;
}

TEST(ShaderFile, NothingThereFallsThrough) {
  const fs::path dir = fresh_dir("missing");
  EXPECT_FALSE(read_shader_file_from_disk(dir / "lake" / "lake.frag", "lake/lake.frag").has_value());
}

TEST(ShaderFile, AGoodFileReadsWholeWithItsMtime) {
  const fs::path dir = fresh_dir("good");
  std::string text;
  while (text.size() < 3 * detail::kShaderProbeBytes) text += "// an ordinary line of a shader\n";
  text += "void main() {}\n";
  std::ofstream(dir / "a.frag", std::ios::binary) << text;
  const auto r = read_shader_file_from_disk(dir / "a.frag", "a.frag");
  ASSERT_TRUE(r.has_value());
  ASSERT_TRUE(*r) << r->error().message;
  EXPECT_EQ((*r)->text, text);
  ASSERT_TRUE((*r)->mtime.has_value());
  EXPECT_EQ(*(*r)->mtime, fs::last_write_time(dir / "a.frag"));
}

TEST(ShaderFile, ADirectoryIsUnreadable) {
  const fs::path dir = fresh_dir("directory");
  fs::create_directories(dir / "b.frag");
  expect_refused(dir / "b.frag", "b.frag", "shader.file_unreadable", "is not a regular file");
}

TEST(ShaderFile, AFileOverTheLimitIsRefusedFromItsSize) {
  const fs::path dir = fresh_dir("too_large");
  std::ofstream(dir / "c.frag", std::ios::binary) << "void main() {}\n";
  const std::uintmax_t size = detail::kMaxShaderBytes + 1;
  fs::resize_file(dir / "c.frag", size);
  expect_refused(dir / "c.frag", "c.frag", "shader.file_too_large", "is " + std::to_string(size) + " bytes");
  // At the limit it is read (and then refused as text for its zeros, not for its size).
  fs::resize_file(dir / "c.frag", detail::kMaxShaderBytes);
  expect_refused(dir / "c.frag", "c.frag", "shader.file_not_text", "NUL byte");
}

TEST(ShaderFile, ABinaryHeadIsRefusedFromTheProbe) {
  // A PNG signature (its "\r\n" ends a first "line"), then 64 KiB of zeros.
  const fs::path dir = fresh_dir("binary");
  std::ofstream(dir / "d.frag", std::ios::binary) << std::string("\x89PNG\r\n\x1a\n", 8);
  fs::resize_file(dir / "d.frag", 64u << 10);
  expect_refused(dir / "d.frag", "d.frag", "shader.file_not_text",
                 "found in its first " + std::to_string(detail::kShaderProbeBytes) + " bytes");
}

TEST(ShaderFile, ALateNulIsFoundByTheWholeCheck) {
  const fs::path dir = fresh_dir("late_nul");
  std::string text;
  while (text.size() < 2 * detail::kShaderProbeBytes) text += "// an ordinary line of a shader\n";
  text += std::string("void main() {}\0\n", 16);
  std::ofstream(dir / "e.frag", std::ios::binary) << text;
  const auto r = read_shader_file_from_disk(dir / "e.frag", "e.frag");
  ASSERT_TRUE(r.has_value());
  ASSERT_FALSE(*r);
  EXPECT_EQ(r->error().id, "shader.file_not_text");
  EXPECT_EQ(r->error().message.find("found in its first"), std::string::npos) << "the probe passed: "
                                                                               << r->error().message;
}

TEST(ShaderFile, TheOverrideDirectoryResolvesAbsoluteAndNormal) {
  const fs::path dir = fresh_dir("resolve");
  fs::create_directories(dir / "sub");
  const auto r = detail::resolve_override_dir(dir / "sub" / ".." / "." / "sub");
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->is_absolute());
  EXPECT_EQ(*r, (fs::absolute(dir) / "sub").lexically_normal());
  EXPECT_TRUE(fs::equivalent(*r, dir / "sub"));
  EXPECT_FALSE(detail::resolve_override_dir(dir / "not_there").has_value());
  std::ofstream(dir / "file.txt") << "x";
  EXPECT_FALSE(detail::resolve_override_dir(dir / "file.txt").has_value()) << "a file is not a directory";
}

}  // namespace
}  // namespace marea::test
