// Inputs found by fuzz/fuzz_image (docs/fuzzing.md), each kept as a test:
// the fuzzer's own file where it is small, and the defect rebuilt from a good
// image where that says more. GL-free (marea/image.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "marea/image.hpp"
#include "support/test_images.hpp"

namespace marea::test {
namespace {

const fs::path kFuzzData = fs::path(MAREA_TEST_DATA_DIR) / "fuzz";

// Finding 1: a JPEG with a Huffman table (DHT) after its first scan. The
// probe checked the segments before the first scan only; stb_image 2.27
// reads a DHT anywhere, and one with more than 256 codes made it index past
// its 257-entry size table (UBSan: stb_image.h:1990, index 257 out of
// bounds), memory it then used to decode.
TEST(ImageFuzzRegression, HuffmanTableAfterTheFirstScanIsCheckedToo) {
  const fs::path dir = test_dir();
  std::vector<unsigned char> jpg = read_bytes(write_jpg(dir / "good.jpg", smooth_image(16, 16)));
  ASSERT_TRUE(decode_image(jpg, "good.jpg")) << "the good file must load";
  // DHT: class 0 id 0, code counts summing to 300 (> 256), then the 300 values.
  std::vector<unsigned char> dht = {0xFF, 0xC4, 0x01, 0x3F, 0x00};  // length 2 + 17 + 300 = 319
  for (int i = 0; i < 16; ++i) dht.push_back(i < 15 ? 20 : 0);
  dht.resize(dht.size() + 300, 0x01);
  ASSERT_EQ(dht.size(), 2u + 319u);
  // Insert it after the scan, before the end-of-image marker (the file's last two bytes).
  ASSERT_EQ(jpg[jpg.size() - 2], 0xFF);
  ASSERT_EQ(jpg[jpg.size() - 1], 0xD9);
  jpg.insert(jpg.end() - 2, dht.begin(), dht.end());
  auto img = decode_image(jpg, "late_dht.jpg");
  ASSERT_FALSE(img);
  EXPECT_EQ(img.error().id, "texture.corrupt");
  EXPECT_NE(img.error().message.find("late_dht.jpg': JPEG Huffman table is malformed"), std::string::npos)
      << img.error().message;
}

TEST(ImageFuzzRegression, TheFuzzersJpegWithACutTableAfterItsScanIsTruncated) {
  // The fuzzer's input (721 bytes): its late DHT claims 418 bytes, 95 remain.
  const fs::path path = kFuzzData / "jpeg_dht_after_scan.jpg";
  auto img = load_image(path);
  ASSERT_FALSE(img);
  EXPECT_EQ(img.error().id, "texture.truncated");
  EXPECT_NE(img.error().message.find("JPEG segment at byte 624 needs 418 bytes"), std::string::npos)
      << img.error().message;
}

// Finding 2 (a timeout): 709 bytes claiming 8968 x 4100 px. stb_image
// decodes missing entropy-coded data as zeros, so the file "decoded" into
// 147 MB of pixels (10 s under ASan). Each 8x8 block needs at least one bit.
TEST(ImageFuzzRegression, JpegWithTooLittleImageDataForItsSizeIsTruncated) {
  const fs::path path = kFuzzData / "jpeg_tiny_claims_8968x4100.jpg";
  auto img = load_image(path);
  ASSERT_FALSE(img);
  EXPECT_EQ(img.error().id, "texture.truncated");
  EXPECT_NE(img.error().message.find("JPEG of 8968x4100 holds 6 bytes of image data, under the 107929 its 863427 "
                                     "blocks need at least one bit each"),
            std::string::npos)
      << img.error().message;
  // A real flat image at low quality, the cheapest to code, still loads.
  const fs::path dir = test_dir();
  Image flat = smooth_image(64, 64);
  std::fill(flat.rgba8.begin(), flat.rgba8.end(), 128);
  auto good = load_image(write_jpg(dir / "flat.jpg", flat, 10));
  EXPECT_TRUE(good) << good.error().message;
}

// Finding 3 (a timeout): a Radiance header line holding a NUL. stb_image
// compares header lines as C strings, so for it the line ended the header
// and the next, "-Y 5 +X 900000", was the resolution; the probe had read on
// to another and checked 1x3. stb_image then decoded 900000 x 5.
TEST(ImageFuzzRegression, RadianceHeaderLinesEndAtANulAsTheDecoderReadsThem) {
  const fs::path path = kFuzzData / "hdr_nul_in_header_line.hdr";
  auto img = load_image(path);
  ASSERT_FALSE(img);
  EXPECT_EQ(img.error().id, "texture.too_large");
  EXPECT_NE(img.error().message.find("HDR header claims 900000x5, over the limit of 16384 per side"), std::string::npos)
      << img.error().message;
  // The probe now reads a NUL line as the blank line, as the decoder does: such a header at a size that fits loads.
  const std::string ok = std::string("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\0 after a NUL: ignored\n-Y 1 +X 2\n", 67) +
                         std::string("\x80\x80\x80\x81\x40\x40\x40\x81", 8);
  auto small = decode_image(std::span(reinterpret_cast<const unsigned char*>(ok.data()), ok.size()), "ok.hdr");
  ASSERT_TRUE(small) << small.error().message;
  EXPECT_EQ(small->width, 2);
  EXPECT_EQ(small->height, 1);
}

TEST(ImageFuzzRegression, TablesAndRestartMarkersBetweenScansStillDecode) {
  // The later segments are now walked: a good JPEG with a comment (COM) and
  // a valid, repeated DHT between its scan and EOI still loads, unchanged.
  const fs::path dir = test_dir();
  const Image src = smooth_image(16, 16);
  std::vector<unsigned char> jpg = read_bytes(write_jpg(dir / "good.jpg", src));
  auto good = decode_image(jpg, "good.jpg");
  ASSERT_TRUE(good);
  std::vector<unsigned char> extra = {0xFF, 0xFE, 0x00, 0x05, 'h', 'i', '!'};  // COM "hi!"
  // DHT: class 1 id 1, one code of length 1, value 0 (a well-formed table no scan uses).
  const unsigned char dht[] = {0xFF, 0xC4, 0x00, 0x14, 0x11, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x00};
  extra.insert(extra.end(), std::begin(dht), std::end(dht));
  jpg.insert(jpg.end() - 2, extra.begin(), extra.end());
  auto img = decode_image(jpg, "late_segments.jpg");
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(img->rgba8, good->rgba8);
}

}  // namespace
}  // namespace marea::test
