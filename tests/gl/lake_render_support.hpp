// Shared helpers of the lake GL tests: render the lake scene into an
// offscreen target and measure the image.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "gl/image_compare.hpp"
#include "marea/camera.hpp"
#include "marea/gl/renderer.hpp"

namespace marea::test {

// A small scene that renders quickly on llvmpipe.
inline gl::LakeSceneDesc small_lake_scene() {
  gl::LakeSceneDesc d;
  d.sky_face_size = 64;
  d.reflection_face_size = 128;
  d.terrain_resolution = 128;
  return d;
}

// Mean Rec. 709 luma (on the sRGB-encoded values, 0..255) over the pixels
// where `keep(x, y)` is true.
inline double mean_luma(const Rgba8Image& img, const std::function<bool(int, int)>& keep) {
  double sum = 0;
  long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      if (!keep(x, y)) continue;
      const uint8_t* p = &img.pixels[(static_cast<size_t>(y) * img.width + x) * 4];
      sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace marea::test
