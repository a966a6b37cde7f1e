// Test images for the image and texture tests, generated at test time with
// stb_image_write into MAREA_TEST_OUTPUT_DIR/textures/<test>/ (one folder
// per test: ctest runs tests in parallel processes), good and bad alike.
#pragma once

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "marea/equirect.hpp"
#include "marea/image.hpp"

namespace marea::test {

namespace fs = std::filesystem;

// A fresh, empty folder for the running test.
inline fs::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path dir =
      fs::path(MAREA_TEST_OUTPUT_DIR) / "textures" / (std::string(info->test_suite_name()) + "." + info->name());
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

// A deterministic RGBA8 pattern: every texel differs from its neighbours in
// every channel, so a flip, shift or swizzle shows. alpha: vary it or 255.
inline Image pattern_image(int w, int h, bool vary_alpha = true, unsigned salt = 0) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgba8.resize(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      unsigned char* p = &img.rgba8[(size_t(y) * size_t(w) + size_t(x)) * 4];
      p[0] = static_cast<unsigned char>((x * 37 + y * 11 + salt * 71) & 255);
      p[1] = static_cast<unsigned char>((x * 5 + y * 67 + salt * 29) & 255);
      p[2] = static_cast<unsigned char>(((x ^ y) * 13 + salt * 53) & 255);
      p[3] = vary_alpha ? static_cast<unsigned char>(255 - ((x + 3 * y) * 7 & 127)) : 255;
    }
  return img;
}

// A smooth RGBA8 image (for lossy JPEG): horizontal and vertical ramps.
inline Image smooth_image(int w, int h) {
  Image img = pattern_image(w, h, false);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      unsigned char* p = &img.rgba8[(size_t(y) * size_t(w) + size_t(x)) * 4];
      p[0] = static_cast<unsigned char>(40 + 160 * x / std::max(1, w - 1));
      p[1] = static_cast<unsigned char>(40 + 160 * y / std::max(1, h - 1));
      p[2] = 128;
    }
  return img;
}

// RGB copy (for BMP and JPEG, which stb writes without alpha).
inline std::vector<unsigned char> rgb_of(const Image& img) {
  std::vector<unsigned char> rgb;
  rgb.reserve(size_t(img.width) * size_t(img.height) * 3);
  for (size_t i = 0; i < img.rgba8.size(); i += 4)
    rgb.insert(rgb.end(), img.rgba8.begin() + long(i), img.rgba8.begin() + long(i) + 3);
  return rgb;
}

inline fs::path write_png(const fs::path& path, const Image& img) {
  EXPECT_TRUE(stbi_write_png(path.string().c_str(), img.width, img.height, 4, img.rgba8.data(), img.width * 4)) << path;
  return path;
}
inline fs::path write_bmp(const fs::path& path, const Image& img) {
  const auto rgb = rgb_of(img);
  EXPECT_TRUE(stbi_write_bmp(path.string().c_str(), img.width, img.height, 3, rgb.data())) << path;
  return path;
}
inline fs::path write_tga(const fs::path& path, const Image& img, bool rle = true) {
  stbi_write_tga_with_rle = rle ? 1 : 0;
  EXPECT_TRUE(stbi_write_tga(path.string().c_str(), img.width, img.height, 4, img.rgba8.data())) << path;
  stbi_write_tga_with_rle = 1;
  return path;
}
inline fs::path write_jpg(const fs::path& path, const Image& img, int quality = 95) {
  const auto rgb = rgb_of(img);
  EXPECT_TRUE(stbi_write_jpg(path.string().c_str(), img.width, img.height, 3, rgb.data(), quality)) << path;
  return path;
}
inline fs::path write_hdr(const fs::path& path, const Image& img) {
  EXPECT_TRUE(img.is_float);
  EXPECT_TRUE(stbi_write_hdr(path.string().c_str(), img.width, img.height, 4, img.rgba32f.data())) << path;
  return path;
}

inline std::vector<unsigned char> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}
inline fs::path write_bytes(const fs::path& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return path;
}
// The bytes of `text` as they are (binary: no CRLF on Windows, where the
// tests also write image headers through here).
inline fs::path write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}
inline std::vector<unsigned char> random_bytes(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<unsigned char> b(n);
  for (auto& c : b) c = static_cast<unsigned char>(rng() & 255);
  return b;
}

// A float panorama whose colour at each texel is (d + 1)/2 for the texel
// centre's direction d (rgb), alpha 1: a lookup's colour says where it looked.
inline Image direction_panorama(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.is_float = true;
  img.rgba32f.resize(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Direction d = equirect_to_direction((x + 0.5) / w, (y + 0.5) / h);
      float* p = &img.rgba32f[(size_t(y) * size_t(w) + size_t(x)) * 4];
      p[0] = static_cast<float>((d.x + 1) / 2);
      p[1] = static_cast<float>((d.y + 1) / 2);
      p[2] = static_cast<float>((d.z + 1) / 2);
      p[3] = 1;
    }
  return img;
}

// A float image of one colour.
inline Image solid_float(int w, int h, float r, float g, float b) {
  Image img;
  img.width = w;
  img.height = h;
  img.is_float = true;
  img.rgba32f.resize(size_t(w) * size_t(h) * 4);
  for (size_t i = 0; i < img.rgba32f.size(); i += 4) {
    img.rgba32f[i] = r;
    img.rgba32f[i + 1] = g;
    img.rgba32f[i + 2] = b;
    img.rgba32f[i + 3] = 1;
  }
  return img;
}

}  // namespace marea::test
