// The gust field's texture (marea/gl/gust_layer.hpp): fill_texture into
// staging memory kept between frames, written with glTextureSubImage2D
// into immutable storage.
#include "marea/gl/gust_layer.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <utility>

#include "unpack_state.hpp"

namespace marea::gl {

GustLayer::GustLayer(const GustLayerDesc& desc) : desc_(desc) {}
GustLayer::~GustLayer() = default;
GustLayer::GustLayer(GustLayer&&) noexcept = default;
GustLayer& GustLayer::operator=(GustLayer&&) noexcept = default;

TextureRef GustLayer::texture() const { return uploads_ ? TextureRef{texture_.id(), GL_TEXTURE_2D} : TextureRef{}; }

Result<void> GustLayer::upload(const GustField& gusts, const GustGrid& grid, double t_s) {
  Result<void> r = gusts.fill_texture(grid, t_s, rgba_);
  if (!r) return r;
  const int n = grid.resolution;
  if (n != allocated_n_) {
    // Storage: RGBA n x n, one level (the patches are tens of metres: a
    // pixel never covers many texels), linear, clamped at the edges.
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    glTextureStorage2D(id, 1, desc_.full_precision ? GL_RGBA32F : GL_RGBA16F, n, n);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    texture_ = GlObject(id, GlObjectKind::texture);
    allocated_n_ = n;
  }
  {
    const detail::UnpackState unpack;  // tightly packed client memory, restored at the end of the scope
    glTextureSubImage2D(texture_.id(), 0, 0, 0, n, n, GL_RGBA, GL_FLOAT, rgba_.data());
  }
  grid_ = grid;
  patch_size_m_ = gusts.desc().size_m;
  ++uploads_;
  return {};
}

SurfaceGusts GustLayer::gusts(float fade_m) const {
  SurfaceGusts g;
  if (!uploads_) return g;
  g.texture = texture();
  g.origin_m = {static_cast<float>(grid_.origin_m[0]), static_cast<float>(grid_.origin_m[1])};
  g.size_m = {static_cast<float>(grid_.size_m[0]), static_cast<float>(grid_.size_m[1])};
  const double quarter = 0.25 * std::min(grid_.size_m[0], grid_.size_m[1]);
  g.fade_m = fade_m < 0.0f ? static_cast<float>(std::min(patch_size_m_, quarter)) : fade_m;
  return g;
}

}  // namespace marea::gl
