// marea/image.hpp -- image files decoded into memory, GL-free: BMP, PNG,
// JPEG, TGA and Radiance HDR, probed before they are decoded. The GL upload
// is marea/gl/texture.hpp's; panoramas to cube faces are marea/equirect.hpp's.
//
// What it does NOT do: no GL, no writing, no GIF/PSD/EXR/KTX/DDS input, no
// colour management (8-bit data is returned as stored, sRGB or not), no
// streaming (a file is read whole once its first bytes pass the probe).
//
// Bad images -- missing, a directory, unreadable, empty, truncated, corrupt,
// zero-sized, absurdly large, of an unsupported format -- never crash: the
// functions return an Error naming the file and the reason. The ids keep
// their "texture." prefix (they were the texture loader's first, and
// docs/textures.md lists them all).
//
// Formats are recognised by content signature; the file extension is only a
// hint (a .png that is really a JPEG decodes as a JPEG; a text file named
// .png is "texture.unsupported_format").
//
// Decoding: stb_image 2.27, compiled into marea::sim with internal linkage
// (no stbi_* symbol leaves the library; nothing to link for it), behind our
// own header probes that find truncated and malformed files stb_image would
// decode into garbage.
//
// Usage:
//   marea::Result<marea::Image> img = marea::load_image("rock.png");
//   if (!img) { /* img.error().id, img.error().message */ }
//   else if (img->is_float) { /* img->rgba32f, linear radiance */ }
//   else { /* img->rgba8, rows top to bottom */ }
//
// Thread safety: every function here may run on any thread (no shared state).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "marea/result.hpp"

namespace marea {

// Image formats marea decodes (by content signature).
enum class ImageFormat { unknown, bmp, png, jpeg, tga, hdr };
const char* to_string(ImageFormat format);  // "BMP", "PNG", "JPEG", "TGA", "HDR", "unknown"

// The format a file's bytes announce (signature, or a strictly checked TGA
// header); unknown when none matches.
ImageFormat detect_image_format(std::span<const unsigned char> bytes);
// The format a file name suggests (.bmp .png .jpg/.jpeg .tga .hdr, any case).
ImageFormat format_from_extension(const std::filesystem::path& path);

// Largest width or height accepted, in texels (a texture upload is also
// bounded by the driver's GL_MAX_TEXTURE_SIZE).
inline constexpr int kMaxImageSize = 16384;

// load_image() reads this many bytes first and probes them (format, size
// limit, claimed extent) before it reads the rest of a file.
inline constexpr std::size_t kImageProbeBytes = 64 * 1024;
// The largest file load_image() accepts in `format`, in bytes: what a
// kMaxImageSize x kMaxImageSize image can need in that format, plus room for
// headers and metadata (docs/textures.md, "Size limits"). About 1 GiB for
// BMP, TGA, HDR and JPEG, 2 GiB - 1 for PNG; 0 for unknown.
std::uint64_t max_image_file_bytes(ImageFormat format);

// A decoded image in memory. Float RGBA for HDR sources, else 8-bit RGBA;
// rows top to bottom.
struct Image {
  int width = 0, height = 0;
  bool is_float = false;
  std::vector<unsigned char> rgba8;           // width*height*4 when !is_float
  std::vector<float> rgba32f;                 // width*height*4 when is_float (linear radiance)
  ImageFormat format = ImageFormat::unknown;  // what the file contained
};
// Decodes an image file. Reads the first kImageProbeBytes and probes them
// before reading the rest: unknown content, a file over its format's
// max_image_file_bytes() and a header claiming a 0 or too large extent are
// turned away without reading the file whole. Errors (Error::id):
//   "texture.file_missing"       no such path
//   "texture.not_a_file"         a directory (or device, socket...) was given
//   "texture.read_failed"        exists but cannot be read
//   "texture.zero_size"          empty file, or a header claiming 0 width/height
//   "texture.too_large"          a side > kMaxImageSize, or a file over max_image_file_bytes()
//   "texture.unsupported_format" text, GIF, TIFF, ... or unknown bytes with no image extension
//   "texture.truncated"          the file ends before the data its header promises
//   "texture.corrupt"            a known format that does not decode, or
//                                unknown bytes under an image extension
// Each message names the file and the reason. Never logs (no Logger).
// Thread safety: any thread.
Result<Image> load_image(const std::filesystem::path& path);
// Decodes an image held in memory (an embedded asset, a download). `name`
// words the messages and is the extension hint; the checks and error ids
// are load_image()'s from "texture.zero_size" on. Thread safety: any thread.
Result<Image> decode_image(std::span<const unsigned char> bytes, const std::filesystem::path& name);

}  // namespace marea
