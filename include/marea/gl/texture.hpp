// marea/gl/texture.hpp -- 2D textures and cubemaps from image files (the
// thesis's CTextura): BMP, PNG, JPG, TGA, HDR; cubemaps from six faces or
// from an equirectangular panorama; mipmaps and anisotropic filtering.
//
// What it does NOT do: no streaming, no compressed formats, no KTX/DDS.
//
// Bad images -- missing, truncated, corrupt, zero-sized, unsupported format,
// non-square or mismatched cube faces -- never crash: the load functions
// return a visible fallback texture (a magenta/black checker, or a grey
// cubemap) with fallback() true, and log "texture.*" naming file and reason.
//
// Usage:
//   marea::gl::Texture rock = marea::gl::Texture::load_2d("rock.png", log);
//   marea::gl::Texture sky  = marea::gl::Texture::load_environment("sky.hdr", log);
//   glBindTextureUnit(0, rock.id());
//
// Thread safety: GL thread only.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "marea/gl/gl_object.hpp"
#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea::gl {

// A decoded image in memory, GL-free. Float RGBA for HDR sources, else
// 8-bit RGBA; rows top to bottom.
struct Image {
  int width = 0, height = 0;
  bool is_float = false;
  std::vector<unsigned char> rgba8;  // width*height*4 when !is_float
  std::vector<float> rgba32f;        // width*height*4 when is_float
};
// Decodes an image file. Errors: "texture.file_missing",
// "texture.unsupported_format", "texture.corrupt", "texture.zero_size".
Result<Image> load_image(const std::filesystem::path& path);

struct TextureOptions {
  bool mipmaps = true;
  bool srgb = true;           // 8-bit colour images are sRGB-encoded
  float max_anisotropy = 8;   // clamped to what the driver offers; 1 = off
};

// Cube faces in GL order: +X, -X, +Y, -Y, +Z, -Z (file names px nx py ny pz nz).
inline constexpr std::array<const char*, 6> kCubeFaceNames = {"px", "nx", "py", "ny", "pz", "nz"};

class Texture {
 public:
  Texture() = default;
  Texture(GlObject object, unsigned target, int width, int height, bool fallback, std::optional<Error> error);

  static Texture load_2d(const std::filesystem::path& path, const Logger& log, const TextureOptions& options = {});
  // Six face files, in kCubeFaceNames order. Faces must be square and of one size.
  static Texture load_cubemap(const std::array<std::filesystem::path, 6>& faces, const Logger& log,
                              const TextureOptions& options = {});
  // An equirectangular (2:1) panorama resampled to a cubemap of face_size.
  static Texture load_equirect_cubemap(const std::filesystem::path& path, int face_size, const Logger& log,
                                       const TextureOptions& options = {});
  // A user environment: a panorama file (.hdr/.png/.jpg/...) or a folder of
  // six faces named px nx py ny pz nz with any supported extension.
  static Texture load_environment(const std::filesystem::path& path, const Logger& log, int face_size = 512);

  // Visible fallbacks, also used internally.
  static Texture fallback_2d();
  static Texture fallback_cubemap();

  unsigned id() const { return object_.id(); }
  unsigned target() const { return target_; }  // GL_TEXTURE_2D or GL_TEXTURE_CUBE_MAP
  int width() const { return width_; }
  int height() const { return height_; }
  bool fallback() const { return fallback_; }
  const std::optional<Error>& error() const { return error_; }

 private:
  GlObject object_;
  unsigned target_ = 0;
  int width_ = 0, height_ = 0;
  bool fallback_ = false;
  std::optional<Error> error_;
};

}  // namespace marea::gl
