// exr.cpp -- OpenEXR writer through tinyexr (its implementation is compiled
// into Debian's libtinyexr.so, so no TINYEXR_IMPLEMENTATION here).
#include <tinyexr.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <vector>

#include "logged_error.hpp"
#include "bake_formats.hpp"
#include "marea/bake.hpp"
#include "marea/output_file.hpp"

namespace marea {

namespace detail {

Result<std::vector<unsigned char>> encode_exr(const std::string& path, int width, int height,
                                              std::span<const ExrChannel> channels, const Logger& log) {
  if (width <= 0 || height <= 0 || channels.empty() || channels.size() > 16)
    return detail::logged_error(log, "bake.bad_shape",
                                "write_exr " + path + ": need a positive size and 1..16 channels");
  for (const auto& c : channels) {
    if (!c.data || c.name.empty() || c.name.size() > 255)
      return detail::logged_error(log, "bake.bad_shape",
                                  "write_exr " + path + ": channel without data or with a bad name");
  }
  // OpenEXR stores the channel list sorted by name; readers rely on it.
  std::vector<size_t> order(channels.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return channels[a].name < channels[b].name; });

  const int nc = static_cast<int>(channels.size());
  std::vector<EXRChannelInfo> infos(channels.size());
  std::vector<int> pixel_types(channels.size(), TINYEXR_PIXELTYPE_FLOAT);
  std::vector<unsigned char*> images(channels.size());
  for (size_t i = 0; i < order.size(); ++i) {
    std::memset(&infos[i], 0, sizeof infos[i]);
    std::strncpy(infos[i].name, channels[order[i]].name.c_str(), 255);
    // tinyexr takes non-const pointers but does not write through them.
    images[i] = reinterpret_cast<unsigned char*>(const_cast<float*>(channels[order[i]].data));
  }
  EXRHeader header;
  InitEXRHeader(&header);
  header.num_channels = nc;
  header.channels = infos.data();
  header.pixel_types = pixel_types.data();
  header.requested_pixel_types = pixel_types.data();
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;
  EXRImage image;
  InitEXRImage(&image);
  image.num_channels = nc;
  image.images = images.data();
  image.width = width;
  image.height = height;
  // Encode in memory (write_exr then writes it atomically).
  unsigned char* memory = nullptr;
  const char* err = nullptr;
  const size_t size = SaveEXRImageToMemory(&image, &header, &memory, &err);
  if (size == 0 || memory == nullptr) {
    std::string why = err ? err : "tinyexr could not encode the image";
    if (err) FreeEXRErrorMessage(err);
    std::free(memory);
    return detail::logged_error(log, "bake.write_failed", "cannot encode EXR " + path + ": " + why);
  }
  std::vector<unsigned char> bytes(memory, memory + size);
  std::free(memory);
  return bytes;
}

}  // namespace detail

Result<void> write_exr(const std::string& path, int width, int height, std::span<const ExrChannel> channels,
                       const Logger& log) {
  auto bytes = detail::encode_exr(path, width, height, channels, log);
  if (!bytes) return bytes.error();
  return write_file_atomic(path, *bytes, {}, log);
}

}  // namespace marea
