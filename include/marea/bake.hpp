// marea/bake.hpp -- baking the ocean's fields to files for offline use:
// OpenEXR (float, multi-channel, for DCC tools) and NumPy .npy (float32, for
// analysis), with a JSON sidecar of the parameters and the sea state.
//
// What it does NOT do: no reading back (use tinyexr / numpy), no half
// floats, no compression choice (EXR: ZIP; NPY: raw), no video.
//
// Files written by bake() into BakeDesc::out_dir, for cascade c and frame f
// (four digits):
//   height.c<c>.<f>.exr         channel Y: h (m)
//   displacement.c<c>.<f>.exr   channels R, G, B = (lambda Dx, h, lambda Dz) (m):
//                               the vector displacement of the rest grid
//   slope.c<c>.<f>.exr          channels R, G = (dh/dx0, dh/dz0)
//   jacobian.c<c>.<f>.exr       channel Y: J (< 0 where the surface folds)
//   the same names with .npy: arrays of shape (n, n), (n, n, 3), (n, n, 2),
//   (n, n), float32 little-endian, C order, element [j][i] = texel (i, j)
//   bake.json                   parameters, bands, sea state, measured Hs, and
//                               "manifest": every file with its size and CRC-32;
//                               written last: a bake is complete when bake.json
//                               exists and its files match it (verify_bake)
//
// A bake is a unit: frames are made in DIR/.bake-partial/ and moved into
// DIR only when all are done, so an interrupted bake (killed, full disk,
// cancelled) leaves the previous bake in DIR whole, and can be continued
// with `resume` to files byte-identical to an uninterrupted run. A
// non-empty DIR is refused unless `overwrite`, which removes the previous
// bake's files (those its manifest lists) and nothing else. Every file is
// written by marea::write_file_atomic (marea/output_file.hpp).
//
// Usage:
//   marea::BakeDesc bake{.ocean = {.resolution = 512, .cascade_count = 1,
//                                  .patch_sizes_m = {500}},
//                        .frames = 60, .dt_s = 0.1, .out_dir = "out/"};
//   auto summary = marea::bake(bake, log);   // Result<BakeSummary>
//
// Thread safety: the functions here touch only the files they are given.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "marea/log.hpp"
#include "marea/ocean.hpp"
#include "marea/result.hpp"
#include "marea/spectrum.hpp"

namespace marea {

// The precision range of bake times: |t| <= kMaxBakeTime_s. Beyond it a
// double cannot step a frame time finely enough (at 1e16 s its spacing is
// 2 s, so every frame of dt = 0.1 s would be the same).
inline constexpr double kMaxBakeTime_s = 1e7;

// Writes a float32 array as NPY format 1.0 (little-endian '<f4', C order).
// `shape` has 1..4 dimensions whose product is the number of floats.
// Atomic (marea/output_file.hpp).
// @errors "bake.bad_shape", "output.bad_path", "output.write_failed" (naming the path and the OS's reason).
Result<void> write_npy(const std::string& path, const float* data, std::span<const size_t> shape,
                       const Logger& log = {});

// One named channel of width*height floats, row-major.
struct ExrChannel {
  std::string name;
  const float* data = nullptr;
};
// Writes a scanline OpenEXR image of 32-bit float channels (ZIP compressed),
// channels stored in the alphabetical order the format expects. Atomic.
// @errors "bake.bad_shape", "bake.write_failed" (cannot encode), "output.*".
Result<void> write_exr(const std::string& path, int width, int height, std::span<const ExrChannel> channels,
                       const Logger& log = {});

struct BakeDesc {
  OceanDesc ocean = {};      // the sea; one cascade per patch size
  int frames = 60;           // 1..100000
  double dt_s = 0.1;         // time between frames, [1e-6, 1e6] s
  double start_s = 0.0;      // time of frame 0; every frame within |t| <= kMaxBakeTime_s
  std::string out_dir = {};  // created if missing; must be writable; empty unless overwrite/resume
  bool write_exr = true;
  bool write_npy = true;
  bool overwrite = false;    // replace the bake in out_dir (only the files its manifest lists)
  bool resume = false;       // continue the interrupted bake in out_dir (same parameters)
  // Called after each frame with (frames done, frames in all); returning
  // false stops the bake as if interrupted ("bake.cancelled"): resumable.
  std::function<bool(int, int)> progress = {};
};

// One file of a bake's manifest.
struct BakeFile {
  std::string name;     // file name inside the output directory
  uint64_t bytes = 0;
  uint32_t crc32 = 0;   // marea::crc32 of its bytes
};

struct BakeSummary {
  int frames_written = 0;          // frames made by this call
  int frames_resumed = 0;          // frames an interrupted bake had made already
  std::vector<std::string> files;  // every file of the bake, bake.json last
  SeaState sea_state;              // marea::sea_state over the resolved band
  double hs_measured_m = 0;        // 4 sqrt(sum_c Var(h_c)), mean over frames
  double mss_measured = 0;         // sum_c mean(sx^2 + sz^2), mean over frames
};

// Bakes `frames` frames. Validates everything before writing anything.
// @errors "ocean.bad_parameter", "spectrum.bad_parameter", "spectrum.depth_limited",
//         "bake.bad_parameter", "bake.output_dir" (cannot create or write the
//         directory), "bake.not_empty" (a non-empty directory without overwrite,
//         or an interrupted bake without resume/overwrite), "bake.resume"
//         (nothing to resume, or other parameters), "bake.cancelled",
//         "bake.write_failed", "output.*".
Result<BakeSummary> bake(const BakeDesc& desc, const Logger& log = {});

// Checks that `dir` holds a complete bake: its bake.json parses and every
// file it lists exists with the listed size and CRC-32 (reads every file).
// @errors "bake.incomplete" (naming the first missing or differing file).
Result<std::vector<BakeFile>> verify_bake(const std::string& dir, const Logger& log = {});

}  // namespace marea
