#include "png_output.hpp"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <vector>

namespace marea::app {

bool write_png_file(const std::string& path, int width, int height, std::span<const uint8_t> rgba, bool bottom_up,
                    const OutputOptions& options, const Logger& log) {
  std::vector<unsigned char> png;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* bytes = static_cast<const unsigned char*>(data);
    out->insert(out->end(), bytes, bytes + size);
  };
  const size_t stride = static_cast<size_t>(width) * 4;
  const size_t rows = static_cast<size_t>(height);
  if (width <= 0 || height <= 0 || rgba.size() < stride * rows) {
    log.error("output.encode_failed", "cannot encode '" + path + "' as PNG: no or too few pixels");
    return false;
  }
  // Rows top first (not stb's process-wide flip flag: the library is a guest).
  std::vector<uint8_t> flipped;
  const uint8_t* pixels = rgba.data();
  if (bottom_up) {
    flipped.resize(stride * rows);
    for (size_t y = 0; y < rows; ++y)
      std::copy_n(rgba.data() + (rows - 1 - y) * stride, stride, flipped.data() + y * stride);
    pixels = flipped.data();
  }
  if (!stbi_write_png_to_func(append, &png, width, height, 4, pixels, static_cast<int>(stride))) {
    log.error("output.encode_failed", "cannot encode '" + path + "' as PNG");
    return false;
  }
  return write_file_atomic(path, png, options, log).ok();
}

}  // namespace marea::app
