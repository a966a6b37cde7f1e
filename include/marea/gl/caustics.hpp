// marea/gl/caustics.hpp -- caustics on the lake bed computed from the actual
// water surface: a grid over the surface, each vertex's sun ray refracted
// through the surface normal there (the lake's ripples, its surface layers
// and gusts: the same functions the water is drawn with) and followed to the
// bed (the terrain height map); each triangle adds the irradiance ratio
// area_flat / area_refracted of its beam into a float texture over the bed
// (Wallace 2011, "Rendering realtime caustics in WebGL"). Over a bed lit
// through a flat surface the texture holds 1; where rays converge it holds
// more, where they diverge less, and its mean stays 1 (the beam's flux is
// kept: no Fresnel change and no absorption here; the lake's shader
// attenuates the sunlight down to the bed with its extinction).
//
// What it does NOT do: it covers one square around a centre the caller
// picks (region_for_view: ahead of the camera), not the whole lake: the
// ripples that focus light at a few metres are centimetres long and a grid
// fine enough for them over the whole lake would cost too much; the terrain
// fades to no caustics at the square's edges. No caustics on vertical faces
// beyond the bed's pattern (objects sample the texture at their xz).
// Dispersion (CausticsParams::ior_rgb): every RGB channel's ray refracted
// with its own n(lambda) and each triangle rasterised once per channel, so
// the caustic lines get coloured fringes (the surface normals computed once;
// three times the rasterisation); otherwise all three channels the same.
//
// The ocean (update_ocean): the same beams from the sea's displaced, choppy
// surface (every cascade's displacement and slopes, filtered at the grid's
// spacing, plus the extra layers) onto a flat bed at a given depth. There
// each beam's flux is the one through its displaced facet (the flat beam
// starts where the facet's shadow along the sun meets the mean level), so
// crowded crests gather light and the mean over a period is still 1.
//
// Usage:
//   marea::gl::Caustics caustics(shaders, log, {.grid = 256, .texture_size = 512});
//   caustics.update({.rect = Caustics::region_for_view(view, 6.0f, 512), .sun_dir = sun, ...});
//   sampler: caustics.texture(), rect caustics.rect() (uv = (xz - rect.xy) * rect.zw)
//
// Errors: shader failures fall back (program.hpp) and are logged; update()
// with the sun below the horizon or an empty rectangle draws nothing and
// returns false. Thread safety: GL thread only.
#pragma once

#include <glm/glm.hpp>

#include <memory>
#include <vector>

#include "marea/gl/gust_layer.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/surface_inputs.hpp"
#include "marea/log.hpp"
#include "marea/view.hpp"

namespace marea::gl {

struct CausticsDesc {
  int grid = 256;          // 2..2048 vertices per side of the surface grid
  int texture_size = 512;  // 16..4096 texels per side of the R32F caustics texture
};

struct CausticsParams {
  // The square of bed the texture covers: (x0, z0, side_x, side_z), m.
  glm::vec4 rect{-4.0f, -4.0f, 8.0f, 8.0f};
  float water_level_m = 0.0f;
  float ior = 1.333f;
  // Per channel (R, G, B) for dispersion: each channel refracted with its
  // own n (a geometry stage emits each triangle per channel); all zero (the
  // default): `ior` for all.
  glm::vec3 ior_rgb{0.0f};
  float ripple_strength = 1.0f;     // as LakeDrawParams::ripple_strength
  glm::vec2 wind_dir{0.6f, -0.8f};  // unit, direction the ripples travel
  double time_s = 0.0;
  glm::vec3 sun_dir{0.0f, 1.0f, 0.0f};  // unit, toward the sun
  std::vector<SurfaceLayer> layers;     // usable ones (as the lake draws)
  SurfaceGusts gusts;
  TextureRef heightmap;            // GL_TEXTURE_2D, R32F bed heights, m
  glm::vec4 heightmap_rect{0.0f};  // uv = (xz - rect.xy) * rect.zw
  float bed_depth_hint_m = 2.0f;   // depth under the square's centre: where the surface grid is shifted toward the sun
};

// The sea's surface over a flat bed (OceanRenderer: bed_depth_m).
struct OceanCausticsParams {
  glm::vec4 rect{-8.0f, -8.0f, 16.0f, 16.0f};  // the bed's square, (x0, z0, side_x, side_z), m
  float bed_depth_m = 10.0f;                   // > 0, below the mean level y = 0
  float ior = 1.333f;
  glm::vec3 sun_dir{0.0f, 1.0f, 0.0f};  // unit, toward the sun
  SurfaceCascades cascades;             // the simulation's textures and bands (none: a flat sea)
  std::vector<SurfaceLayer> layers;     // usable ones (as the ocean draws)
};

namespace detail {
struct CausticsState;  // src/gl/caustics.cpp
}  // namespace detail

class Caustics {
 public:
  Caustics(const ShaderLibrary& shaders, const Logger& log, const CausticsDesc& desc = {});
  ~Caustics();
  Caustics(Caustics&&) noexcept;
  Caustics& operator=(Caustics&&) noexcept;

  // Re-renders the caustics texture for `p`. Restores the draw and read
  // framebuffers, the viewport and the blend equation and factors; sets
  // GL_BLEND (disabled after), depth test
  // (disabled) and mask, cull face (disabled), the program, texture units
  // 0..5 and uniform buffer bindings 10 and 18 without restoring them (the
  // lake renderer's GlStateScope does). Returns false (texture left as it was)
  // with the sun at or below the horizon or an empty rectangle.
  bool update(const CausticsParams& p);
  // The same for the open sea over a flat bed (OceanCausticsParams; its
  // program is built on the first call). Same state contract, texture units
  // 0..1 and the layers' units from 2; false (texture left as it was) with
  // the sun at or below the horizon, an empty rectangle or a bed depth that
  // is not positive.
  bool update_ocean(const OceanCausticsParams& p);

  // RGBA32F (R, G, B per channel; equal without dispersion), linear,
  // clamped: irradiance on the bed relative to a flat surface.
  TextureRef texture() const;
  // uv = (xz - rect.xy) * rect.zw of the last update().
  glm::vec4 rect() const;
  int texture_size() const;
  int grid() const;

  // The square of side `side_m` ahead of the eye (its near edge under the
  // eye when looking level, centred on the eye when looking straight down),
  // snapped to texels of `texture_size` so that the pattern stays put on
  // the bed while the camera moves.
  static glm::vec4 region_for_view(const FrameView& view, float side_m, int texture_size);

  bool reload_if_changed();
  bool ok() const;

 private:
  std::unique_ptr<detail::CausticsState> impl_;
};

}  // namespace marea::gl
