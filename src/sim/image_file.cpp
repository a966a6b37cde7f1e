// load_image: an image file from disk, probed before it is read whole. The
// path is checked, the first kImageProbeBytes are read, the content names the
// format, the file size is held against that format's limit and the size the
// header claims against kMaxImageSize; only then is the rest read and
// decoded (decode_image, image.cpp). A multi-GiB file of zeros or a header
// claiming 65536 texels a side is turned away after one small read.
#include <algorithm>
#include <climits>
#include <cstdint>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "image_internal.hpp"
#include "marea/image.hpp"

namespace marea {
namespace {

// The most texels an accepted image holds: kMaxImageSize squared.
constexpr uint64_t kMaxTexels = uint64_t{kMaxImageSize} * uint64_t{kMaxImageSize};
constexpr uint64_t kMiB = uint64_t{1} << 20;

// Reads bytes [from, from + out.size()) of `in`; false on a short read.
bool read_at(std::ifstream& in, uint64_t from, std::span<unsigned char> out) {
  in.seekg(static_cast<std::streamoff>(from));
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size()));
  return in.gcount() == static_cast<std::streamsize>(out.size());
}

}  // namespace

uint64_t max_image_file_bytes(ImageFormat format) {
  // The largest file a kMaxImageSize x kMaxImageSize image can need in each
  // format, plus room for headers and metadata; see docs/textures.md.
  switch (format) {
    case ImageFormat::bmp:  // 32-bit pixels, rows already 4-byte aligned; headers, palette, ICC profile
      return kMaxTexels * 4 + kMiB;
    case ImageFormat::tga:  // RLE worst case: one raw-packet byte per 128 RGBA pixels; header, ID, colour map
      return kMaxTexels * 4 / 128 * 129 + kMiB;
    case ImageFormat::hdr:  // RGBE; RLE dumps cost a count byte per 128 values, 4 bytes per scanline
      return kMaxTexels * 4 / 128 * 129 + uint64_t{kMaxImageSize} * 4 + kMiB;
    case ImageFormat::jpeg:  // entropy-coded data stays under 4 bytes a pixel; EXIF, ICC and thumbnails
      return kMaxTexels * 4 + 16 * kMiB;
    case ImageFormat::png:  // 16-bit RGBA stored uncompressed is ~2 GiB; stb_image takes an int length
      return static_cast<uint64_t>(INT32_MAX);
    case ImageFormat::unknown:
      break;
  }
  return 0;
}

Result<Image> load_image(const std::filesystem::path& path) {
  // Check the path: exists, a regular file, not empty.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return detail::image_error("texture.file_missing", path, "no such file");
  if (std::filesystem::is_directory(status))
    return detail::image_error("texture.not_a_file", path, "is a directory, an image file was expected");
  if (!std::filesystem::is_regular_file(status))
    return detail::image_error("texture.not_a_file", path, "is not a regular file (device, socket or pipe)");
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) return detail::image_error("texture.read_failed", path, "cannot read its size: " + ec.message());
  if (size == 0) return detail::image_error("texture.zero_size", path, "file is empty (0 bytes)");

  std::ifstream in(path, std::ios::binary);
  if (!in) return detail::image_error("texture.read_failed", path, "cannot open for reading (permissions?)");
  auto short_read = [&](uint64_t want) {
    return detail::image_error(
        "texture.read_failed", path,
        "read " + std::to_string(std::max<std::streamsize>(in.gcount(), 0)) + " of " + std::to_string(want) + " bytes");
  };

  // Probe the first bytes: the format, its size limit, the size it claims.
  std::vector<unsigned char> data(static_cast<size_t>(std::min<uint64_t>(size, kImageProbeBytes)));
  if (!read_at(in, 0, data)) return short_read(data.size());
  const ImageFormat format = detect_image_format(data);
  // Unknown content is told apart (GIF, text, zeros, ...) from these bytes alone.
  if (format == ImageFormat::unknown) return decode_image(data, path);
  if (size > max_image_file_bytes(format))
    return detail::image_error("texture.too_large", path,
                               std::string(to_string(format)) + " file of " + std::to_string(size) +
                                   " bytes is over the limit of " + std::to_string(max_image_file_bytes(format)) +
                                   " bytes for " + to_string(format) + " files (a " + std::to_string(kMaxImageSize) +
                                   "x" + std::to_string(kMaxImageSize) + " image at most)");
  if (auto extent = detail::claimed_extent(data, format))
    if (auto bad = detail::check_extent(*extent, format, path)) return *bad;

  // Read the rest and decode.
  if (size > data.size()) {
    const size_t have = data.size();
    data.resize(static_cast<size_t>(size));
    if (!read_at(in, have, std::span(data).subspan(have))) return short_read(size);
  }
  return decode_image(data, path);
}

}  // namespace marea
