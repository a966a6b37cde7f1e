// marea/gl/surface_inputs.hpp -- what shapes the water surface a renderer
// draws, as an interface: the FFT cascades (an OceanSimulation, or any
// source of the same textures) and extra displacement layers over world
// rectangles (dynamic waves, a wake, a splash, an engine's own deformer).
// The ocean renderer depends on SurfaceInputs, not on OceanSimulation; the
// lake takes layers (LakeRenderer::set_surface_layers).
//
// A layer is two GL_TEXTURE_2D textures over the rectangle [origin, origin
// + size] of the world (x, z) plane, texel (0, 0) at the origin corner, rows
// along +z, columns along +x (as the bakes and the wave field's NPY):
//   displacement  RGB = (dx, dy, dz) m: horizontal displacement and height;
//                 A = foam coverage in [0, 1] (wake and splash foam; 0: none),
//                 added to the ocean's own foam and drawn as whitewater on
//                 the lake
//   slopes        RG  = (d eta / dx, d eta / dz), the height's gradient
// sampled with the texture's own filtering at the vertex's rest position
// (vertex displacement) and per pixel (normals), weighted by `weight`, and
// faded to zero over `fade_m` inside each edge so nothing shows a seam.
// Layers add to the cascades (linear superposition, the small-slope
// approximation both make).
//
// What it does NOT do: no foam from a layer's Jacobian (a layer brings its
// foam in the displacement's alpha), no CPU queries (marea::WaterSurface
// answers for the ocean plus the dynamic waves as drawn), at most
// kMaxSurfaceLayers per draw (more are ignored, logged once as
// "surface.too_many_layers").
//
// Usage (dynamic waves over a 64 m window around the camera):
//   marea::gl::SurfaceLayer waves{.displacement = {disp_tex, GL_TEXTURE_2D}, .slopes = {slope_tex, GL_TEXTURE_2D},
//                                 .origin_m = {x0, z0}, .size_m = {64, 64}, .fade_m = 4};
//   marea::gl::LayeredSurface surface(sim, {waves});   // the simulation's cascades plus the layer
//   ocean.render(view, settings, surface, t);
//   lake.set_surface_layers({waves});
//
// Thread safety: plain data and const queries; GL thread for the textures.
#pragma once

#include <glm/vec2.hpp>

#include "marea/gl/gl_object.hpp"  // TextureRef

#include <utility>
#include <vector>

namespace marea::gl {

inline constexpr int kMaxSurfaceLayers = 2;

struct SurfaceLayer {
  TextureRef displacement;  // GL_TEXTURE_2D, RGB = (dx, dy, dz), m; A = foam coverage [0, 1]
  TextureRef slopes;        // GL_TEXTURE_2D, RG = (d eta/dx, d eta/dz); empty: flat normals from this layer
  glm::vec2 origin_m{0.0f};  // world (x, z) of the rectangle's corner
  glm::vec2 size_m{0.0f};    // extent along +x and +z, m (> 0)
  float fade_m = 0.0f;       // fade-out width inside each edge, m (0: a hard edge)
  float weight = 1.0f;       // multiplies displacement and slopes
};

// Statistics of one FFT cascade, for the renderer's LOD fade and roughness.
struct CascadeInfo {
  double patch_size_m = 1.0;    // L_c
  double k_min_rad_per_m = 0;   // the band the cascade holds (0, 0: the patch's own 2 pi / L .. pi n / L)
  double k_max_rad_per_m = 0;
  double slope_variance = 0;    // mean-square slope of the band (both axes)
  double height_variance_m2 = 0;
};

// The FFT cascades as textures: one layer per cascade of two
// GL_TEXTURE_2D_ARRAY textures (the layout of marea/gl/ocean_simulation.hpp).
struct SurfaceCascades {
  TextureRef displacement;  // r = lambda Dx, g = h, b = lambda Dz (m)
  TextureRef slope_foam;    // r = dh/dx0, g = dh/dz0, b = Jacobian, a = foam
  int resolution = 1;       // n texels per side
  std::vector<CascadeInfo> cascades;  // empty: a flat sea
  double wind_speed_mps = 0;          // U10 (Cox & Munk's slopes below the finest cascade)
  double wind_direction_deg = 90;     // blows toward, compass azimuth (marea/azimuth.hpp): foam streaks
  // The layer whose slope_foam alpha holds THE foam state (one per sea,
  // marea::foam_state_cascade); the other layers' alpha is 0.
  int foam_cascade = 0;
  // The slope variance below the finest cascade integrated from the
  // spectrum (marea/unresolved_slope.hpp), when the spectrum has a short-wave
  // end; otherwise the renderer uses Cox & Munk's total minus the cascades'.
  bool has_unresolved_mss = false;
  double unresolved_mss = 0;
};

class SurfaceInputs {
 public:
  virtual ~SurfaceInputs() = default;
  // The cascades to draw (default: none, a flat sea).
  virtual SurfaceCascades cascades() const { return {}; }
  // Extra displacement layers (default: none).
  virtual std::vector<SurfaceLayer> layers() const { return {}; }
};

// Another input's cascades (and layers) plus layers of one's own. Keeps a
// reference: `base` must outlive it.
class LayeredSurface final : public SurfaceInputs {
 public:
  LayeredSurface(const SurfaceInputs& base, std::vector<SurfaceLayer> layers)
      : base_(&base), layers_(std::move(layers)) {}
  SurfaceCascades cascades() const override { return base_->cascades(); }
  std::vector<SurfaceLayer> layers() const override {
    std::vector<SurfaceLayer> all = base_->layers();
    all.insert(all.end(), layers_.begin(), layers_.end());
    return all;
  }

 private:
  const SurfaceInputs* base_;
  std::vector<SurfaceLayer> layers_;
};

}  // namespace marea::gl
