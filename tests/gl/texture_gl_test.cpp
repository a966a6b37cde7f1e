// Textures on the GPU: texels read back equal the source image, storage
// formats and mip chains are what was asked for, cube faces land where the
// GPU's own cube lookup expects them, and every bad image gives a fallback,
// a named error, and leaves the next load working.
#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "gl/gl_test_support.hpp"
#include "marea/gl/texture.hpp"
#include "support/test_images.hpp"

namespace marea::test {
namespace {

using gl::Texture;
using gl::TextureOptions;

GLint level_param(const Texture& t, int level, GLenum name) {
  GLint v = 0;
  glGetTextureLevelParameteriv(t.id(), level, name, &v);
  return v;
}
GLint tex_param(const Texture& t, GLenum name) {
  GLint v = 0;
  glGetTextureParameteriv(t.id(), name, &v);
  return v;
}

// Level 0 of a 2D texture (or one cube face) as RGBA8 / RGBA32F, rows in GL order.
std::vector<unsigned char> read_rgba8(const Texture& t, int face = -1) {
  std::vector<unsigned char> px(size_t(t.width()) * size_t(t.height()) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (face < 0)
    glGetTextureImage(t.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(px.size()), px.data());
  else
    glGetTextureSubImage(t.id(), 0, 0, 0, face, t.width(), t.height(), 1, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(px.size()),
                         px.data());
  return px;
}
std::vector<float> read_rgba32f(const Texture& t, int face = -1) {
  std::vector<float> px(size_t(t.width()) * size_t(t.height()) * 4);
  const auto bytes = GLsizei(px.size() * sizeof(float));
  if (face < 0)
    glGetTextureImage(t.id(), 0, GL_RGBA, GL_FLOAT, bytes, px.data());
  else
    glGetTextureSubImage(t.id(), 0, 0, 0, face, t.width(), t.height(), 1, GL_RGBA, GL_FLOAT, bytes, px.data());
  return px;
}

std::vector<unsigned char> flipped(const Image& img) {
  std::vector<unsigned char> out(img.rgba8.size());
  const size_t row = size_t(img.width) * 4;
  for (int y = 0; y < img.height; ++y)
    std::copy_n(img.rgba8.begin() + long(size_t(img.height - 1 - y) * row), row, out.begin() + long(size_t(y) * row));
  return out;
}

class TextureGLTest : public GLTest {
 protected:
  // A good load after a failure still works (the failure left no state behind).
  void expect_good_load_works() {
    const auto dir = test_dir_ / "after";
    fs::create_directories(dir);
    const Image src = pattern_image(5, 3);
    Texture ok = Texture::load_2d(write_png(dir / "good.png", src), logger(), {.srgb = false, .flip_y = false});
    EXPECT_FALSE(ok.fallback());
    EXPECT_FALSE(ok.error());
    EXPECT_EQ(ok.width(), 5);
    EXPECT_EQ(read_rgba8(ok), src.rgba8);
  }
  // The bad load: fallback, error id, one logged error naming file and reason.
  void expect_bad(const Texture& t, const std::string& id, const std::string& file, const std::string& reason,
                  bool cube = false) {
    EXPECT_TRUE(t.fallback());
    EXPECT_TRUE(t.id() != 0) << "a fallback must be a real texture";
    EXPECT_EQ(t.target(), unsigned(cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D));
    ASSERT_TRUE(t.error());
    EXPECT_EQ(t.error()->id, id) << t.error()->message;
    EXPECT_NE(t.error()->message.find(file), std::string::npos) << t.error()->message;
    EXPECT_NE(t.error()->message.find(reason), std::string::npos) << "no '" << reason << "' in " << t.error()->message;
    EXPECT_TRUE(captured.has(id, file)) << captured.dump();
    EXPECT_TRUE(captured.has(id, reason)) << captured.dump();
    EXPECT_EQ(captured.count_level(LogLevel::error), 1u) << captured.dump();
    expect_good_load_works();
  }
  void SetUp() override {
    GLTest::SetUp();
    test_dir_ = test_dir();
  }
  fs::path test_dir_;
};

// --- 2D -------------------------------------------------------------------

TEST_F(TextureGLTest, PngTexelsReadBackEqualTheSource) {
  const Image src = pattern_image(13, 7);
  const auto path = write_png(test_dir_ / "a.png", src);
  Texture flip = Texture::load_2d(path, logger(), {.srgb = false});
  ASSERT_FALSE(flip.fallback()) << captured.dump();
  EXPECT_EQ(flip.target(), unsigned(GL_TEXTURE_2D));
  EXPECT_EQ(level_param(flip, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA8);
  EXPECT_EQ(read_rgba8(flip), flipped(src));  // bottom row first: (0,0) is bottom-left
  Texture noflip = Texture::load_2d(path, logger(), {.srgb = false, .flip_y = false});
  EXPECT_EQ(read_rgba8(noflip), src.rgba8);
  EXPECT_EQ(captured.count_level(LogLevel::error) + captured.count_level(LogLevel::warning), 0u) << captured.dump();
}

TEST_F(TextureGLTest, BmpAndTgaTexelsReadBackEqualTheSource) {
  Image src = pattern_image(9, 6, false);
  Texture bmp = Texture::load_2d(write_bmp(test_dir_ / "a.bmp", src), logger(), {.srgb = false, .flip_y = false});
  ASSERT_FALSE(bmp.fallback()) << captured.dump();
  EXPECT_EQ(read_rgba8(bmp), src.rgba8);
  Texture tga = Texture::load_2d(write_tga(test_dir_ / "a.tga", src), logger(), {.srgb = false, .flip_y = false});
  ASSERT_FALSE(tga.fallback()) << captured.dump();
  EXPECT_EQ(read_rgba8(tga), src.rgba8);
}

TEST_F(TextureGLTest, MipChainAndStorage) {
  Texture t = Texture::load_2d(write_png(test_dir_ / "a.png", pattern_image(13, 7)), logger());
  // 1 + floor(log2(13)) = 4 levels: 13x7, 6x3, 3x1, 1x1.
  EXPECT_EQ(tex_param(t, GL_TEXTURE_IMMUTABLE_FORMAT), GL_TRUE);
  EXPECT_EQ(tex_param(t, GL_TEXTURE_IMMUTABLE_LEVELS), 4);
  EXPECT_EQ(level_param(t, 3, GL_TEXTURE_WIDTH), 1);
  EXPECT_EQ(level_param(t, 3, GL_TEXTURE_HEIGHT), 1);
  EXPECT_EQ(level_param(t, 1, GL_TEXTURE_WIDTH), 6);
  EXPECT_EQ(level_param(t, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_SRGB8_ALPHA8);  // sRGB by default
  EXPECT_EQ(tex_param(t, GL_TEXTURE_MIN_FILTER), GL_LINEAR_MIPMAP_LINEAR);
  Texture one = Texture::load_2d(test_dir_ / "a.png", logger(), {.mipmaps = false});
  EXPECT_EQ(tex_param(one, GL_TEXTURE_IMMUTABLE_LEVELS), 1);
  EXPECT_EQ(tex_param(one, GL_TEXTURE_MIN_FILTER), GL_LINEAR);
  // A 256x256 image: 9 levels, and the generated 1x1 level is the mean colour of a constant image.
  Image flat = pattern_image(256, 256, false);
  for (size_t i = 0; i < flat.rgba8.size(); ++i) flat.rgba8[i] = i % 4 == 0 ? 200 : (i % 4 == 3 ? 255 : 10);
  Texture big = Texture::load_2d(write_png(test_dir_ / "flat.png", flat), logger(), {.srgb = false});
  EXPECT_EQ(tex_param(big, GL_TEXTURE_IMMUTABLE_LEVELS), 9);
  unsigned char last[4] = {};
  glGetTextureImage(big.id(), 8, GL_RGBA, GL_UNSIGNED_BYTE, 4, last);
  EXPECT_EQ(last[0], 200);
  EXPECT_EQ(last[1], 10);
}

TEST_F(TextureGLTest, AnisotropyIsClampedToTheDriverMaximum) {
  const bool available = epoxy_gl_version() >= 46 || epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic") ||
                         epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic");
  if (!available) GTEST_SKIP() << "no anisotropic filtering in this driver (" << glGetString(GL_RENDERER) << ")";
  GLfloat max_aniso = 0;
  glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max_aniso);
  const auto path = write_png(test_dir_ / "a.png", pattern_image(16, 16));
  for (float asked : {1.0f, 4.0f, 1000.0f}) {
    Texture t = Texture::load_2d(path, logger(), {.max_anisotropy = asked});
    GLfloat got = 0;
    glGetTextureParameterfv(t.id(), GL_TEXTURE_MAX_ANISOTROPY, &got);
    EXPECT_FLOAT_EQ(got, std::min(asked, max_aniso)) << "asked " << asked << ", driver max " << max_aniso;
  }
}

TEST_F(TextureGLTest, HdrIsHalfFloatByDefaultAndFullFloatOnRequest) {
  Image src = solid_float(6, 4, 0, 0, 0);
  for (size_t i = 0; i < src.rgba32f.size(); i += 4) src.rgba32f[i] = 0.5f + float(i), src.rgba32f[i + 1] = 0.125f;
  const auto path = write_hdr(test_dir_ / "a.hdr", src);
  const auto decoded = load_image(path);
  ASSERT_TRUE(decoded);
  Texture half = Texture::load_2d(path, logger(), {.flip_y = false});
  ASSERT_FALSE(half.fallback()) << captured.dump();
  EXPECT_EQ(level_param(half, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA16F);
  const auto h = read_rgba32f(half);
  for (size_t i = 0; i < h.size(); ++i)
    EXPECT_NEAR(h[i], decoded->rgba32f[i], double(std::fabs(decoded->rgba32f[i])) / 1024 + 1e-6)
        << i;  // 11-bit mantissa
  Texture full = Texture::load_2d(path, logger(), {.hdr_float32 = true, .flip_y = false});
  EXPECT_EQ(level_param(full, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA32F);
  EXPECT_EQ(read_rgba32f(full), decoded->rgba32f);
}

TEST_F(TextureGLTest, LoadingLeavesTheUnpackStateAlone) {
  // An engine's PBO binding and row length must survive our upload, and
  // must not garble it.
  GLuint pbo = 0;
  glCreateBuffers(1, &pbo);
  glNamedBufferData(pbo, 64, nullptr, GL_STREAM_DRAW);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
  const Image src = pattern_image(7, 5);
  Texture t = Texture::load_2d(write_png(test_dir_ / "a.png", src), logger(), {.srgb = false, .flip_y = false});
  GLint align = 0, row = 0, bound = 0;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row);
  glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &bound);
  EXPECT_EQ(align, 8);
  EXPECT_EQ(row, 3);
  EXPECT_EQ(GLuint(bound), pbo);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glDeleteBuffers(1, &pbo);
  EXPECT_EQ(read_rgba8(t), src.rgba8);
}

TEST_F(TextureGLTest, ExtensionMismatchLoadsWithAWarning) {
  const Image src = smooth_image(8, 8);
  Texture t = Texture::load_2d(write_jpg(test_dir_ / "photo.png", src), logger());
  EXPECT_FALSE(t.fallback());
  EXPECT_TRUE(captured.has("texture.extension_mismatch", "named PNG but contains JPEG")) << captured.dump();
}

TEST_F(TextureGLTest, Fallback2dIsAVisibleChecker) {
  Texture t = Texture::fallback_2d();
  EXPECT_TRUE(t.fallback());
  EXPECT_FALSE(t.error());
  ASSERT_EQ(t.width(), 64);
  const auto px = read_rgba8(t);
  size_t magenta = 0, black = 0;
  for (size_t i = 0; i < px.size(); i += 4) {
    magenta += px[i] == 255 && px[i + 1] == 0 && px[i + 2] == 255;
    black += px[i] == 0 && px[i + 1] == 0 && px[i + 2] == 0;
  }
  EXPECT_EQ(magenta, 64u * 64u / 2);
  EXPECT_EQ(black, 64u * 64u / 2);
  EXPECT_NE(px[0], px[8 * 4]);  // cells are 8 texels wide
}

// --- bad images, 2D ----------------------------------------------------------

TEST_F(TextureGLTest, BadMissing) {
  const auto p = test_dir_ / "missing.png";
  expect_bad(Texture::load_2d(p, logger()), "texture.file_missing", p.string(), "no such file");
}

TEST_F(TextureGLTest, BadDirectory) {
  const auto p = test_dir_ / "dir.bmp";
  fs::create_directories(p);
  expect_bad(Texture::load_2d(p, logger()), "texture.not_a_file", p.string(), "is a directory");
}

TEST_F(TextureGLTest, BadTruncatedPng) {
  auto bytes = read_bytes(write_png(test_dir_ / "good.png", pattern_image(32, 32)));
  bytes.resize(bytes.size() * 3 / 5);
  const auto p = write_bytes(test_dir_ / "cut.png", bytes);
  expect_bad(Texture::load_2d(p, logger()), "texture.truncated", p.string(), "PNG chunk 'IDAT'");
}

TEST_F(TextureGLTest, BadCorruptRandomBytes) {
  unsigned seed = 11;
  for (const char* name : {"noise.png", "noise.jpg", "noise.bmp"}) {
    captured.entries.clear();
    const auto p = write_bytes(test_dir_ / name, random_bytes(4096, seed++));
    expect_bad(Texture::load_2d(p, logger()), "texture.corrupt", p.string(), "no known image");
  }
}

TEST_F(TextureGLTest, BadEmptyFile) {
  const auto p = write_bytes(test_dir_ / "empty.jpg", {});
  expect_bad(Texture::load_2d(p, logger()), "texture.zero_size", p.string(), "empty");
}

TEST_F(TextureGLTest, BadBmpClaimingZeroByZero) {
  auto bytes = read_bytes(write_bmp(test_dir_ / "good.bmp", pattern_image(4, 4)));
  std::fill(bytes.begin() + 18, bytes.begin() + 26, 0);
  const auto p = write_bytes(test_dir_ / "zero.bmp", bytes);
  expect_bad(Texture::load_2d(p, logger()), "texture.zero_size", p.string(), "0x0");
}

TEST_F(TextureGLTest, BadUnsupportedGifAndText) {
  const auto gif = write_bytes(test_dir_ / "a.gif", {'G', 'I', 'F', '8', '7', 'a', 2, 0, 2, 0, 0, 0, 0});
  expect_bad(Texture::load_2d(gif, logger()), "texture.unsupported_format", gif.string(), "GIF");
  captured.entries.clear();
  const auto txt = write_text(test_dir_ / "readme.png", "# not an image\nhello\n");
  expect_bad(Texture::load_2d(txt, logger()), "texture.unsupported_format", txt.string(), "text file");
}

// --- cubemaps from six faces -----------------------------------------------

// Six 8-bit faces, each a different pattern (salt = face index).
std::array<fs::path, 6> write_faces(const fs::path& dir, int size, const char* ext = ".png") {
  std::array<fs::path, 6> paths;
  for (size_t f = 0; f < 6; ++f) {
    paths[f] = dir / (std::string(kCubeFaceNames[f]) + ext);
    const Image img = pattern_image(size, size, false, unsigned(f) + 1);
    if (std::string(ext) == ".bmp")
      write_bmp(paths[f], img);
    else if (std::string(ext) == ".tga")
      write_tga(paths[f], img);
    else
      write_png(paths[f], img);
  }
  return paths;
}

TEST_F(TextureGLTest, CubemapFacesReadBackInGlOrder) {
  const auto paths = write_faces(test_dir_, 16);
  Texture cube = Texture::load_cubemap(paths, logger(), {.srgb = false});
  ASSERT_FALSE(cube.fallback()) << captured.dump();
  EXPECT_EQ(cube.target(), unsigned(GL_TEXTURE_CUBE_MAP));
  EXPECT_EQ(cube.width(), 16);
  EXPECT_EQ(tex_param(cube, GL_TEXTURE_IMMUTABLE_LEVELS), 5);
  EXPECT_EQ(tex_param(cube, GL_TEXTURE_WRAP_S), GL_CLAMP_TO_EDGE);
  if (epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic")) {
    GLfloat aniso = 0;  // cube maps get none (see set_sampling in texture.cpp)
    glGetTextureParameterfv(cube.id(), GL_TEXTURE_MAX_ANISOTROPY, &aniso);
    EXPECT_EQ(aniso, 1.0f);
  }
  for (int f = 0; f < 6; ++f)
    EXPECT_EQ(read_rgba8(cube, f), pattern_image(16, 16, false, unsigned(f) + 1).rgba8) << kCubeFaceAxes[size_t(f)];
}

TEST_F(TextureGLTest, BadCubeFaceNotSquare) {
  auto paths = write_faces(test_dir_, 16);
  write_png(paths[1], pattern_image(16, 8));
  expect_bad(Texture::load_cubemap(paths, logger()), "texture.cube_face_not_square", paths[1].string(),
             "not square (16x8)", true);
}

TEST_F(TextureGLTest, BadCubeFaceSizesMismatch) {
  auto paths = write_faces(test_dir_, 16);
  write_png(paths[3], pattern_image(8, 8));
  expect_bad(Texture::load_cubemap(paths, logger()), "texture.cube_face_mismatch", paths[3].string(),
             "is 8x8 but face +X", true);
}

TEST_F(TextureGLTest, BadCubeFaceKindsMismatch) {
  auto paths = write_faces(test_dir_, 8);
  paths[4] = write_hdr(test_dir_ / "pz.hdr", solid_float(8, 8, 1, 2, 3));
  expect_bad(Texture::load_cubemap(paths, logger()), "texture.cube_face_mismatch", paths[4].string(),
             "HDR (float) but face +X", true);
}

TEST_F(TextureGLTest, BadCubeFaceCorruptNamesTheFace) {
  auto paths = write_faces(test_dir_, 8);
  write_bytes(paths[3], random_bytes(1000, 5));
  expect_bad(Texture::load_cubemap(paths, logger()), "texture.corrupt", paths[3].string(), "cubemap face -Y (ny)",
             true);
}

TEST_F(TextureGLTest, BadGeneratedEmptyImages) {
  expect_bad(Texture::from_image(Image{}, "generated", logger()), "texture.zero_size", "generated", "size 0x0");
  captured.entries.clear();
  std::array<Image, 6> faces;
  for (auto& f : faces) f = solid_float(4, 4, 1, 1, 1);
  faces[2] = Image{};
  expect_bad(Texture::cubemap_from_images(faces, {"a", "b", "c", "d", "e", "f"}, logger()), "texture.zero_size",
             "cubemap face +Y (py) 'c'", "size 0x0", true);
}

TEST_F(TextureGLTest, FallbackCubemapIsGreyMagenta) {
  Texture cube = Texture::fallback_cubemap();
  EXPECT_TRUE(cube.fallback());
  EXPECT_EQ(cube.target(), unsigned(GL_TEXTURE_CUBE_MAP));
  for (int f = 0; f < 6; ++f) {
    const auto px = read_rgba8(cube, f);
    size_t grey = 0, magenta = 0;
    for (size_t i = 0; i < px.size(); i += 4) {
      grey += px[i] == 128 && px[i + 1] == 128 && px[i + 2] == 128;
      magenta += px[i] == 255 && px[i + 1] == 0 && px[i + 2] == 255;
    }
    EXPECT_EQ(grey, px.size() / 8);
    EXPECT_EQ(magenta, px.size() / 8);
  }
}

// --- environments ------------------------------------------------------------

TEST_F(TextureGLTest, EnvironmentFolderWithMixedExtensions) {
  const char* exts[6] = {".png", ".bmp", ".tga", ".PNG", ".jpg", ".png"};
  for (size_t f = 0; f < 6; ++f) {
    const auto p = test_dir_ / (std::string(kCubeFaceNames[f]) + exts[f]);
    const Image img = smooth_image(16, 16);
    if (f == 1)
      write_bmp(p, img);
    else if (f == 2)
      write_tga(p, img);
    else if (f == 4)
      write_jpg(p, img);
    else
      write_png(p, img);
  }
  write_text(test_dir_ / "README.txt", "six faces");
  Texture env = Texture::load_environment(test_dir_, logger());
  EXPECT_FALSE(env.fallback()) << captured.dump();
  EXPECT_EQ(env.target(), unsigned(GL_TEXTURE_CUBE_MAP));
  EXPECT_EQ(env.width(), 16);
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
}

TEST_F(TextureGLTest, EnvironmentFolderResolvesAmbiguousFacesByPriority) {
  write_faces(test_dir_, 8);
  write_bmp(test_dir_ / "px.bmp", pattern_image(8, 8));
  Texture env = Texture::load_environment(test_dir_, logger());
  EXPECT_FALSE(env.fallback()) << captured.dump();
  EXPECT_TRUE(captured.has("texture.cube_face_ambiguous", "using 'px.png'")) << captured.dump();
}

TEST_F(TextureGLTest, BadEnvironmentFolderMissingAFace) {
  const auto paths = write_faces(test_dir_, 8);
  fs::remove(paths[5]);
  expect_bad(Texture::load_environment(test_dir_, logger()), "texture.cube_face_missing", test_dir_.string(),
             "no file for face nz (-Z)", true);
}

TEST_F(TextureGLTest, BadEnvironmentMissingPath) {
  const auto p = test_dir_ / "no_such_sky.hdr";
  expect_bad(Texture::load_environment(p, logger()), "texture.file_missing", p.string(), "no such file", true);
}

TEST_F(TextureGLTest, BadTruncatedHdrPanoramaFallsBackInsteadOfHanging) {
  // stb_image alone never returns on this file (a run length of 0 past the end).
  auto bytes = read_bytes(write_hdr(test_dir_ / "good.hdr", direction_panorama(64, 32)));
  bytes.resize(bytes.size() / 2);
  const auto p = write_bytes(test_dir_ / "cut.hdr", bytes);
  expect_bad(Texture::load_environment(p, logger(), 16), "texture.truncated", p.string(), "Radiance HDR of 64x32 ends",
             true);
}

TEST_F(TextureGLTest, BadEquirectFaceSize) {
  const auto p = write_hdr(test_dir_ / "pano.hdr", direction_panorama(32, 16));
  expect_bad(Texture::load_equirect_cubemap(p, 0, logger()), "texture.invalid_parameter", p.string(), "face size 0",
             true);
}

TEST_F(TextureGLTest, EquirectNotTwoToOneWarnsAndConverts) {
  const auto p = write_png(test_dir_ / "pano.png", pattern_image(48, 32, false));
  Texture env = Texture::load_environment(p, logger(), 8);
  EXPECT_FALSE(env.fallback()) << captured.dump();
  EXPECT_EQ(env.width(), 8);
  EXPECT_EQ(level_param(env, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_SRGB8_ALPHA8);
  EXPECT_TRUE(captured.has("texture.equirect_aspect", "48x32 is not 2:1")) << captured.dump();
}

// --- the GPU's own cube lookup agrees with our face layout -------------------

// Samples `cube` at each direction with textureLod(samplerCube, d, 0) in a
// compute shader; returns the RGBA results.
std::vector<float> sample_on_gpu(const Texture& cube, const std::vector<Direction>& dirs) {
  static const char* kSource = R"(#version 450
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Dirs { vec4 dirs[]; };
layout(std430, binding = 1) writeonly buffer Out { vec4 colours[]; };
layout(binding = 0) uniform samplerCube u_cube;
uniform uint u_count;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < u_count) colours[i] = textureLod(u_cube, dirs[i].xyz, 0.0);
})";
  GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
  glShaderSource(shader, 1, &kSource, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  EXPECT_TRUE(ok);
  GLuint program = glCreateProgram();
  glAttachShader(program, shader);
  glLinkProgram(program);
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  EXPECT_TRUE(ok);
  std::vector<float> in;
  for (const auto& d : dirs) in.insert(in.end(), {float(d.x), float(d.y), float(d.z), 0.0f});
  std::vector<float> out(in.size(), -1.0f);
  GLuint buffers[2];
  glCreateBuffers(2, buffers);
  glNamedBufferData(buffers[0], GLsizeiptr(in.size() * sizeof(float)), in.data(), GL_STATIC_DRAW);
  glNamedBufferData(buffers[1], GLsizeiptr(out.size() * sizeof(float)), nullptr, GL_STATIC_READ);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers[0]);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers[1]);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  glBindTextureUnit(0, cube.id());
  glUseProgram(program);
  glUniform1ui(glGetUniformLocation(program, "u_count"), GLuint(dirs.size()));
  glDispatchCompute(GLuint((dirs.size() + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(buffers[1], 0, GLsizeiptr(out.size() * sizeof(float)), out.data());
  glUseProgram(0);
  glBindTextureUnit(0, 0);
  glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, 0);
  glDeleteBuffers(2, buffers);
  glDeleteProgram(program);
  glDeleteShader(shader);
  return out;
}

TEST_F(TextureGLTest, GpuLookupOfSixFacesMatchesTable819) {
  // Faces encode (s, t, face) in RGB; the GPU's lookup at
  // cube_face_direction(f, s, t) must return that colour: our upload order
  // and row order are the ones the hardware's face selection expects.
  constexpr int n = 32;
  std::array<Image, 6> faces;
  std::array<std::string, 6> names;
  for (int f = 0; f < 6; ++f) {
    faces[size_t(f)] = solid_float(n, n, 0, 0, 0);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        float* p = &faces[size_t(f)].rgba32f[(size_t(j) * n + size_t(i)) * 4];
        p[0] = (i + 0.5f) / n, p[1] = (j + 0.5f) / n, p[2] = float(f) / 8;
      }
    names[size_t(f)] = kCubeFaceNames[size_t(f)];
  }
  Texture cube = Texture::cubemap_from_images(faces, names, logger(), {.mipmaps = false, .hdr_float32 = true});
  ASSERT_FALSE(cube.fallback()) << captured.dump();
  std::vector<Direction> dirs;
  std::vector<std::array<double, 3>> expect;
  for (int f = 0; f < 6; ++f)
    for (double s : {0.2, 0.5, 0.8})
      for (double t : {0.1, 0.5, 0.75}) {
        dirs.push_back(cube_face_direction(f, s, t));
        expect.push_back({s, t, f / 8.0});
      }
  const auto got = sample_on_gpu(cube, dirs);
  for (size_t k = 0; k < dirs.size(); ++k)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[k * 4 + size_t(c)], expect[k][size_t(c)], 1e-3)
          << "face " << kCubeFaceAxes[size_t(k / 9)] << " sample " << k << " channel " << c;
}

TEST_F(TextureGLTest, GpuLookupOfConvertedPanoramaReturnsThePanoramaColour) {
  // A panorama coloured by direction, converted, then sampled by the GPU in
  // 300 directions: each lookup must return (d + 1)/2 for its own d.
  const auto p = write_hdr(test_dir_ / "directions.hdr", direction_panorama(256, 128));
  Texture cube = Texture::load_equirect_cubemap(p, 64, logger(), {});
  ASSERT_FALSE(cube.fallback()) << captured.dump();
  EXPECT_EQ(level_param(cube, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_RGBA16F);
  std::mt19937 rng(42);
  std::normal_distribution<double> g;
  std::vector<Direction> dirs = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  while (dirs.size() < 300) {
    const double x = g(rng), y = g(rng), z = g(rng), r = std::sqrt(x * x + y * y + z * z);
    dirs.push_back({x / r, y / r, z / r});
  }
  const auto got = sample_on_gpu(cube, dirs);
  double worst = 0;
  for (size_t k = 0; k < dirs.size(); ++k) {
    const double e[3] = {(dirs[k].x + 1) / 2, (dirs[k].y + 1) / 2, (dirs[k].z + 1) / 2};
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(double(got[k * 4 + size_t(c)]) - e[c]));
  }
  // RGBE (1/256 of the largest channel), half floats, bilinear over 64^2 faces.
  EXPECT_LT(worst, 0.02) << "worst channel error over " << dirs.size() << " directions";
  RecordProperty("worst_channel_error", std::to_string(worst));
  std::printf("[ measured ] GPU lookup of converted panorama: worst channel error %.4f over %zu directions\n", worst,
              dirs.size());
}

}  // namespace
}  // namespace marea::test
