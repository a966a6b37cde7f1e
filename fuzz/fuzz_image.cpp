// libFuzzer target: marea::decode_image (format detection, the header
// probes, then stb_image) over arbitrary bytes. The first byte picks the file
// name whose extension is the format hint, so the "named as X but..." paths
// are reached too. Every input must return an Image or an Error: a crash,
// hang, leak, UB or an Image whose pixel count disagrees with its size fails.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "marea/image.hpp"
#include "sim/image_internal.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const kNames[] = {"fuzz.bmp", "fuzz.png", "fuzz.jpg", "fuzz.tga", "fuzz.hdr", "fuzz", "fuzz.txt"};
  if (size == 0) return 0;
  const char* name = kNames[data[0] % (sizeof kNames / sizeof kNames[0])];
  const std::span<const unsigned char> bytes(data + 1, size - 1);
  // The early look load_image() takes at a file's first bytes, for every format.
  for (auto f : {marea::ImageFormat::bmp, marea::ImageFormat::png, marea::ImageFormat::jpeg, marea::ImageFormat::tga,
                 marea::ImageFormat::hdr})
    (void)marea::detail::claimed_extent(bytes, f);
  (void)marea::detect_image_format(bytes);
  auto image = marea::decode_image(bytes, name);
  if (image) {
    const size_t texels = size_t(image->width) * size_t(image->height) * 4;
    const size_t held = image->is_float ? image->rgba32f.size() : image->rgba8.size();
    if (image->width <= 0 || image->height <= 0 || image->width > marea::kMaxImageSize ||
        image->height > marea::kMaxImageSize || held != texels)
      std::abort();  // a decoded image must be exactly what it says
  } else if (image.error().id.empty() || image.error().message.find(name) == std::string::npos) {
    std::abort();  // every error has an id and names the input
  }
  return 0;
}
