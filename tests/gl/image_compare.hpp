// Golden-image comparison for rendered-image tests (after Magnum's
// CompareImageToFile): max and mean per-channel thresholds; on failure the
// actual image and a diff image are written beside the test output. With
// MAREA_UPDATE_GOLDENS=1 in the environment the golden is (re)written from
// the actual image instead (scripts/update-goldens.sh does that).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "marea/gl/render_target.hpp"

namespace marea::test {

struct Rgba8Image {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // RGBA, rows top to bottom
};

struct ImageDiff {
  bool ok = false;
  double max_delta = 0;   // largest |a-b| over all channels, 0..255
  double mean_delta = 0;  // mean |a-b| over all channels
  std::string message;    // why it failed, with paths of written files
};

// Reads back the currently bound read framebuffer (bottom-up in GL) into a
// top-to-bottom RGBA8 image.
Rgba8Image read_framebuffer(int width, int height);
// The colour buffer of an offscreen target as an image (top row first).
Rgba8Image read_render_target(const gl::RenderTarget& target);
bool write_png(const std::string& path, const Rgba8Image& image);
bool read_png(const std::string& path, Rgba8Image& image);

// Compares `actual` with tests/data/golden/<name>.png.
ImageDiff compare_to_golden(const Rgba8Image& actual, const std::string& name, double max_threshold,
                            double mean_threshold);

}  // namespace marea::test
