// load_image() on files far too large to read: multi-GiB sparse files
// (std::filesystem::resize_file, no disk used) whose first bytes are an
// image header, or zeros. Each is turned away from its first bytes, naming
// the file and the reason, with under 1 MiB read and the peak RSS grown by
// under 64 MiB. GL-free (marea/image.hpp). On Windows the bytes read are not
// measured (tests/support/read_accounting.hpp), the rest is.
#include <gtest/gtest.h>

#include <climits>
#include <cstdint>
#include <string>

#include "marea/image.hpp"
#include "support/read_accounting.hpp"
#include "support/test_images.hpp"

namespace marea::test {
namespace {

constexpr uint64_t kGiB = uint64_t{1} << 30;
constexpr uint64_t kReadBudget = uint64_t{1} << 20;  // kImageProbeBytes (64 KiB) and stream buffers fit
constexpr uint64_t kRssBudget = uint64_t{64} << 20;

// A file that starts with `header` and is `size` bytes long, sparse beyond it.
fs::path sparse_file(const fs::path& path, const std::string& header, uint64_t size) {
  write_text(path, header);
  fs::resize_file(path, size);
  EXPECT_EQ(fs::file_size(path), size);
  return path;
}

// load_image(path) fails with `id`, naming the file and `reason`, cheaply.
void expect_cheap_rejection(const fs::path& path, const std::string& id, const std::string& reason) {
  Result<Image> img = Error{"", ""};
  const ReadCost cost = measure_reads([&] { img = load_image(path); });
  ASSERT_FALSE(img) << path << " loaded";
  EXPECT_EQ(img.error().id, id) << img.error().message;
  EXPECT_NE(img.error().message.find(path.string()), std::string::npos) << img.error().message;
  EXPECT_NE(img.error().message.find(reason), std::string::npos) << "no '" << reason << "' in " << img.error().message;
  if (cost.bytes_read) {
    EXPECT_LT(*cost.bytes_read, kReadBudget) << "of a " << fs::file_size(path) << "-byte file";
  }
  EXPECT_LT(cost.peak_rss_growth, kRssBudget);
  fs::remove(path);
}

const std::string kHdrHeader = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 8\n";

TEST(ImageFileTest, MultiGiBHdrIsOverItsFormatsLimitAndIsNotRead) {
  expect_cheap_rejection(
      sparse_file(test_dir() / "huge.hdr", kHdrHeader, 3 * kGiB), "texture.too_large",
      "HDR file of 3221225472 bytes is over the limit of " + std::to_string(max_image_file_bytes(ImageFormat::hdr)));
}

TEST(ImageFileTest, GiBOfZerosNamedHdrIsToldFromItsFirstBytes) {
  // The case the issue measured: 1 GiB of zeros named .hdr was read whole (1.1 GB RSS).
  expect_cheap_rejection(sparse_file(test_dir() / "zeros.hdr", std::string(1, '\0'), kGiB), "texture.corrupt",
                         "named as HDR but its content is no known image (first bytes 00 00");
}

TEST(ImageFileTest, HeaderClaimingTooLargeAnExtentIsRejectedBeforeTheRestIsRead) {
  // PNG signature and an IHDR of 65536 x 4, then a sparse GiB (under PNG's 2 GiB limit).
  const std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\x01\0\0\0\0\0\x04\x08\x06\0\0\0", 29);
  expect_cheap_rejection(sparse_file(test_dir() / "wide.png", png, kGiB), "texture.too_large",
                         "PNG header claims 65536x4, over the limit of 16384 per side");
  // A BMP (Windows DIB) claiming 0 x 0, a TGA claiming 20000 x 2.
  std::string bmp("BM\0\0\0\0\0\0\0\0\x36\0\0\0\x28\0\0\0\0\0\0\0\0\0\0\0\x01\0\x18\0", 30);
  bmp += std::string(24, '\0');
  expect_cheap_rejection(sparse_file(test_dir() / "zero.bmp", bmp, kGiB / 2), "texture.zero_size",
                         "BMP header claims a size of 0x0");
  const std::string tga("\0\0\x02\0\0\0\0\0\0\0\0\0\x20\x4e\x02\0\x20\x08", 18);
  expect_cheap_rejection(sparse_file(test_dir() / "wide.tga", tga, kGiB / 2), "texture.too_large",
                         "TGA header claims 20000x2");
}

TEST(ImageFileTest, FormatLimitsHoldTheLargestImageEachFormatCanStore) {
  // Independent sizes of a kMaxImageSize^2 image at the deepest pixel each
  // format stores, by the formats' layouts (not by the limit's formula).
  const uint64_t side = kMaxImageSize, texels = side * side;
  const uint64_t bmp32 = 14 + 124 + texels * 4;                                // BITMAPV5HEADER, 32 bpp
  const uint64_t tga32_rle = 18 + 255 + texels * 4 + (texels + 127) / 128;     // raw packets of 128
  const uint64_t hdr_rle = 64 + side * (4 + 4 * (side + (side + 127) / 128));  // dumps of 128 per channel
  EXPECT_GE(max_image_file_bytes(ImageFormat::bmp), bmp32);
  EXPECT_GE(max_image_file_bytes(ImageFormat::tga), tga32_rle);
  EXPECT_GE(max_image_file_bytes(ImageFormat::hdr), hdr_rle);
  EXPECT_GE(max_image_file_bytes(ImageFormat::jpeg), texels * 3);        // 4:4:4 at quality 100 stays under this
  EXPECT_EQ(max_image_file_bytes(ImageFormat::png), uint64_t{INT_MAX});  // stb_image's int length
  EXPECT_EQ(max_image_file_bytes(ImageFormat::unknown), 0u);
  // And none is near unbounded: each under 2 GiB.
  for (auto f : {ImageFormat::bmp, ImageFormat::tga, ImageFormat::hdr, ImageFormat::jpeg, ImageFormat::png})
    EXPECT_LT(max_image_file_bytes(f), 2 * kGiB) << to_string(f);
}

TEST(ImageFileTest, OneByteOverItsFormatsLimitIsRejected) {
  // The limit is exact: one byte over it is refused.
  const uint64_t limit = max_image_file_bytes(ImageFormat::hdr);
  expect_cheap_rejection(sparse_file(test_dir() / "over.hdr", kHdrHeader, limit + 1), "texture.too_large",
                         "over the limit of " + std::to_string(limit) + " bytes for HDR files");
}

}  // namespace
}  // namespace marea::test
