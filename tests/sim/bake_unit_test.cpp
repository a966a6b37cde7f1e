// A bake is a unit: bake.json lists every file with its size and CRC-32 and
// is written last; a non-empty directory is refused unless overwrite, which
// removes the previous bake's files and nothing else; an interrupted
// re-bake leaves the previous bake whole and resumes to files
// byte-identical to an uninterrupted run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "marea/bake.hpp"

namespace {

namespace fs = std::filesystem;

std::string fresh(const std::string& name) {
  const fs::path p = fs::path(MAREA_TEST_OUTPUT_DIR) / name;
  fs::remove_all(p);
  return p.string();
}

std::string slurp(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Every regular file under `dir` (relative name -> bytes), staging included.
std::map<std::string, std::string> tree(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

marea::BakeDesc desc(const std::string& dir, unsigned long long seed = 3, int frames = 5) {
  return marea::BakeDesc{
      .ocean = {.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 100},
                .resolution = 32,
                .cascade_count = 2,
                .patch_sizes_m = {150.0, 30.0},
                .seed = seed},
      .frames = frames,
      .dt_s = 0.25,
      .start_s = 2.0,
      .out_dir = dir};
}

// Stops after `n` frames, as a kill or a full disk would.
marea::BakeDesc cancelled_after(marea::BakeDesc d, int n) {
  d.progress = [n](int done, int) { return done < n; };
  return d;
}

TEST(BakeUnit, ManifestListsEveryFileAndVerifyCatchesADamagedOne) {
  const std::string dir = fresh("bake_unit_manifest");
  auto r = marea::bake(desc(dir));
  ASSERT_TRUE(r.ok()) << r.error().message;
  auto files = marea::verify_bake(dir);
  ASSERT_TRUE(files.ok()) << files.error().message;
  EXPECT_EQ(files->size(), 5u * 2u * 8u);
  EXPECT_EQ(files->size() + 1, r->files.size());
  EXPECT_FALSE(fs::exists(fs::path(dir) / ".bake-partial")) << "staging must be gone after the commit";
  EXPECT_EQ(tree(dir).size(), files->size() + 1) << "nothing but the listed files and bake.json";
  // One flipped byte, a truncation, a missing file: each is caught by name.
  const fs::path victim = fs::path(dir) / "slope.c1.0003.npy";
  std::string bytes = slurp(victim);
  bytes[bytes.size() / 2] ^= 0x01;
  std::ofstream(victim, std::ios::binary) << bytes;
  auto bad = marea::verify_bake(dir);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().id, "bake.incomplete");
  EXPECT_NE(bad.error().message.find("slope.c1.0003.npy"), std::string::npos) << bad.error().message;
  fs::remove(victim);
  EXPECT_FALSE(marea::verify_bake(dir).ok());
  EXPECT_FALSE(marea::verify_bake(fresh("bake_unit_nothing")).ok());
}

TEST(BakeUnit, NonEmptyDirectoryIsRefusedAndLeftAlone) {
  const std::string dir = fresh("bake_unit_nonempty");
  fs::create_directories(dir);
  std::ofstream(fs::path(dir) / "notes.txt") << "mine";
  auto r = marea::bake(desc(dir));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "bake.not_empty");
  EXPECT_NE(r.error().message.find("notes.txt"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("--overwrite"), std::string::npos) << r.error().message;
  EXPECT_EQ(tree(dir), (std::map<std::string, std::string>{{"notes.txt", "mine"}}));
  // Nothing to resume there either.
  auto d = desc(dir);
  d.resume = true;
  r = marea::bake(d);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "bake.resume");
}

TEST(BakeUnit, OverwriteRemovesThePreviousBakesFilesAndNothingElse) {
  const std::string dir = fresh("bake_unit_overwrite");
  ASSERT_TRUE(marea::bake(desc(dir, 3, 5)).ok());
  std::ofstream(fs::path(dir) / "notes.txt") << "mine";
  auto d = desc(dir, 4, 2);  // fewer frames: frames 2..4 of the old bake must go
  d.overwrite = true;
  auto r = marea::bake(d);
  ASSERT_TRUE(r.ok()) << r.error().message;
  auto files = marea::verify_bake(dir);
  ASSERT_TRUE(files.ok()) << files.error().message;
  EXPECT_EQ(files->size(), 2u * 2u * 8u);
  const auto t = tree(dir);
  EXPECT_EQ(t.size(), files->size() + 2) << "the new bake, its bake.json and the user's file";
  EXPECT_EQ(t.at("notes.txt"), "mine");
  EXPECT_FALSE(fs::exists(fs::path(dir) / "height.c0.0004.exr"));
  // A file named like a bake's that no manifest lists is never replaced.
  std::ofstream(fs::path(dir) / "height.c0.0009.npy") << "not from a bake";
  d = desc(dir, 5, 10);
  d.overwrite = true;
  r = marea::bake(d);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "bake.not_empty");
  EXPECT_NE(r.error().message.find("height.c0.0009.npy"), std::string::npos) << r.error().message;
  EXPECT_TRUE(marea::verify_bake(dir).ok()) << "the refused bake must leave the previous one whole";
}

TEST(BakeUnit, InterruptedRebakeKeepsThePreviousBakeAndResumesByteIdentical) {
  // The reference: the same bake, never interrupted.
  const std::string ref = fresh("bake_unit_reference");
  ASSERT_TRUE(marea::bake(desc(ref, 3, 5)).ok());
  // A previous bake of another sea, then a re-bake stopped after 2 frames.
  const std::string dir = fresh("bake_unit_resume");
  ASSERT_TRUE(marea::bake(desc(dir, 9, 4)).ok());
  const auto previous = tree(dir);
  auto d = cancelled_after(desc(dir, 3, 5), 2);
  d.overwrite = true;
  auto r = marea::bake(d);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "bake.cancelled");
  // The previous bake is whole and still reads as complete.
  ASSERT_TRUE(marea::verify_bake(dir).ok());
  for (const auto& [name, bytes] : previous) EXPECT_EQ(tree(dir).at(name), bytes) << name;
  // Without a flag the interrupted bake is not silently mixed or discarded.
  r = marea::bake(desc(dir, 3, 5));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "bake.not_empty");
  EXPECT_NE(r.error().message.find("--resume"), std::string::npos) << r.error().message;
  // Resuming with other parameters is refused.
  d = desc(dir, 4, 5);
  d.resume = true;
  r = marea::bake(d);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "bake.resume");
  // Stopped once more, then resumed to the end.
  d = cancelled_after(desc(dir, 3, 5), 3);
  d.resume = true;
  ASSERT_FALSE(marea::bake(d).ok());
  d = desc(dir, 3, 5);
  d.resume = true;
  r = marea::bake(d);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->frames_resumed, 3);
  EXPECT_EQ(r->frames_written, 2);
  // Byte for byte the uninterrupted bake, bake.json included.
  EXPECT_EQ(tree(dir), tree(ref));
  ASSERT_TRUE(marea::verify_bake(dir).ok());
}

TEST(BakeUnit, TimesOutsideThePrecisionRangeAreRejectedBeforeWriting) {
  const std::string dir = fresh("bake_unit_time");
  for (double start : {1e308, 1e16, -2e7, 1e7 - 0.5}) {
    auto d = desc(dir);
    d.start_s = start;  // 1e7 - 0.5 s + 4 frames of 0.25 s crosses 1e7
    auto r = marea::bake(d);
    ASSERT_FALSE(r.ok()) << start;
    EXPECT_EQ(r.error().id, "bake.bad_parameter");
    EXPECT_NE(r.error().message.find("1e7"), std::string::npos) << r.error().message;
  }
  auto d = desc(dir);
  d.dt_s = 1e-9;
  EXPECT_FALSE(marea::bake(d).ok());
  EXPECT_FALSE(fs::exists(dir));
  d = desc(dir);
  d.start_s = 9.9e6;  // inside the range: fine, and frames differ
  ASSERT_TRUE(marea::bake(d).ok());
  EXPECT_NE(slurp(fs::path(dir) / "height.c0.0000.npy"), slurp(fs::path(dir) / "height.c0.0001.npy"));
}

}  // namespace
