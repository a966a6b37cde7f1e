// The dynamic wave field's textures (marea/gl/wave_layer.hpp): interleave
// the field's arrays into RGBA / RG staging memory kept between frames and
// write them with glTextureSubImage2D into immutable storage.
#include "marea/gl/wave_layer.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <string>
#include <utility>

#include "unpack_state.hpp"

namespace marea::gl {
namespace {

GlObject make_texture(int n, GLenum internal_format, GLsizei levels) {
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  glTextureStorage2D(id, levels, internal_format, n, n);
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_MAX_LEVEL, levels - 1);
  return GlObject(id, GlObjectKind::texture);
}

}  // namespace

WaveLayer::WaveLayer(const WaveLayerDesc& desc) : desc_(desc) {}
WaveLayer::~WaveLayer() = default;
WaveLayer::WaveLayer(WaveLayer&&) noexcept = default;
WaveLayer& WaveLayer::operator=(WaveLayer&&) noexcept = default;

TextureRef WaveLayer::displacement() const { return {displacement_.id(), GL_TEXTURE_2D}; }
TextureRef WaveLayer::slopes() const { return has_slopes_ ? TextureRef{slopes_.id(), GL_TEXTURE_2D} : TextureRef{}; }

void WaveLayer::allocate(int n, bool slopes) {
  // Storage: RGBA (dx, eta, dz, 0) and RG slopes, n x n; the slopes with a
  // full mip chain (1 + log2 n levels) when asked.
  const GLsizei slope_levels =
      desc_.slope_mipmaps ? static_cast<GLsizei>(std::bit_width(static_cast<unsigned>(n))) : 1;
  displacement_ = make_texture(n, desc_.full_precision ? GL_RGBA32F : GL_RGBA16F, 1);
  slopes_ = slopes ? make_texture(n, desc_.full_precision ? GL_RG32F : GL_RG16F, slope_levels) : GlObject{};
  rgba_.assign(static_cast<size_t>(n) * static_cast<size_t>(n) * 4, 0.0f);
  rg_.assign(slopes ? static_cast<size_t>(n) * static_cast<size_t>(n) * 2 : 0, 0.0f);
  allocated_n_ = n;
  has_slopes_ = slopes;
}

void WaveLayer::upload(const WaveField& field, std::span<const float> foam) {
  const WaveFields& f = field.fields();
  const WaveWindow w = field.window();
  const int n = w.resolution;
  const size_t count = static_cast<size_t>(n) * static_cast<size_t>(n);
  assert(f.height.size() == count && "WaveField::fields().height must hold n*n values");
  const bool slopes = f.slope_x.size() == count && f.slope_z.size() == count;
  const bool chop = f.displacement_x.size() == count && f.displacement_z.size() == count;
  if (n != allocated_n_ || slopes != has_slopes_) allocate(n, slopes);
  bool with_foam = !foam.empty();
  if (with_foam && foam.size() != count) {
    if (!foam_size_logged_) {
      desc_.log.warning("surface.bad_foam", "WaveLayer::upload: " + std::to_string(foam.size()) +
                                                " foam values for a " + std::to_string(n) + "x" + std::to_string(n) +
                                                " field; drawn without foam");
      foam_size_logged_ = true;
    }
    with_foam = false;
  }

  // Interleave: texel k = (dx, eta, dz, foam) and (d eta/dx, d eta/dz);
  // foam clamped to [0, 1] (NaN reads 0).
  float* rgba = rgba_.data();
  for (size_t k = 0; k < count; ++k) {
    rgba[4 * k + 0] = chop ? f.displacement_x[k] : 0.0f;
    rgba[4 * k + 1] = f.height[k];
    rgba[4 * k + 2] = chop ? f.displacement_z[k] : 0.0f;
    rgba[4 * k + 3] = with_foam ? (foam[k] > 0.0f ? std::min(foam[k], 1.0f) : 0.0f) : 0.0f;
  }
  if (slopes) {
    float* rg = rg_.data();
    for (size_t k = 0; k < count; ++k) {
      rg[2 * k + 0] = f.slope_x[k];
      rg[2 * k + 1] = f.slope_z[k];
    }
  }

  {
    const detail::UnpackState unpack;  // tightly packed client memory, restored at the end of the scope
    glTextureSubImage2D(displacement_.id(), 0, 0, 0, n, n, GL_RGBA, GL_FLOAT, rgba_.data());
    if (slopes) {
      glTextureSubImage2D(slopes_.id(), 0, 0, 0, n, n, GL_RG, GL_FLOAT, rg_.data());
      if (desc_.slope_mipmaps) glGenerateTextureMipmap(slopes_.id());
    }
  }
  window_ = w;
  margin_m_ = static_cast<float>(field.margin_texels() * w.texel_m);
  ++uploads_;
}

SurfaceLayer WaveLayer::layer(float fade_m) const {
  // Texel (i, j) at world origin + (i, j) h sits at uv = (i + 0.5) / n: the
  // rectangle starts half a texel before the field's origin (header).
  const double h = window_.texel_m;
  SurfaceLayer l;
  l.displacement = uploads_ ? displacement() : TextureRef{};
  l.slopes = uploads_ ? slopes() : TextureRef{};
  l.origin_m = {static_cast<float>(window_.origin_x_m - 0.5 * h), static_cast<float>(window_.origin_z_m - 0.5 * h)};
  l.size_m = glm::vec2(static_cast<float>(h * window_.resolution));
  l.fade_m = fade_m < 0.0f ? margin_m_ : fade_m;
  l.weight = 1.0f;
  return l;
}

}  // namespace marea::gl
