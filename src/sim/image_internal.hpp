// Internals of image decoding shared by image.cpp (decode_image, the header
// probes), image_file.cpp (load_image: size limits and the early header
// look before a file is read whole) and image_stb.cpp (the decoder). Not
// installed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "marea/image.hpp"

namespace marea::detail {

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

// stb_image's stbi_info_from_memory, stbi_load_from_memory,
// stbi_loadf_from_memory, stbi_image_free and stbi_failure_reason, compiled
// into marea::sim with internal linkage (image_stb.cpp); same arguments and
// results.
int stb_info_from_memory(const unsigned char* bytes, int length, int* w, int* h, int* channels);
unsigned char* stb_load_from_memory(const unsigned char* bytes, int length, int* w, int* h, int* channels,
                                    int wanted_channels);
float* stb_loadf_from_memory(const unsigned char* bytes, int length, int* w, int* h, int* channels,
                             int wanted_channels);
void stb_image_free(void* pixels);
const char* stb_failure_reason();

}  // namespace marea::detail
