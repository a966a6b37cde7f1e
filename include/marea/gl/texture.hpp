// marea/gl/texture.hpp -- 2D textures and cubemaps from image files (the
// thesis's CTextura): BMP, PNG, JPG, TGA, HDR; cubemaps from six faces or
// from an equirectangular panorama; mipmaps and anisotropic filtering.
//
// What it does NOT do: no streaming, no compressed formats (KTX/DDS/BCn),
// no GIF/PSD/EXR input, no sampler objects (filtering is set on the texture),
// and it never changes global GL state (GL_TEXTURE_CUBE_MAP_SEAMLESS is the
// renderer's to enable).
//
// Bad images -- missing, a directory, unreadable, empty, truncated, corrupt,
// zero-sized, absurdly large, of an unsupported format, non-square or
// mismatched cube faces, a folder missing a face -- never crash: the load
// functions log one error ("texture.*", naming the file and the reason) and
// return a visible fallback texture (a magenta/black checker for 2D, a
// grey/magenta checker cubemap) with fallback() true and error() set. The
// full list of ids is in docs/textures.md.
//
// Formats are recognised by content signature; the file extension is only a
// hint (a .png that is really a JPEG loads, with a "texture.extension_mismatch"
// warning; a text file named .png is "texture.unsupported_format").
//
// Orientation:
//   * 2D: rows are uploaded bottom-up by default (TextureOptions::flip_y), so
//     texture coordinate (0,0) is the image's bottom-left corner, as GL expects.
//   * Cubemaps: face images are uploaded top row first, as the GL cube map
//     convention (GL 4.5 spec, table 8.19) and every "px nx py ny pz nz" face
//     set expect. A panorama converts so that sampling the cubemap with a
//     world direction d returns the panorama's colour in direction d; the
//     panorama's centre looks along -Z, its right quarter along +X, top is +Y.
//
// Usage:
//   marea::gl::Texture rock = marea::gl::Texture::load_2d("rock.png", log);
//   marea::gl::Texture sky  = marea::gl::Texture::load_environment("sky.hdr", log);
//   if (sky.fallback()) { /* use the procedural sky; sky.error()->message says why */ }
//   glBindTextureUnit(0, rock.id());
//
// Decoding is marea::sim's (marea/image.hpp: load_image, decode_image, the
// probes and size limits) and so is the panorama resampling
// (marea/equirect.hpp: equirect_to_cube_faces, the cube-face conventions);
// this header uploads what they produce. Both are included here, so
// Texture's users see marea::Image, marea::kCubeFaceNames, ... as before,
// now in namespace marea.
//
// Thread safety: the Texture functions need the GL thread (a current
// context). The marea/image.hpp and marea/equirect.hpp functions are GL-free
// and may run on any thread.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "marea/equirect.hpp"
#include "marea/gl/gl_object.hpp"
#include "marea/image.hpp"
#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea::gl {

struct TextureOptions {
  bool mipmaps = true;       // full chain, trilinear filtering
  bool srgb = true;          // 8-bit colour images are sRGB-encoded (GL_SRGB8_ALPHA8); false: GL_RGBA8
  bool hdr_float32 = false;  // HDR images as GL_RGBA32F instead of GL_RGBA16F
  bool flip_y = true;        // 2D only: first uploaded row = image's bottom row
  float max_anisotropy = 8;  // 2D only; clamped to what the driver offers; 1 = off
};

class Texture {
 public:
  Texture() = default;
  Texture(GlObject object, unsigned target, int width, int height, bool fallback, std::optional<Error> error);

  // A 2D texture (GL_TEXTURE_2D, immutable storage). Errors: those of
  // load_image(), and "texture.too_large" past GL_MAX_TEXTURE_SIZE; on error
  // the result is fallback_2d() with error() set, and the error is logged.
  static Texture load_2d(const std::filesystem::path& path, const Logger& log, const TextureOptions& options = {});
  // An already decoded image (e.g. generated). `name` is used in messages.
  static Texture from_image(const Image& image, const std::string& name, const Logger& log,
                            const TextureOptions& options = {});
  // Six face files, in kCubeFaceNames order. Faces must all load, be square,
  // of one size and one kind (all 8-bit or all HDR). Errors: those of
  // load_image() (message prefixed with the face), "texture.cube_face_not_square",
  // "texture.cube_face_mismatch"; the message names the offending face file.
  // On error: fallback_cubemap() with error() set, logged.
  static Texture load_cubemap(const std::array<std::filesystem::path, 6>& faces, const Logger& log,
                              const TextureOptions& options = {});
  // Six decoded faces (kCubeFaceNames order); `names` for messages.
  static Texture cubemap_from_images(const std::array<Image, 6>& faces, const std::array<std::string, 6>& names,
                                     const Logger& log, const TextureOptions& options = {});
  // An equirectangular (2:1) panorama resampled to a cubemap of face_size.
  // Not 2:1: warning "texture.equirect_aspect", still converted. face_size
  // outside [1, kMaxImageSize]: "texture.invalid_parameter".
  static Texture load_equirect_cubemap(const std::filesystem::path& path, int face_size, const Logger& log,
                                       const TextureOptions& options = {});
  // A user environment: a panorama file (.hdr/.png/.jpg/...) or a folder of
  // six faces named px nx py ny pz nz with any supported extension (a face
  // absent: "texture.cube_face_missing"; several candidates for one face:
  // warning "texture.cube_face_ambiguous", the first of hdr png tga bmp jpg
  // jpeg wins). A missing path: "texture.file_missing".
  static Texture load_environment(const std::filesystem::path& path, const Logger& log, int face_size = 512);

  // Visible fallbacks, also used internally: a 64x64 magenta/black checker
  // (8x8 texel cells), and a cubemap of 16x16 faces in a grey/magenta
  // checker. fallback() is true, error() empty.
  static Texture fallback_2d();
  static Texture fallback_cubemap();

  // The bare name and target, for GL calls; ref() carries both.
  unsigned id() const { return object_.id(); }
  unsigned target() const { return target_; }  // GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP
  TextureRef ref() const { return {object_.id(), target_}; }  // a typed, non-owning handle
  int width() const { return width_; }
  int height() const { return height_; }
  bool fallback() const { return fallback_; }
  const std::optional<Error>& error() const { return error_; }
  explicit operator bool() const { return object_.id() != 0; }

 private:
  GlObject object_;
  unsigned target_ = 0;
  int width_ = 0, height_ = 0;
  bool fallback_ = false;
  std::optional<Error> error_;
};

}  // namespace marea::gl
