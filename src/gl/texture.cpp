// Textures on the GPU: immutable storage (glTextureStorage2D, DSA), sRGB or
// linear 8-bit, RGBA16F/32F for HDR, mipmaps, anisotropic filtering, and the
// visible fallbacks that stand in for any image that fails to load.
#include <epoxy/gl.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <cctype>
#include <string>
#include <system_error>
#include <vector>

#include "marea/gl/texture.hpp"
#include "unpack_state.hpp"

namespace marea::gl {
namespace {

using detail::UnpackState;

// Full mip chain length for a w x h base level: 1 + floor(log2(max(w, h))).
GLsizei mip_levels(int w, int h, bool mipmaps) {
  if (!mipmaps) return 1;
  return static_cast<GLsizei>(std::bit_width(static_cast<unsigned>(std::max(w, h))));
}

GLint gl_int(GLenum name) {
  GLint v = 0;
  glGetIntegerv(name, &v);
  return v;
}

bool has_anisotropy() {
  // Core in GL 4.6 (ARB_texture_filter_anisotropic); an extension before.
  return epoxy_gl_version() >= 46 || epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic") ||
         epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic");
}

void set_sampling(GLuint tex, GLenum target, GLsizei levels, const TextureOptions& o) {
  const GLint wrap = target == GL_TEXTURE_CUBE_MAP ? GL_CLAMP_TO_EDGE : GL_REPEAT;
  glTextureParameteri(tex, GL_TEXTURE_WRAP_S, wrap);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_T, wrap);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_R, wrap);
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Anisotropy serves 2D surfaces seen at grazing angles. Cube maps are
  // looked up by direction and do not get it: besides, Mesa 22.3 llvmpipe
  // returns wrong texels (errors up to 0.13 measured) for anisotropic cube
  // lookups with an explicit LOD.
  if (target == GL_TEXTURE_2D && o.max_anisotropy > 1 && levels > 1 && has_anisotropy()) {
    GLfloat max_aniso = 1;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &max_aniso);
    glTextureParameterf(tex, GL_TEXTURE_MAX_ANISOTROPY, std::clamp(o.max_anisotropy, 1.0f, max_aniso));
  }
}

GLenum internal_format(const Image& image, const TextureOptions& o) {
  if (image.is_float) return o.hdr_float32 ? GL_RGBA32F : GL_RGBA16F;
  return o.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
}

void warn_extension(const Logger& log, const std::filesystem::path& path, const Image& image) {
  const ImageFormat named = format_from_extension(path);
  if (named != ImageFormat::unknown && named != image.format)
    log.warning("texture.extension_mismatch", "image '" + path.string() + "': named " + to_string(named) +
                                                  " but contains " + to_string(image.format) + "; loaded as " +
                                                  to_string(image.format));
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A checker of two RGBA colours, `cell` texels wide, as one RGBA8 face.
std::vector<unsigned char> checker(int size, int cell, std::array<unsigned char, 4> a, std::array<unsigned char, 4> b) {
  std::vector<unsigned char> px(size_t(size) * size_t(size) * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const auto& c = ((x / cell + y / cell) % 2 == 0) ? a : b;
      std::copy(c.begin(), c.end(), px.begin() + (ptrdiff_t(y) * size + x) * 4);
    }
  return px;
}

GlObject create_texture(GLenum target) {
  GLuint id = 0;
  glCreateTextures(target, 1, &id);
  return GlObject(id, GlObjectKind::texture);
}

constexpr int kFallback2dSize = 64, kFallback2dCell = 8;
constexpr int kFallbackCubeSize = 16, kFallbackCubeCell = 4;

GlObject fallback_2d_object() {
  // Magenta/black: the colour nobody paints on purpose.
  const auto px = checker(kFallback2dSize, kFallback2dCell, {255, 0, 255, 255}, {0, 0, 0, 255});
  GlObject tex = create_texture(GL_TEXTURE_2D);
  glTextureStorage2D(tex.id(), 1, GL_RGBA8, kFallback2dSize, kFallback2dSize);
  {
    UnpackState unpack;
    glTextureSubImage2D(tex.id(), 0, 0, 0, kFallback2dSize, kFallback2dSize, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);
  return tex;
}

GlObject fallback_cube_object() {
  // Grey/magenta on every face: an environment that is plainly not a sky,
  // but dim enough not to blow out a reflection.
  const auto px = checker(kFallbackCubeSize, kFallbackCubeCell, {128, 128, 128, 255}, {255, 0, 255, 255});
  GlObject tex = create_texture(GL_TEXTURE_CUBE_MAP);
  glTextureStorage2D(tex.id(), 1, GL_RGBA8, kFallbackCubeSize, kFallbackCubeSize);
  {
    UnpackState unpack;
    for (int f = 0; f < 6; ++f)
      glTextureSubImage3D(tex.id(), 0, 0, 0, f, kFallbackCubeSize, kFallbackCubeSize, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                          px.data());
  }
  glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTextureParameteri(tex.id(), w, GL_CLAMP_TO_EDGE);
  return tex;
}

// Logs the error and hands back the fallback carrying it.
Texture failed(const Logger& log, Error error, bool cube) {
  log.error(error.id, error.message);
  if (cube)
    return Texture(fallback_cube_object(), GL_TEXTURE_CUBE_MAP, kFallbackCubeSize, kFallbackCubeSize, true,
                   std::move(error));
  return Texture(fallback_2d_object(), GL_TEXTURE_2D, kFallback2dSize, kFallback2dSize, true, std::move(error));
}

const char* kind_of(const Image& image) { return image.is_float ? "HDR (float)" : "8-bit"; }

}  // namespace

Texture::Texture(GlObject object, unsigned target, int width, int height, bool fallback, std::optional<Error> error)
    : object_(std::move(object)),
      target_(target),
      width_(width),
      height_(height),
      fallback_(fallback),
      error_(std::move(error)) {}

Texture Texture::fallback_2d() {
  return Texture(fallback_2d_object(), GL_TEXTURE_2D, kFallback2dSize, kFallback2dSize, true, std::nullopt);
}

Texture Texture::fallback_cubemap() {
  return Texture(fallback_cube_object(), GL_TEXTURE_CUBE_MAP, kFallbackCubeSize, kFallbackCubeSize, true, std::nullopt);
}

Texture Texture::from_image(const Image& image, const std::string& name, const Logger& log,
                            const TextureOptions& options) {
  if (image.width <= 0 || image.height <= 0)
    return failed(log,
                  Error{"texture.zero_size", "image '" + name + "': size " + std::to_string(image.width) + "x" +
                                                 std::to_string(image.height)},
                  false);
  assert((image.is_float ? image.rgba32f.size() : image.rgba8.size()) ==
             size_t(image.width) * size_t(image.height) * 4 &&
         "Texture::from_image: pixel vector does not hold width*height*4 values");
  const int max_size = gl_int(GL_MAX_TEXTURE_SIZE);
  if (image.width > max_size || image.height > max_size)
    return failed(log,
                  Error{"texture.too_large", "image '" + name + "': " + std::to_string(image.width) + "x" +
                                                 std::to_string(image.height) + " exceeds GL_MAX_TEXTURE_SIZE " +
                                                 std::to_string(max_size)},
                  false);
  const GLsizei levels = mip_levels(image.width, image.height, options.mipmaps);
  GlObject tex = create_texture(GL_TEXTURE_2D);
  glTextureStorage2D(tex.id(), levels, internal_format(image, options), image.width, image.height);
  {
    // Image rows run top to bottom; GL's t = 0 is the first row uploaded.
    // flip_y uploads the bottom row first so that (0,0) is bottom-left.
    UnpackState unpack;
    const size_t row = size_t(image.width) * 4;
    const GLenum type = image.is_float ? GL_FLOAT : GL_UNSIGNED_BYTE;
    for (int y = 0; y < image.height; ++y) {
      const size_t src = size_t(options.flip_y ? image.height - 1 - y : y) * row;
      const void* p = image.is_float ? static_cast<const void*>(image.rgba32f.data() + src)
                                     : static_cast<const void*>(image.rgba8.data() + src);
      glTextureSubImage2D(tex.id(), 0, 0, y, image.width, 1, GL_RGBA, type, p);
    }
  }
  if (levels > 1) glGenerateTextureMipmap(tex.id());
  set_sampling(tex.id(), GL_TEXTURE_2D, levels, options);
  log.debug("texture.loaded", "image '" + name + "': " + std::to_string(image.width) + "x" +
                                  std::to_string(image.height) + " " + kind_of(image) + ", " + std::to_string(levels) +
                                  " mip levels");
  return Texture(std::move(tex), GL_TEXTURE_2D, image.width, image.height, false, std::nullopt);
}

Texture Texture::load_2d(const std::filesystem::path& path, const Logger& log, const TextureOptions& options) {
  Result<Image> image = load_image(path);
  if (!image) return failed(log, image.error(), false);
  warn_extension(log, path, *image);
  return from_image(*image, path.string(), log, options);
}

Texture Texture::cubemap_from_images(const std::array<Image, 6>& faces, const std::array<std::string, 6>& names,
                                     const Logger& log, const TextureOptions& options) {
  // Every face square, of the first face's size and kind.
  const Image& first = faces[0];
  for (size_t f = 0; f < 6; ++f) {
    const Image& face = faces[f];
    const std::string who =
        std::string("cubemap face ") + kCubeFaceAxes[f] + " (" + kCubeFaceNames[f] + ") '" + names[f] + "'";
    const std::string size = std::to_string(face.width) + "x" + std::to_string(face.height);
    if (face.width <= 0 || face.height <= 0)
      return failed(log, Error{"texture.zero_size", who + ": size " + size}, true);
    assert((face.is_float ? face.rgba32f.size() : face.rgba8.size()) == size_t(face.width) * size_t(face.height) * 4 &&
           "Texture::cubemap_from_images: pixel vector does not hold width*height*4 values");
    if (face.width != face.height)
      return failed(
          log, Error{"texture.cube_face_not_square", who + ": not square (" + size + "); cube faces must be square"},
          true);
    if (face.width != first.width)
      return failed(log,
                    Error{"texture.cube_face_mismatch",
                          who + ": is " + size + " but face +X '" + names[0] + "' is " + std::to_string(first.width) +
                              "x" + std::to_string(first.height) + "; all six faces must have one size"},
                    true);
    if (face.is_float != first.is_float)
      return failed(
          log,
          Error{"texture.cube_face_mismatch", who + ": is " + kind_of(face) + " but face +X '" + names[0] + "' is " +
                                                  kind_of(first) + "; all six faces must be of one kind"},
          true);
  }
  const int max_size = gl_int(GL_MAX_CUBE_MAP_TEXTURE_SIZE);
  if (first.width > max_size)
    return failed(log,
                  Error{"texture.too_large", "cubemap face +X '" + names[0] + "': " + std::to_string(first.width) +
                                                 " exceeds GL_MAX_CUBE_MAP_TEXTURE_SIZE " + std::to_string(max_size)},
                  true);
  const GLsizei levels = mip_levels(first.width, first.width, options.mipmaps);
  GlObject tex = create_texture(GL_TEXTURE_CUBE_MAP);
  glTextureStorage2D(tex.id(), levels, internal_format(first, options), first.width, first.width);
  {
    // Layer f of a DSA cube map is face GL_TEXTURE_CUBE_MAP_POSITIVE_X + f;
    // face rows go top row first (table 8.19: t = 0 is the top for side faces).
    UnpackState unpack;
    for (int f = 0; f < 6; ++f) {
      const Image& face = faces[size_t(f)];
      const void* p =
          face.is_float ? static_cast<const void*>(face.rgba32f.data()) : static_cast<const void*>(face.rgba8.data());
      glTextureSubImage3D(tex.id(), 0, 0, 0, f, face.width, face.width, 1, GL_RGBA,
                          face.is_float ? GL_FLOAT : GL_UNSIGNED_BYTE, p);
    }
  }
  if (levels > 1) glGenerateTextureMipmap(tex.id());
  set_sampling(tex.id(), GL_TEXTURE_CUBE_MAP, levels, options);
  log.debug("texture.loaded", "cubemap from '" + names[0] + "' and 5 more faces: " + std::to_string(first.width) +
                                  "^2 " + kind_of(first) + ", " + std::to_string(levels) + " mip levels");
  return Texture(std::move(tex), GL_TEXTURE_CUBE_MAP, first.width, first.width, false, std::nullopt);
}

Texture Texture::load_cubemap(const std::array<std::filesystem::path, 6>& faces, const Logger& log,
                              const TextureOptions& options) {
  std::array<Image, 6> images;
  std::array<std::string, 6> names;
  for (size_t f = 0; f < 6; ++f) {
    names[f] = faces[f].string();
    Result<Image> image = load_image(faces[f]);
    if (!image) {
      const Error& e = image.error();
      return failed(
          log,
          Error{e.id, std::string("cubemap face ") + kCubeFaceAxes[f] + " (" + kCubeFaceNames[f] + "): " + e.message},
          true);
    }
    warn_extension(log, faces[f], *image);
    images[f] = std::move(*image);
  }
  return cubemap_from_images(images, names, log, options);
}

Texture Texture::load_equirect_cubemap(const std::filesystem::path& path, int face_size, const Logger& log,
                                       const TextureOptions& options) {
  if (face_size < 1 || face_size > kMaxImageSize)
    return failed(
        log,
        Error{"texture.invalid_parameter", "panorama '" + path.string() + "': face size " + std::to_string(face_size) +
                                               " is outside 1.." + std::to_string(kMaxImageSize)},
        true);
  Result<Image> image = load_image(path);
  if (!image) return failed(log, image.error(), true);
  warn_extension(log, path, *image);
  if (image->width != 2 * image->height)
    log.warning("texture.equirect_aspect", "panorama '" + path.string() + "': " + std::to_string(image->width) + "x" +
                                               std::to_string(image->height) +
                                               " is not 2:1; converted anyway, expect stretching");
  const std::array<Image, 6> faces = equirect_to_cube_faces(*image, face_size);
  std::array<std::string, 6> names;
  for (size_t f = 0; f < 6; ++f) names[f] = path.string() + " [" + kCubeFaceAxes[f] + "]";
  return cubemap_from_images(faces, names, log, options);
}

Texture Texture::load_environment(const std::filesystem::path& path, const Logger& log, int face_size) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    return failed(log, Error{"texture.file_missing", "environment '" + path.string() + "': no such file or folder"},
                  true);
  if (std::filesystem::is_regular_file(status)) return load_equirect_cubemap(path, face_size, log);
  if (!std::filesystem::is_directory(status))
    return failed(log,
                  Error{"texture.not_a_file",
                        "environment '" + path.string() + "': neither a panorama file nor a folder of six faces"},
                  true);

  // A folder: find <face>.<ext> for each face, any supported extension, any case.
  static constexpr std::array<const char*, 6> kExtensions = {".hdr", ".png", ".tga", ".bmp", ".jpg", ".jpeg"};
  std::array<std::vector<std::filesystem::path>, 6> found;
  for (auto it = std::filesystem::directory_iterator(path, ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec)) {
    const std::filesystem::path& p = it->path();
    const std::string stem = lower(p.stem().string()), ext = lower(p.extension().string());
    for (size_t f = 0; f < 6; ++f)
      if (stem == kCubeFaceNames[f] && std::find_if(kExtensions.begin(), kExtensions.end(),
                                                    [&](const char* e) { return ext == e; }) != kExtensions.end())
        found[f].push_back(p);
  }
  if (ec)
    return failed(log, Error{"texture.read_failed", "environment folder '" + path.string() + "': " + ec.message()},
                  true);
  std::string missing;
  std::array<std::filesystem::path, 6> faces;
  for (size_t f = 0; f < 6; ++f) {
    if (found[f].empty()) {
      missing += std::string(missing.empty() ? "" : ", ") + kCubeFaceNames[f] + " (" + kCubeFaceAxes[f] + ")";
      continue;
    }
    // Deterministic choice among candidates: extension priority, then name.
    auto rank = [&](const std::filesystem::path& p) {
      const std::string ext = lower(p.extension().string());
      return std::find_if(kExtensions.begin(), kExtensions.end(), [&](const char* e) { return ext == e; }) -
             kExtensions.begin();
    };
    std::sort(found[f].begin(), found[f].end(), [&](const auto& a, const auto& b) {
      return rank(a) != rank(b) ? rank(a) < rank(b) : a.filename() < b.filename();
    });
    faces[f] = found[f].front();
    if (found[f].size() > 1)
      log.warning("texture.cube_face_ambiguous", "environment folder '" + path.string() + "': several files for face " +
                                                     kCubeFaceNames[f] + "; using '" + faces[f].filename().string() +
                                                     "'");
  }
  if (!missing.empty())
    return failed(log,
                  Error{"texture.cube_face_missing",
                        "environment folder '" + path.string() + "': no file for face " + missing +
                            "; expected px nx py ny pz nz with extension .hdr .png .tga .bmp .jpg or .jpeg"},
                  true);
  return load_cubemap(faces, log);
}

}  // namespace marea::gl
