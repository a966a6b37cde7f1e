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
//   bake.json                   parameters, bands, sea state, measured Hs, files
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
#include <span>
#include <string>
#include <vector>

#include "marea/log.hpp"
#include "marea/ocean.hpp"
#include "marea/result.hpp"
#include "marea/spectrum.hpp"

namespace marea {

// Writes a float32 array as NPY format 1.0 (little-endian '<f4', C order).
// `shape` has 1..4 dimensions whose product is the number of floats.
// @errors "bake.bad_shape", "bake.write_failed" (naming the path and errno text).
Result<void> write_npy(const std::string& path, const float* data, std::span<const size_t> shape,
                       const Logger& log = {});

// One named channel of width*height floats, row-major.
struct ExrChannel {
  std::string name;
  const float* data = nullptr;
};
// Writes a scanline OpenEXR image of 32-bit float channels (ZIP compressed),
// channels stored in the alphabetical order the format expects.
// @errors "bake.bad_shape", "bake.write_failed".
Result<void> write_exr(const std::string& path, int width, int height, std::span<const ExrChannel> channels,
                       const Logger& log = {});

struct BakeDesc {
  OceanDesc ocean = {};      // the sea; one cascade per patch size
  int frames = 60;           // 1..100000
  double dt_s = 0.1;         // time between frames, > 0
  double start_s = 0.0;      // time of frame 0
  std::string out_dir = {};  // created if missing; must be writable
  bool write_exr = true;
  bool write_npy = true;
};

struct BakeSummary {
  int frames_written = 0;
  std::vector<std::string> files;  // every file written, bake.json last
  SeaState sea_state;              // marea::sea_state over the resolved band
  double hs_measured_m = 0;        // 4 sqrt(sum_c Var(h_c)), mean over frames
  double mss_measured = 0;         // sum_c mean(sx^2 + sz^2), mean over frames
};

// Bakes `frames` frames. Validates everything before writing anything.
// @errors "ocean.bad_parameter", "spectrum.bad_parameter", "bake.bad_parameter",
//         "bake.output_dir" (cannot create or write the directory), "bake.write_failed".
Result<BakeSummary> bake(const BakeDesc& desc, const Logger& log = {});

}  // namespace marea
