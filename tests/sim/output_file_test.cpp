// marea::write_file_atomic and check_output_path: the target is replaced
// whole or left as it was, failures name the path and the OS's reason, no
// temporary is left behind, symlinks/directories/devices are refused, and a
// full file system (a real 64 KiB tmpfs where this process may mount one)
// leaves the previous file intact. Killing a writer mid-write and a write
// that fails at byte N are tested end to end in tests/app/output_cli.cmake.
#include <gtest/gtest.h>

#ifndef _WIN32
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "marea/output_file.hpp"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::path(MAREA_TEST_OUTPUT_DIR) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

// Both entry points refuse `path`: check_output_path with `id`, and
// write_file_atomic with the same id, or "output.write_failed" where the
// failure comes from the OS at write time; both messages say `why`.
void expect_refused_by_both(const std::string& path, const char* id, const char* why, const marea::Logger& log) {
  for (bool check : {true, false}) {
    const marea::Result<void> r = check ? marea::check_output_path(path, {}, log)
                                        : marea::write_file_atomic(path, std::string_view("x"), {}, log);
    ASSERT_FALSE(r.ok()) << path;
    const std::string want = !check && std::string(id) == "output.not_writable" ? "output.write_failed" : id;
    EXPECT_EQ(r.error().id, want) << r.error().message;
    EXPECT_NE(r.error().message.find(why), std::string::npos) << r.error().message;
  }
}

TEST(OutputFile, ReplacesTheTargetWholeAndLeavesNoTemporary) {
  const fs::path dir = fresh_dir("output_replace");
  const fs::path target = dir / "a.txt";
  ASSERT_TRUE(marea::write_file_atomic(target.string(), std::string_view("first version")).ok());
  EXPECT_EQ(slurp(target), "first version");
#ifndef _WIN32
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
#endif
  ASSERT_TRUE(marea::write_file_atomic(target.string(), std::string_view("second")).ok());
  EXPECT_EQ(slurp(target), "second");
#ifndef _WIN32
  // The permission bits of the file it replaced are kept.
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
#endif
  EXPECT_EQ(entries(dir), std::vector<std::string>{"a.txt"});
  // An empty file is a valid output too.
  ASSERT_TRUE(marea::write_file_atomic(target.string(), std::string_view()).ok());
  EXPECT_EQ(fs::file_size(target), 0u);
}

TEST(OutputFile, MakesMissingParentDirectories) {
  const fs::path dir = fresh_dir("output_parents");
  const fs::path target = dir / "x" / "y" / "z.bin";
  ASSERT_TRUE(marea::check_output_path(target.string()).ok());
  EXPECT_TRUE(fs::is_directory(dir / "x" / "y"));
  EXPECT_TRUE(entries(dir / "x" / "y").empty()) << "the probe must be removed";
  ASSERT_TRUE(marea::write_file_atomic(target.string(), std::string_view("z")).ok());
  EXPECT_EQ(slurp(target), "z");
}

TEST(OutputFile, RefusesWhatItMustNotReplaceNamingThePath) {
  const fs::path dir = fresh_dir("output_refuse");
  std::vector<std::string> ids;
  const marea::Logger log{[&](const marea::LogMessage& m) { ids.emplace_back(m.id); }};
  auto expect_refused = [&](const std::string& path, const char* id, const char* why) {
    expect_refused_by_both(path, id, why, log);
  };
  expect_refused("", "output.bad_path", "no output path");
  expect_refused("-", "output.bad_path", "standard output");
  expect_refused(dir.string(), "output.bad_path", "is a directory");
  // A parent that is a file.
  std::ofstream(dir / "file") << "keep";
  expect_refused((dir / "file" / "x.png").string(), "output.bad_path", "is not a directory");
  EXPECT_EQ(slurp(dir / "file"), "keep");
  EXPECT_EQ(ids.size(), 8u) << "every refusal is also logged";
}

#ifndef _WIN32
TEST(OutputFile, RefusesDevicesAndUnwritablePlaces) {
  std::vector<std::string> ids;
  const marea::Logger log{[&](const marea::LogMessage& m) { ids.emplace_back(m.id); }};
  auto expect_refused = [&](const std::string& path, const char* id, const char* why) {
    expect_refused_by_both(path, id, why, log);
  };
  expect_refused("/dev/null", "output.bad_path", "not a regular file");
  expect_refused("/dev/full", "output.bad_path", "not a regular file");
  // A directory where nothing can be created (procfs), whoever we are.
  expect_refused("/proc/version", "output.not_writable", "/proc/version");
  expect_refused("/proc/marea-test.png", "output.not_writable", "/proc/marea-test.png");
  EXPECT_EQ(ids.size(), 8u) << "every refusal is also logged";
  // /dev/null and /dev/full are untouched devices.
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputFile, NeverWritesThroughASymlinkUnlessAsked) {
  const fs::path dir = fresh_dir("output_symlink");
  std::ofstream(dir / "real.txt") << "precious";
  fs::create_symlink("real.txt", dir / "link.txt");
  const auto r = marea::write_file_atomic((dir / "link.txt").string(), std::string_view("new"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "output.bad_path");
  EXPECT_NE(r.error().message.find("symbolic link"), std::string::npos) << r.error().message;
  EXPECT_EQ(slurp(dir / "real.txt"), "precious");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
  // Asked to follow: the file the link names is replaced, the link stays.
  ASSERT_TRUE(marea::write_file_atomic((dir / "link.txt").string(), std::string_view("new"), {.follow_symlinks = true})
                  .ok());
  EXPECT_EQ(slurp(dir / "real.txt"), "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.txt"));
}

TEST(OutputFile, ReadOnlyDirectoryIsRefusedBeforeAnyWork) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into a mode 0555 directory; the procfs and tmpfs cases cover it";
  const fs::path dir = fresh_dir("output_readonly");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  const auto r = marea::check_output_path((dir / "x.png").string());
  fs::permissions(dir, fs::perms::owner_all);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "output.not_writable");
  EXPECT_NE(r.error().message.find("Permission denied"), std::string::npos) << r.error().message;
}

// A real full file system: a 64 KiB tmpfs. Needs the right to mount
// (root in CI); elsewhere the LD_PRELOAD fault test in output_cli covers it.
TEST(OutputFile, FullFileSystemLeavesTheOldFileIntact) {
  const fs::path dir = fresh_dir("output_full_fs");
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << ")";
  const fs::path target = dir / "image.png";
  const std::string old(20000, 'o');
  ASSERT_TRUE(marea::write_file_atomic(target.string(), std::string_view(old)).ok());
  const std::string big(200000, 'n');  // more than the file system holds
  const auto r = marea::write_file_atomic(target.string(), std::string_view(big));
  const std::string after = slurp(target);
  const std::vector<std::string> names = entries(dir);
  ::umount(dir.c_str());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "output.write_failed");
  EXPECT_NE(r.error().message.find("No space left on device"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("image.png"), std::string::npos) << r.error().message;
  EXPECT_EQ(after, old) << "the previous file must survive a failed write whole";
  EXPECT_EQ(names, std::vector<std::string>{"image.png"}) << "the temporary must be removed";
}

#endif  // !_WIN32: devices, procfs, symlinks, permissions and mounts are POSIX's

TEST(OutputFile, Crc32MatchesTheStandardCheckValue) {
  // The CRC-32/ISO-HDLC check value of "123456789" (Koopman's catalogue,
  // and zlib's crc32()) is 0xCBF43926.
  const std::string s = "123456789";
  EXPECT_EQ(marea::crc32({reinterpret_cast<const unsigned char*>(s.data()), s.size()}), 0xCBF43926u);
  EXPECT_EQ(marea::crc32({}), 0u);
  // Incremental use gives the same value as one call.
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  EXPECT_EQ(marea::crc32({p + 4, 5}, marea::crc32({p, 4})), 0xCBF43926u);
}

}  // namespace
