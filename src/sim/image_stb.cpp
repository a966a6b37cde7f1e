// stb_image compiled into marea::sim: the implementation from Debian's
// header (libstb-dev, stb_image 2.27 -- the source of Debian's libstb.so),
// with STB_IMAGE_STATIC so that every stbi_* function is internal to this
// file. No stbi_* symbol leaves the library: a program that links its own
// stb_image (or Debian's libstb) beside marea::sim meets no duplicate, and
// an installed marea::sim needs neither stb's headers nor a library to link
// (mareaConfig.cmake finds nothing for it). image.cpp reaches the decoder
// through the five wrappers below (image_internal.hpp).
//
// stb_image.h's own code is not held to marea's warnings: this file is
// compiled with -w (src/sim/CMakeLists.txt).
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "image_internal.hpp"

namespace marea::detail {

int stb_info_from_memory(const unsigned char* bytes, int length, int* w, int* h, int* channels) {
  return stbi_info_from_memory(bytes, length, w, h, channels);
}
unsigned char* stb_load_from_memory(const unsigned char* bytes, int length, int* w, int* h, int* channels,
                                    int wanted_channels) {
  return stbi_load_from_memory(bytes, length, w, h, channels, wanted_channels);
}
float* stb_loadf_from_memory(const unsigned char* bytes, int length, int* w, int* h, int* channels,
                             int wanted_channels) {
  return stbi_loadf_from_memory(bytes, length, w, h, channels, wanted_channels);
}
void stb_image_free(void* pixels) { stbi_image_free(pixels); }
const char* stb_failure_reason() { return stbi_failure_reason(); }

}  // namespace marea::detail
