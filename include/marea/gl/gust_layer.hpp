// marea/gl/gust_layer.hpp -- wind gusts (marea/gusts.hpp) on the GPU: one
// GL_TEXTURE_2D over a world rectangle holding the gust field's channels,
// refreshed from GustField::fill_texture() each frame, and the
// SurfaceGusts description the ocean and the lake take
// (OceanRenderer::set_gusts, LakeRenderer::set_gusts,
// LakeDrawParams::gusts) to roughen the water inside the patches.
//
// What the renderers do with it: the ocean adds the Cox & Munk excess
// mss(U F) - mss(U) (channel B) to the unresolved slope variance that
// widens its Beckmann lobe (the sun's glitter) and blurs its sky
// reflection; the lake, whose ripples have their own strength, multiplies
// its ripples' slope variance (drawn and unresolved) by the ratio
// mss(U F) / mss(U) (channel G). Both fade the effect to none over fade_m
// inside the rectangle's edges, so no seam shows. Without gusts (an empty
// texture, the default) both draw exactly what they drew before.
//
// What it does NOT do: it never moves the resolved waves or the wave
// field, never changes the wind of the FFT spectrum, never advances
// anything by itself (the caller picks the time and the rectangle). It
// owns a GL object: construct, upload and destroy it with the context
// current.
//
// Texture: RGBA16F (or RGBA32F), texel (i, j) = fill_texture's element
// [j * n + i] (rows along +z, columns along +x), linear filtering, clamped
// to the edge; texel centres at the rectangle's (i + 0.5) / n as
// GustGrid says, so SurfaceGusts' rectangle is the grid's own.
//
// Usage (each frame, a rectangle that follows the camera):
//   marea::gl::GustLayer gust_tex;                      // GL thread, context current
//   if (!gust_tex.upload(gusts, {.origin_m = {cx - 256, cz - 256}, .size_m = {512, 512}, .resolution = 128}, t))
//     return;                                           // "gusts.bad_grid"
//   ocean.set_gusts(gust_tex.gusts());
//   lake.set_gusts(gust_tex.gusts());
//
// Errors: upload() returns fill_texture's Result ("gusts.bad_grid") and
// leaves the texture as it was. A renderer given SurfaceGusts with a
// texture of another target, or a non-finite or empty rectangle, ignores
// them and logs "surface.bad_gusts" once.
// GL state: upload() binds nothing but GL_PIXEL_UNPACK_BUFFER (to 0) and
// sets the GL_UNPACK_* pixel-store values for tightly packed memory, and
// puts both back as found.
// Thread safety: GL thread only.
#pragma once

#include <glm/vec2.hpp>

#include <cstdint>
#include <vector>

#include "marea/gl/gl_object.hpp"
#include "marea/gusts.hpp"
#include "marea/result.hpp"

namespace marea::gl {

// Gusts over the world rectangle [origin, origin + size] of the (x, z)
// plane: a GL_TEXTURE_2D with RGBA = (F, mss ratio, mss excess, P) as
// marea/gusts.hpp's fill_texture writes them. An empty texture: no gusts.
struct SurfaceGusts {
  TextureRef texture;        // GL_TEXTURE_2D, or empty (none)
  glm::vec2 origin_m{0.0f};  // world (x, z) of the rectangle's corner
  glm::vec2 size_m{0.0f};    // extent along +x and +z, m (> 0)
  float fade_m = 0.0f;       // the effect fades to none over this width inside each edge, m
  float weight = 1.0f;       // multiplies the effect (0: none, 1: the physical one), >= 0
};

struct GustLayerDesc {
  bool full_precision = false;  // RGBA32F instead of RGBA16F
};

class GustLayer {
 public:
  explicit GustLayer(const GustLayerDesc& desc = {});
  ~GustLayer();
  GustLayer(GustLayer&&) noexcept;
  GustLayer& operator=(GustLayer&&) noexcept;
  GustLayer(const GustLayer&) = delete;
  GustLayer& operator=(const GustLayer&) = delete;

  // Fills the texture from gusts.fill_texture(grid, t_s) and remembers the
  // rectangle. The first upload (and one after the resolution changed)
  // creates the texture; every other one only writes it.
  // @errors "gusts.bad_grid" from fill_texture (nothing uploaded).
  // @thread_safety GL thread, context current.
  Result<void> upload(const GustField& gusts, const GustGrid& grid, double t_s);

  // The last upload as SurfaceGusts, fading over fade_m (< 0, the default:
  // one patch diameter, at most a quarter of the rectangle). Empty before
  // the first upload.
  SurfaceGusts gusts(float fade_m = -1.0f) const;

  bool uploaded() const { return uploads_ > 0; }
  uint64_t uploads() const { return uploads_; }
  const GustGrid& grid() const { return grid_; }  // of the last upload
  TextureRef texture() const;

 private:
  GustLayerDesc desc_;
  GlObject texture_;
  int allocated_n_ = 0;
  GustGrid grid_{};
  double patch_size_m_ = 0;
  uint64_t uploads_ = 0;
  std::vector<float> rgba_;  // staging, 4 n^2, kept between uploads
};

}  // namespace marea::gl
