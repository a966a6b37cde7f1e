#include "gl/image_compare.hpp"

#include <epoxy/gl.h>
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace marea::test {

Rgba8Image read_framebuffer(int width, int height) {
  Rgba8Image img;
  img.width = width;
  img.height = height;
  img.pixels.resize(static_cast<size_t>(width) * height * 4);
  std::vector<uint8_t> bottom_up(img.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  const size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(bottom_up.data() + static_cast<size_t>(height - 1 - y) * row, row, img.pixels.data() + y * row);
  return img;
}

Rgba8Image read_render_target(const gl::RenderTarget& target) {
  Rgba8Image img;
  img.width = target.width();
  img.height = target.height();
  img.pixels = target.read_rgba8();
  return img;
}

bool write_png(const std::string& path, const Rgba8Image& image) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  return stbi_write_png(path.c_str(), image.width, image.height, 4, image.pixels.data(), image.width * 4) != 0;
}

bool read_png(const std::string& path, Rgba8Image& image) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) return false;
  image.width = w;
  image.height = h;
  image.pixels.assign(data, data + static_cast<size_t>(w) * h * 4);
  stbi_image_free(data);
  return true;
}

ImageDiff compare_to_golden(const Rgba8Image& actual, const std::string& name, double max_threshold,
                            double mean_threshold) {
  ImageDiff result;
  const std::string golden_path = std::string(MAREA_TEST_DATA_DIR) + "/golden/" + name + ".png";
  const std::string actual_path = std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name + ".actual.png";
  const std::string diff_path = std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name + ".diff.png";
  const char* update = std::getenv("MAREA_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    result.ok = write_png(golden_path, actual);
    result.message = result.ok ? "golden updated: " + golden_path : "cannot write golden " + golden_path;
    return result;
  }
  Rgba8Image golden;
  if (!read_png(golden_path, golden)) {
    write_png(actual_path, actual);
    result.message = "missing golden " + golden_path + " (actual written to " + actual_path +
                     "; run scripts/update-goldens.sh)";
    return result;
  }
  if (golden.width != actual.width || golden.height != actual.height) {
    write_png(actual_path, actual);
    result.message = "size mismatch: golden " + std::to_string(golden.width) + "x" + std::to_string(golden.height) +
                     ", actual " + std::to_string(actual.width) + "x" + std::to_string(actual.height);
    return result;
  }
  Rgba8Image diff = actual;
  double sum = 0;
  for (size_t i = 0; i < actual.pixels.size(); ++i) {
    const double d = std::abs(int(actual.pixels[i]) - int(golden.pixels[i]));
    result.max_delta = std::max(result.max_delta, d);
    sum += d;
    // Diff image: amplified per-channel delta, opaque.
    diff.pixels[i] = (i % 4 == 3) ? 255 : static_cast<uint8_t>(std::min(255.0, d * 8));
  }
  result.mean_delta = sum / static_cast<double>(actual.pixels.size());
  result.ok = result.max_delta <= max_threshold && result.mean_delta <= mean_threshold;
  if (!result.ok) {
    write_png(actual_path, actual);
    write_png(diff_path, diff);
    result.message = name + ": max delta " + std::to_string(result.max_delta) + " (limit " +
                     std::to_string(max_threshold) + "), mean delta " + std::to_string(result.mean_delta) +
                     " (limit " + std::to_string(mean_threshold) + "); wrote " + actual_path + " and " + diff_path;
  }
  return result;
}

}  // namespace marea::test
