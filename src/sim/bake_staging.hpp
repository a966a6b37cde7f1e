// bake_staging.hpp (internal) -- how bake() makes a bake a unit (and
// simulate() a simulation: the same staging with other names, StagingLayout).
//
// Layout of an output directory DIR:
//   DIR/bake.json             written last, atomically: the manifest of a
//                             complete bake (every file, its size, CRC-32)
//   DIR/<frame files>         see marea/bake.hpp
//   DIR/.bake-partial/        exists only while a bake is unfinished:
//     params.json             the parameters of the bake being made
//     <frame files>           frames as they are made (each written atomically)
//     frame.<f:06d>.json      written after frame f's files: their sizes and
//                             CRC-32, and the frame's measured Hs and mss
//     previous.json           the bake.json of the bake being replaced, moved
//                             here when the commit starts
//
// Commit: move DIR/bake.json to previous.json; remove the previous bake's
// files (those its manifest lists) that the new bake does not replace;
// rename the staged files into DIR; write DIR/bake.json; remove the staging
// directory. A bake interrupted before the commit leaves the previous bake
// whole; one interrupted during it leaves no DIR/bake.json, so it reads as
// incomplete, and --resume finishes it.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "marea/bake.hpp"
#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea::detail {

// Is `name` a file name bake() writes ("height.c0.0001.npy", "bake.json")?
bool is_bake_file_name(const std::string& name);

struct FrameRecord {
  int frame = 0;
  double hs_m = 0;  // 4 sqrt(sum_c Var h_c) of this frame
  double mss = 0;   // sum_c mean(sx^2 + sz^2) of this frame
  std::vector<BakeFile> files;
};

// What kind of unit a staged directory holds: bake() uses the defaults;
// simulate() (marea/scenario.hpp) its own names. Strings must outlive the
// staging (string literals).
struct StagingLayout {
  const char* what = "bake";              // message prefix ("bake: ...")
  const char* noun = "bake";              // "an interrupted bake"
  const char* staging = ".bake-partial";  // staging directory inside DIR
  const char* manifest = "bake.json";     // the commit point inside DIR
  // Names the unit writes into DIR (the manifest included): what
  // --overwrite may replace only when a manifest lists it.
  bool (*is_unit_file)(const std::string& name) = is_bake_file_name;
};

class BakeStaging {
 public:
  // Prepares DIR for a bake with these parameters (params_text: the
  // canonical JSON of everything that determines the files): refuses a
  // non-empty DIR unless `overwrite`, an interrupted bake unless `resume`
  // (continue it, same parameters) or `overwrite` (discard it).
  // @errors "bake.output_dir", "bake.not_empty", "bake.resume", "output.*".
  static Result<BakeStaging> open(const std::string& dir, const std::string& params_text, bool overwrite, bool resume,
                                  const Logger& log, const StagingLayout& layout = {});

  // Frames already complete and verified (resume), in order from 0.
  const std::vector<FrameRecord>& done() const { return done_; }
  // Encodes nothing: writes `bytes` as staged file `name` and returns its entry.
  Result<BakeFile> write(const std::string& name, const std::vector<unsigned char>& bytes) const;
  // Records frame `record.frame` as complete (after its files).
  Result<void> frame_done(const FrameRecord& record);
  // Commits (see the top of this file): bake.json is `manifest` with
  // "complete": true and "manifest": the entries of `files` added.
  Result<void> commit(const std::vector<BakeFile>& files, nlohmann::ordered_json manifest) const;

  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, staging_;
  std::vector<FrameRecord> done_;
  Logger log_;
  StagingLayout layout_;
};


}  // namespace marea::detail
