// ShaderLibrary reading override files too large or not text: a sparse
// multi-GiB .frag is refused from its size, a 3 MiB image saved as .frag
// from its first bytes; both name the file and the reason and read under
// 1 MiB. Plain TESTs: GL-free, here because they go through
// marea::gl::ShaderLibrary; the reading itself (src/sim/shader_file.cpp) is
// tested without marea::gl in tests/sim/shader_file_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "marea/gl/program.hpp"
#include "support/read_accounting.hpp"

namespace marea::test {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kReadBudget = uint64_t{1} << 20;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(MAREA_TEST_OUTPUT_DIR) / "shader_file_gl_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// `dir/name` starting with `head`, `size` bytes long, sparse beyond it.
void sparse_file(const fs::path& path, const std::string& head, uint64_t size) {
  std::ofstream(path, std::ios::binary) << head;
  fs::resize_file(path, size);
}

void expect_cheap_refusal(const fs::path& dir, const std::string& file, const std::string& id,
                          const std::vector<std::string>& needles) {
  gl::ShaderLibrary library;
  library.set_override_dir(dir);
  Result<gl::ShaderLibrary::File> r = Error{"", ""};
  const ReadCost cost = measure_reads([&] { r = library.read(file); });
  ASSERT_FALSE(r) << file << " was read";
  EXPECT_EQ(r.error().id, id) << r.error().message;
  EXPECT_NE(r.error().message.find((dir / file).string()), std::string::npos) << r.error().message;
  for (const std::string& n : needles)
    EXPECT_NE(r.error().message.find(n), std::string::npos) << "no '" << n << "' in " << r.error().message;
  if (cost.bytes_read) {
    EXPECT_LT(*cost.bytes_read, kReadBudget);
  }
  EXPECT_LT(cost.peak_rss_growth, uint64_t{64} << 20);
  fs::remove(dir / file);
}

TEST(ShaderFileTest, MultiGiBSourceIsRefusedFromItsSize) {
  const fs::path dir = fresh_dir("huge");
  sparse_file(dir / "huge.frag", "void main() {}\n", uint64_t{3} << 30);
  expect_cheap_refusal(dir, "huge.frag", "shader.file_too_large",
                       {"is 3221225472 bytes; shader sources are limited to 4194304 bytes"});
}

TEST(ShaderFileTest, BinaryFileUnderTheLimitIsRefusedFromItsFirstBytes) {
  // A PNG signature (its "\r\n" ends a first "line"), then 3 MiB of zeros.
  const fs::path dir = fresh_dir("binary");
  sparse_file(dir / "image.frag", std::string("\x89PNG\r\n\x1a\n", 8), uint64_t{3} << 20);
  expect_cheap_refusal(dir, "image.frag", "shader.file_not_text",
                       {"not UTF-8 text: invalid byte at line 1, byte offset 0", "found in its first 4096 bytes"});
}

TEST(ShaderFileTest, TextPastTheProbeIsStillCheckedWhole) {
  // Good lines for 8 KiB, then a NUL: the probe passes, the full check finds it.
  const fs::path dir = fresh_dir("late_nul");
  std::string text;
  while (text.size() < 8192) text += "// a comment line of ordinary text\n";
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  text += std::string("void main() {}\0\n", 16);
  std::ofstream(dir / "late.frag", std::ios::binary) << text;
  gl::ShaderLibrary library;
  library.set_override_dir(dir);
  auto r = library.read("late.frag");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().id, "shader.file_not_text");
  EXPECT_NE(r.error().message.find("NUL byte at line " + std::to_string(lines + 1)), std::string::npos)
      << r.error().message;
  // And a good file of the same size reads whole.
  std::ofstream(dir / "good.frag", std::ios::binary) << text.substr(0, text.size() - 16) << "void main() {}\n";
  auto good = library.read("good.frag");
  ASSERT_TRUE(good) << good.error().message;
  EXPECT_EQ(good->text.size(), text.size() - 1);
}

}  // namespace
}  // namespace marea::test
