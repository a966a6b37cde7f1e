// marea/gl/wave_layer.hpp -- the dynamic wave field (marea/waves.hpp) on the
// GPU: two GL_TEXTURE_2D textures holding the field's displacement and
// slopes, refreshed from WaveField::fields() each frame, and the
// SurfaceLayer (marea/gl/surface_inputs.hpp) that puts them on the ocean or
// the lake over the field's world window.
//
// What it does NOT do: it never advances or moves the field (the caller
// does: advance(dt), follow(x, z), then upload), no foam of its own (the
// caller passes a coverage, e.g. the surface flow's advected wake and splash
// foam, resampled onto the field's texels), no mask texture (the field is already zero
// on blocked texels). It owns GL objects: construct, upload and destroy it
// with the context current.
//
// Textures (texel (i, j) = the field's element [j * n + i], rows along +z,
// columns along +x; linear filtering, clamped to the edge):
//   displacement  RGBA16F (or RGBA32F): (dx, eta, dz, foam) -- the
//                 horizontal displacement (0 when the field's choppiness is
//                 0) and the height, m; the foam coverage given to upload()
//                 in [0, 1] (0 without)
//   slopes        RG16F (or RG32F): (d eta / dx, d eta / dz), with a mip
//                 chain (desc.slope_mipmaps) so distant ripples filter
//                 instead of sparkling; none when the field keeps no slopes
//                 (WaveFieldDesc::slopes = false: flat normals from the layer)
//
// The rectangle. The shader samples uv = (xz - origin) / size, and a
// texture of n texels has texel i's centre at u = (i + 0.5) / n. The field's
// texel (i, j) lives at world (ox + i h, oz + j h) (h = S / n, (ox, oz) =
// WaveWindow::origin). So the layer's rectangle starts half a texel before
// the field's origin: origin = (ox - h/2, oz - h/2), size = n h = S, and
// every texel centre lands on its world position.
//
// Usage (each frame, after the field has advanced):
//   marea::gl::WaveLayer waves;                        // GL thread, context current
//   field.follow(camera.x, camera.z);
//   field.advance(dt);
//   waves.upload(field);                               // glTextureSubImage2D, no allocation
//   ocean.render(view, s, marea::gl::LayeredSurface(sim, {waves.layer()}), t);
//   lake.set_surface_layers({waves.layer()});
//
// Errors: none at run time. upload() of a field of another resolution
// re-creates the textures (the only time they are allocated after the
// first upload); layer() before the first upload has no textures (a
// renderer skips it with "surface.bad_layer").
// GL state: upload() binds nothing but GL_PIXEL_UNPACK_BUFFER (to 0) and
// sets the GL_UNPACK_* pixel-store values for tightly packed memory, and
// puts both back as found.
// Thread safety: GL thread only.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "marea/gl/gl_object.hpp"
#include "marea/gl/surface_inputs.hpp"
#include "marea/log.hpp"
#include "marea/waves.hpp"

namespace marea::gl {

struct WaveLayerDesc {
  bool full_precision = false;  // RGBA32F/RG32F instead of RGBA16F/RG16F (half floats keep ~3 digits)
  bool slope_mipmaps = true;    // a mip chain on the slopes, rebuilt at each upload
  Logger log = {};              // "surface.bad_foam" (once) for a foam span of the wrong size
};

class WaveLayer {
 public:
  explicit WaveLayer(const WaveLayerDesc& desc = {});
  ~WaveLayer();
  WaveLayer(WaveLayer&&) noexcept;
  WaveLayer& operator=(WaveLayer&&) noexcept;
  WaveLayer(const WaveLayer&) = delete;
  WaveLayer& operator=(const WaveLayer&) = delete;

  // Copies field.fields() into the textures and remembers field.window()
  // and its margin. The first upload (and one after the resolution
  // changed) creates the textures; every other one only writes them.
  // `foam`: empty (none), or n*n coverages on the field's texels (layout
  // of WaveFields), clamped to [0, 1]; another size draws no foam and logs
  // "surface.bad_foam" once. @thread_safety GL thread, context current.
  void upload(const WaveField& field, std::span<const float> foam = {});

  // The layer over the last uploaded window (see the rectangle above),
  // weight 1. fade_m < 0 (the default): the field's absorbing margin,
  // margin_texels x texel, so the waves are already damped where the fade
  // takes them to zero and no seam shows at the edge.
  SurfaceLayer layer(float fade_m = -1.0f) const;

  bool uploaded() const { return uploads_ > 0; }
  uint64_t uploads() const { return uploads_; }
  int resolution() const { return window_.resolution; }
  const WaveWindow& window() const { return window_; }  // of the last upload
  float margin_m() const { return margin_m_; }
  TextureRef displacement() const;
  TextureRef slopes() const;  // empty when the field keeps no slopes

 private:
  void allocate(int n, bool slopes);

  WaveLayerDesc desc_;
  GlObject displacement_, slopes_;
  int allocated_n_ = 0;
  bool has_slopes_ = false;
  WaveWindow window_{};
  float margin_m_ = 0;
  uint64_t uploads_ = 0;
  bool foam_size_logged_ = false;
  std::vector<float> rgba_, rg_;  // staging, n*n*4 and n*n*2, kept between uploads
};

}  // namespace marea::gl
