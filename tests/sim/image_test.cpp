// Image decoding and panorama conversion, the GL-free half of textures
// (marea/image.hpp, marea/equirect.hpp: load_image, detect_image_format,
// equirect_to_cube_faces). No context is needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "marea/equirect.hpp"
#include "marea/image.hpp"
#include "support/test_images.hpp"

namespace marea::test {
namespace {

// Max |a - b| over all channels of two RGBA8 images of one size.
int max_delta(const Image& a, const Image& b) {
  EXPECT_EQ(a.rgba8.size(), b.rgba8.size());
  int m = 0;
  for (size_t i = 0; i < std::min(a.rgba8.size(), b.rgba8.size()); ++i)
    m = std::max(m, std::abs(a.rgba8[i] - b.rgba8[i]));
  return m;
}

Image opaque(Image img) {
  for (size_t i = 3; i < img.rgba8.size(); i += 4) img.rgba8[i] = 255;
  return img;
}

// --- good images: each format decodes to the pixels written -------------

TEST(ImageTest, PngDecodesExactlyWithAlpha) {
  const auto dir = test_dir();
  const Image src = pattern_image(13, 7);
  auto img = load_image(write_png(dir / "a.png", src));
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(img->format, ImageFormat::png);
  EXPECT_FALSE(img->is_float);
  EXPECT_EQ(img->width, 13);
  EXPECT_EQ(img->height, 7);
  EXPECT_EQ(max_delta(*img, src), 0);
}

TEST(ImageTest, BmpDecodesExactly) {
  // The thesis's format: 24-bit BMP, bottom-up rows on disk, top-down here.
  const auto dir = test_dir();
  const Image src = opaque(pattern_image(9, 6));
  auto img = load_image(write_bmp(dir / "a.bmp", src));
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(img->format, ImageFormat::bmp);
  EXPECT_EQ(max_delta(*img, src), 0);
}

TEST(ImageTest, TgaDecodesExactlyRleAndRaw) {
  const auto dir = test_dir();
  const Image src = pattern_image(11, 5);
  for (bool rle : {true, false}) {
    auto img = load_image(write_tga(dir / (rle ? "rle.tga" : "raw.tga"), src, rle));
    ASSERT_TRUE(img) << img.error().message;
    EXPECT_EQ(img->format, ImageFormat::tga);
    EXPECT_EQ(max_delta(*img, src), 0) << "rle " << rle;
  }
}

TEST(ImageTest, JpegDecodesClose) {
  const auto dir = test_dir();
  const Image src = smooth_image(32, 16);
  auto img = load_image(write_jpg(dir / "a.jpg", src, 95));
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(img->format, ImageFormat::jpeg);
  EXPECT_EQ(img->width, 32);
  EXPECT_EQ(img->height, 16);
  EXPECT_LE(max_delta(*img, src), 12);  // lossy at quality 95, smooth ramps
}

TEST(ImageTest, HdrDecodesAsLinearFloat) {
  const auto dir = test_dir();
  Image src = solid_float(8, 4, 0, 0, 0);
  for (size_t i = 0; i < src.rgba32f.size(); i += 4) {
    src.rgba32f[i] = 0.01f * float(i);  // up to ~1.3: radiance above 1 must survive
    src.rgba32f[i + 1] = 3.5f;
    src.rgba32f[i + 2] = 0.25f;
  }
  auto img = load_image(write_hdr(dir / "a.hdr", src));
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(img->format, ImageFormat::hdr);
  ASSERT_TRUE(img->is_float);
  ASSERT_EQ(img->rgba32f.size(), src.rgba32f.size());
  for (size_t i = 0; i < src.rgba32f.size(); ++i) {
    // RGBE keeps 8 mantissa bits against the largest channel: 3.5 / 128.
    EXPECT_NEAR(img->rgba32f[i], src.rgba32f[i], 3.5 / 128 + 1e-6) << "at " << i;
  }
}

TEST(ImageTest, ContentDecidesTheFormatNotTheExtension) {
  const auto dir = test_dir();
  const Image src = smooth_image(16, 16);
  auto jpg = load_image(write_jpg(dir / "really_a_jpeg.png", src));
  ASSERT_TRUE(jpg) << jpg.error().message;
  EXPECT_EQ(jpg->format, ImageFormat::jpeg);
  auto png = load_image(write_png(dir / "really_a_png.bmp", src));
  ASSERT_TRUE(png) << png.error().message;
  EXPECT_EQ(png->format, ImageFormat::png);
  EXPECT_EQ(max_delta(*png, src), 0);
  auto none = load_image(write_png(dir / "no_extension", src));
  ASSERT_TRUE(none) << none.error().message;
  EXPECT_EQ(format_from_extension(dir / "x.JPEG"), ImageFormat::jpeg);
  EXPECT_EQ(format_from_extension(dir / "x.Hdr"), ImageFormat::hdr);
  EXPECT_EQ(format_from_extension(dir / "x.gif"), ImageFormat::unknown);
}

// --- bad images: the error id, and a message naming the file and reason --

void expect_error(const fs::path& path, const std::string& id, const std::string& reason) {
  auto img = load_image(path);
  ASSERT_FALSE(img) << path << " loaded but should fail with " << id;
  EXPECT_EQ(img.error().id, id) << img.error().message;
  EXPECT_NE(img.error().message.find(path.string()), std::string::npos) << img.error().message;
  EXPECT_NE(img.error().message.find(reason), std::string::npos) << "no '" << reason << "' in: " << img.error().message;
}

TEST(ImageTest, MissingFile) { expect_error(test_dir() / "nope.png", "texture.file_missing", "no such file"); }

TEST(ImageTest, DirectoryWhereAFileIsExpected) {
  const auto dir = test_dir();
  fs::create_directories(dir / "folder.png");
  expect_error(dir / "folder.png", "texture.not_a_file", "is a directory");
}

TEST(ImageTest, EmptyFile) {
  const auto dir = test_dir();
  expect_error(write_bytes(dir / "empty.png", {}), "texture.zero_size", "empty (0 bytes)");
}

TEST(ImageTest, BmpHeaderClaimingZeroByZero) {
  const auto dir = test_dir();
  auto bytes = read_bytes(write_bmp(dir / "good.bmp", pattern_image(4, 4)));
  ASSERT_GT(bytes.size(), 30u);
  std::fill(bytes.begin() + 18, bytes.begin() + 26, 0);  // BITMAPINFOHEADER width, height
  expect_error(write_bytes(dir / "zero.bmp", bytes), "texture.zero_size", "claims a size of 0x0");
}

TEST(ImageTest, RleBmpIsUnsupported) {
  const auto dir = test_dir();
  auto bytes = read_bytes(write_bmp(dir / "good.bmp", pattern_image(4, 4)));
  bytes[30] = 1;  // biCompression = BI_RLE8
  expect_error(write_bytes(dir / "rle.bmp", bytes), "texture.unsupported_format", "run-length compressed BMP");
}

TEST(ImageTest, PngHeaderClaimingAnAbsurdSize) {
  const auto dir = test_dir();
  auto bytes = read_bytes(write_png(dir / "good.png", pattern_image(4, 4)));
  bytes[16] = 0, bytes[17] = 1, bytes[18] = 0, bytes[19] = 0;  // IHDR width = 65536
  expect_error(write_bytes(dir / "huge.png", bytes), "texture.too_large", "65536x4");
}

TEST(ImageTest, TruncatedPng) {
  const auto dir = test_dir();
  auto bytes = read_bytes(write_png(dir / "good.png", pattern_image(32, 32)));
  bytes.resize(bytes.size() / 2);
  expect_error(write_bytes(dir / "cut.png", bytes), "texture.truncated", "PNG chunk 'IDAT'");
  // Cut just before IEND: every pixel chunk is there, the end is not.
  auto whole = read_bytes(dir / "good.png");
  whole.resize(whole.size() - 12);
  expect_error(write_bytes(dir / "no_iend.png", whole), "texture.truncated", "before its IEND");
}

TEST(ImageTest, TruncatedJpegBmpTga) {
  // stb_image would decode these with zeros for the missing part: the
  // header probe must catch them.
  const auto dir = test_dir();
  auto jpg = read_bytes(write_jpg(dir / "good.jpg", smooth_image(64, 64)));
  jpg.resize(jpg.size() * 2 / 3);
  expect_error(write_bytes(dir / "cut.jpg", jpg), "texture.truncated", "no end-of-image marker");
  auto bmp = read_bytes(write_bmp(dir / "good.bmp", pattern_image(16, 16)));
  bmp.resize(bmp.size() - 100);
  expect_error(write_bytes(dir / "cut.bmp", bmp), "texture.truncated", "BMP of 16x16 needs");
  auto tga = read_bytes(write_tga(dir / "good.tga", pattern_image(16, 16), true));
  tga.resize(tga.size() / 2);
  expect_error(write_bytes(dir / "cut.tga", tga), "texture.truncated", "run-length TGA of 16x16");
}

TEST(ImageTest, RandomBytesUnderImageNamesAreCorrupt) {
  const auto dir = test_dir();
  unsigned seed = 1;
  for (const char* name : {"noise.png", "noise.jpg", "noise.bmp", "noise.tga", "noise.hdr"})
    expect_error(write_bytes(dir / name, random_bytes(2048, seed++)), "texture.corrupt",
                 "its content is no known image");
}

TEST(ImageTest, ValidStructureWithGarbageDataIsCorrupt) {
  // A PNG whose chunks are intact but whose compressed pixels are noise:
  // the probe passes it, the decoder must refuse it.
  const auto dir = test_dir();
  auto bytes = read_bytes(write_png(dir / "good.png", pattern_image(32, 32)));
  const auto noise = random_bytes(bytes.size(), 7);
  for (size_t i = 41 + 8; i + 12 < bytes.size(); ++i) bytes[i] = noise[i];  // inside the IDAT payload
  // Keep the chunk walk valid: restore the IEND chunk (last 12 bytes).
  const auto good = read_bytes(dir / "good.png");
  std::copy(good.end() - 12, good.end(), bytes.end() - 12);
  expect_error(write_bytes(dir / "garbled.png", bytes), "texture.corrupt", "PNG does not decode");
}

TEST(ImageTest, UnsupportedFormats) {
  const auto dir = test_dir();
  std::vector<unsigned char> gif = {'G', 'I', 'F', '8', '9', 'a', 1, 0, 1, 0, 0, 0, 0};
  expect_error(write_bytes(dir / "anim.gif", gif), "texture.unsupported_format", "a GIF image");
  expect_error(write_bytes(dir / "anim_named.png", gif), "texture.unsupported_format", "a GIF image");
  expect_error(write_text(dir / "notes.png", "this is not an image\n"), "texture.unsupported_format", "a text file");
  expect_error(write_bytes(dir / "blob.dat", random_bytes(512, 3)), "texture.unsupported_format",
               "unknown binary content");
}

TEST(ImageTest, SignatureDetection) {
  auto det = [](std::vector<unsigned char> b) { return detect_image_format(b); };
  EXPECT_EQ(det({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}), ImageFormat::png);
  EXPECT_EQ(det({0xFF, 0xD8, 0xFF, 0xE0}), ImageFormat::jpeg);
  EXPECT_EQ(det({'#', '?', 'R', 'A', 'D', 'I', 'A', 'N', 'C', 'E'}), ImageFormat::hdr);
  EXPECT_EQ(det({'B', 'M', 'X', 'Y', 'Z'}), ImageFormat::unknown);  // "BM" alone is not a BMP
  EXPECT_EQ(det({}), ImageFormat::unknown);
}

// --- panorama -> cube faces -----------------------------------------------

Direction normalized(double x, double y, double z) {
  const double n = std::sqrt(x * x + y * y + z * z);
  return {x / n, y / n, z / n};
}
double dist(const Direction& a, const Direction& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

TEST(EquirectTest, PanoramaConvention) {
  // u = 0.5 looks along -Z, u = 0.75 along +X, u = 0.25 along -X, u = 0 along +Z; v = 0 is up.
  EXPECT_LT(dist(equirect_to_direction(0.5, 0.5), {0, 0, -1}), 1e-12);
  EXPECT_LT(dist(equirect_to_direction(0.75, 0.5), {1, 0, 0}), 1e-12);
  EXPECT_LT(dist(equirect_to_direction(0.25, 0.5), {-1, 0, 0}), 1e-12);
  EXPECT_LT(dist(equirect_to_direction(0.0, 0.5), {0, 0, 1}), 1e-12);
  EXPECT_LT(dist(equirect_to_direction(0.3, 0.0), {0, 1, 0}), 1e-12);
  EXPECT_LT(dist(equirect_to_direction(0.3, 1.0), {0, -1, 0}), 1e-12);
  for (double u = 0.05; u < 1; u += 0.1)
    for (double v = 0.05; v < 1; v += 0.1) {
      double u2, v2;
      direction_to_equirect(equirect_to_direction(u, v), u2, v2);
      EXPECT_NEAR(u2, u, 1e-12);
      EXPECT_NEAR(v2, v, 1e-12);
    }
}

TEST(EquirectTest, FaceDirectionsFollowGlTable819) {
  // Written out from the GL 4.5 spec, table 8.19, independently of the code:
  // face centre, the middle of its left edge (s = 0) and of its top edge (t = 0).
  struct Expect {
    Direction centre, left, top;
  };
  const Expect e[6] = {
      {{1, 0, 0}, normalized(1, 0, 1), normalized(1, 1, 0)},      // +X: sc = -rz, tc = -ry
      {{-1, 0, 0}, normalized(-1, 0, -1), normalized(-1, 1, 0)},  // -X: sc = +rz, tc = -ry
      {{0, 1, 0}, normalized(-1, 1, 0), normalized(0, 1, -1)},    // +Y: sc = +rx, tc = +rz
      {{0, -1, 0}, normalized(-1, -1, 0), normalized(0, -1, 1)},  // -Y: sc = +rx, tc = -rz
      {{0, 0, 1}, normalized(-1, 0, 1), normalized(0, 1, 1)},     // +Z: sc = +rx, tc = -ry
      {{0, 0, -1}, normalized(1, 0, -1), normalized(0, 1, -1)},   // -Z: sc = -rx, tc = -ry
  };
  for (int f = 0; f < 6; ++f) {
    EXPECT_LT(dist(cube_face_direction(f, 0.5, 0.5), e[f].centre), 1e-12) << kCubeFaceAxes[size_t(f)];
    EXPECT_LT(dist(cube_face_direction(f, 0.0, 0.5), e[f].left), 1e-12) << kCubeFaceAxes[size_t(f)];
    EXPECT_LT(dist(cube_face_direction(f, 0.5, 0.0), e[f].top), 1e-12) << kCubeFaceAxes[size_t(f)];
    // And back: the direction selects this face at these coordinates.
    for (double s : {0.1, 0.5, 0.9})
      for (double t : {0.2, 0.7}) {
        const auto c = cube_face_coord(cube_face_direction(f, s, t));
        EXPECT_EQ(c.face, f);
        EXPECT_NEAR(c.s, s, 1e-12);
        EXPECT_NEAR(c.t, t, 1e-12);
      }
  }
}

// Colour of a direction in direction_panorama(): (d + 1)/2.
std::array<double, 3> colour_of(const Direction& d) { return {(d.x + 1) / 2, (d.y + 1) / 2, (d.z + 1) / 2}; }

double texel_error(const Image& face, int i, int j, const Direction& d) {
  const float* p = &face.rgba32f[(size_t(j) * size_t(face.width) + size_t(i)) * 4];
  const auto c = colour_of(d);
  return std::max({std::fabs(double(p[0]) - c[0]), std::fabs(double(p[1]) - c[1]), std::fabs(double(p[2]) - c[2])});
}

TEST(EquirectTest, FacesLookWhereTheGlConventionSays) {
  constexpr int kFace = 32;
  const Image pano = direction_panorama(256, 128);
  const auto faces = equirect_to_cube_faces(pano, kFace);
  const Direction axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    const Image& face = faces[size_t(f)];
    ASSERT_EQ(face.width, kFace);
    ASSERT_EQ(face.height, kFace);
    ASSERT_TRUE(face.is_float);
    // The four centre texels straddle the axis by half a texel (~1.8 deg).
    EXPECT_LT(texel_error(face, kFace / 2, kFace / 2, axes[f]), 0.02) << kCubeFaceAxes[size_t(f)];
    // Every texel has the colour of the direction table 8.19 gives it.
    double worst = 0;
    for (int j = 0; j < kFace; ++j)
      for (int i = 0; i < kFace; ++i)
        worst = std::max(worst, texel_error(face, i, j, cube_face_direction(f, (i + 0.5) / kFace, (j + 0.5) / kFace)));
    // Bilinear on a 256x128 panorama: about half a panorama texel (0.7 deg) of error.
    EXPECT_LT(worst, 0.01) << kCubeFaceAxes[size_t(f)];
  }
}

TEST(EquirectTest, FaceEdgesAreContinuous) {
  // For each border texel, step one texel outward: the direction lands on a
  // neighbouring face; the colour jump across the seam must be no larger
  // than the biggest jump between neighbours inside a face. A flipped or
  // rotated face would jump by O(1).
  constexpr int n = 32;
  const auto faces = equirect_to_cube_faces(direction_panorama(256, 128), n);
  auto texel = [&](int f, int i, int j) { return &faces[size_t(f)].rgba32f[(size_t(j) * n + size_t(i)) * 4]; };
  auto diff = [](const float* a, const float* b) {
    return std::max({std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1]), std::fabs(a[2] - b[2])});
  };
  double inside = 0;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        inside = std::max(inside, double(diff(texel(f, i, j), texel(f, i + 1, j))));
        inside = std::max(inside, double(diff(texel(f, j, i), texel(f, j, i + 1))));
      }
  double seam = 0;
  int crossings = 0;
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < n; ++k) {
      const int border[4][2] = {{0, k}, {n - 1, k}, {k, 0}, {k, n - 1}};
      const double step[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
      for (int e = 0; e < 4; ++e) {
        const double s = (border[e][0] + 0.5 + step[e][0]) / n, t = (border[e][1] + 0.5 + step[e][1]) / n;
        // (s, t) just outside [0,1]^2 of face f: the unnormalised face
        // direction continues across the edge onto the neighbour.
        const auto c = cube_face_coord(cube_face_direction(f, s, t));
        ASSERT_NE(c.face, f);
        const int i = std::clamp(int(c.s * n), 0, n - 1), j = std::clamp(int(c.t * n), 0, n - 1);
        seam = std::max(seam, double(diff(texel(f, border[e][0], border[e][1]), texel(c.face, i, j))));
        ++crossings;
      }
    }
  EXPECT_EQ(crossings, 6 * 4 * n);
  EXPECT_GT(inside, 0.0);
  EXPECT_LE(seam, inside * 1.05) << "seam jump " << seam << " vs in-face " << inside;
  std::printf("[ measured ] largest colour step across face seams %.4f, inside faces %.4f\n", seam, inside);
}

TEST(EquirectTest, EightBitIsDeterministicAndKeepsKind) {
  Image pano = pattern_image(64, 32, false);
  const auto a = equirect_to_cube_faces(pano, 16);
  const auto b = equirect_to_cube_faces(pano, 16);
  for (size_t f = 0; f < 6; ++f) {
    EXPECT_FALSE(a[f].is_float);
    EXPECT_EQ(a[f].rgba8.size(), 16u * 16u * 4u);
    EXPECT_EQ(a[f].rgba8, b[f].rgba8);
  }
  // A constant panorama gives constant faces, exactly.
  for (size_t i = 0; i < pano.rgba8.size(); ++i) pano.rgba8[i] = static_cast<unsigned char>(i % 4 == 3 ? 255 : 77);
  for (const auto& face : equirect_to_cube_faces(pano, 8))
    for (size_t i = 0; i < face.rgba8.size(); ++i) EXPECT_EQ(face.rgba8[i], i % 4 == 3 ? 255 : 77);
}

}  // namespace
}  // namespace marea::test

namespace marea::test {
namespace {

// --- robustness: every prefix of a good file, and byte flips -----------------

TEST(ImageRobustnessTest, EveryPrefixOfAGoodFileIsAnError) {
  // A file cut anywhere is an error, never a half-black image. The id is
  // texture.truncated except for the empty prefix (texture.zero_size).
  const auto dir = test_dir();
  const Image src = pattern_image(12, 10);
  Image hdr = solid_float(12, 10, 0.5f, 2.0f, 0.25f);
  const std::vector<fs::path> goods = {
      write_png(dir / "a.png", src),          write_jpg(dir / "a.jpg", smooth_image(12, 10)),
      write_bmp(dir / "a.bmp", src),          write_tga(dir / "a.tga", src, true),
      write_tga(dir / "raw.tga", src, false), write_hdr(dir / "a.hdr", hdr)};
  for (const auto& good : goods) {
    const auto bytes = read_bytes(good);
    ASSERT_TRUE(load_image(good)) << good;
    int wrong = 0;
    for (size_t n = 0; n < bytes.size(); ++n) {
      auto img = decode_image(std::span(bytes.data(), n), "cut" + good.extension().string());
      const char* expected = n == 0 ? "texture.zero_size" : "texture.truncated";
      if (img || img.error().id != expected) {
        if (++wrong <= 3)
          ADD_FAILURE() << good.filename() << " cut to " << n << " of " << bytes.size()
                        << " bytes: " << (img ? std::string("loaded") : img.error().id + ": " + img.error().message);
      }
    }
    EXPECT_EQ(wrong, 0) << good.filename() << ": " << wrong << " of " << bytes.size() << " prefixes misjudged";
  }
}

TEST(ImageRobustnessTest, ByteFlipsNeverCrash) {
  // Flip random bytes of good files: the result is an image of the header's
  // size or an error with a known id; never a crash (run under ASan too).
  const auto dir = test_dir();
  const Image src = pattern_image(16, 8);
  const std::vector<fs::path> goods = {write_png(dir / "a.png", src), write_jpg(dir / "a.jpg", smooth_image(16, 8)),
                                       write_bmp(dir / "a.bmp", src), write_tga(dir / "a.tga", src, true),
                                       write_hdr(dir / "a.hdr", solid_float(16, 8, 1, 2, 3))};
  const std::vector<std::string> ids = {"texture.zero_size", "texture.too_large", "texture.unsupported_format",
                                        "texture.truncated", "texture.corrupt"};
  std::mt19937 rng(1234);
  int loaded = 0, failed = 0;
  for (const auto& good : goods) {
    const auto bytes = read_bytes(good);
    for (int trial = 0; trial < 400; ++trial) {
      auto b = bytes;
      const int flips = 1 + int(rng() % 4);
      for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<unsigned char>(rng());
      auto img = decode_image(b, "flip" + good.extension().string());
      if (img) {
        ++loaded;
        EXPECT_GT(img->width, 0);
        EXPECT_EQ(img->is_float ? img->rgba32f.size() : img->rgba8.size(),
                  size_t(img->width) * size_t(img->height) * 4);
      } else {
        ++failed;
        EXPECT_NE(std::find(ids.begin(), ids.end(), img.error().id), ids.end()) << img.error().id;
      }
    }
  }
  std::printf("[ measured ] %d damaged files decoded, %d refused\n", loaded, failed);
}

}  // namespace
}  // namespace marea::test
