// Internals of image decoding shared by image.cpp (decode_image, the header
// probes) and image_file.cpp (load_image: size limits and the early header
// look before a file is read whole). Not installed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "marea/gl/texture.hpp"

namespace marea::gl::detail {

// Width and height in texels, as a header claims them.
struct ImageExtent {
  uint64_t width = 0, height = 0;
};

// "image '<path>': <reason>" under `id`.
Error image_error(const char* id, const std::filesystem::path& path, const std::string& reason);

// The extent a header claims, read from the first bytes of a file only; nullopt
// when `prefix` does not hold it (a JPEG whose frame header lies past it) or
// the header is malformed there -- decode_image's full probe then decides.
std::optional<ImageExtent> claimed_extent(std::span<const unsigned char> prefix, ImageFormat format);

// "texture.zero_size" for a 0 side, "texture.too_large" past kMaxImageSize;
// nullopt when the extent is acceptable.
std::optional<Error> check_extent(ImageExtent extent, ImageFormat format, const std::filesystem::path& path);

}  // namespace marea::gl::detail
