// Binding wind gusts (marea/gl/gust_layer.hpp) to a water program that
// includes shaders/common/gusts.glsl (internal to marea::gl).
//
// Texture units of the water programs (every sampler keeps a unit of its
// own, used or not; marea/gl/frame.hpp saves and restores 0..kSavedUnits-1):
//   ocean  0-2 its own (displacement, slopes and foam, sky), 3-6 surface
//          layers, 7-8 the caller's scene, 9 gusts, 10 the bed's caustics
//          (ocean_bed.hpp), 11.. the reflection technique (the built-in
//          ones take at most 2: 11-12; planar 3: 11-13)
//   lake   0 the terrain height map, 1-4 surface layers, 5-6 the caller's
//          scene, 7 gusts, 8 the own objects' depth (lake/object_edge.glsl),
//          9.. the reflection technique (9-10; planar 9-12)
#pragma once

#include "marea/gl/gust_layer.hpp"
#include "marea/gl/program.hpp"
#include "marea/log.hpp"

namespace marea::gl::detail {

inline constexpr int kGustUnits = 1;

// Whether `g` can be drawn: none (an empty texture) is fine and draws
// nothing; a texture of another target or a non-finite or empty rectangle
// is logged once ("surface.bad_gusts", `logged` remembers) and dropped.
SurfaceGusts usable_gusts(const SurfaceGusts& g, const Logger& log, bool& logged);

// Binds g's texture (or none) to `unit` and sets the uniforms; an empty
// texture turns the gusts off (u_gust_on = 0: the shader's code is skipped).
void bind_gusts(const Program& program, const SurfaceGusts& g, int unit);

}  // namespace marea::gl::detail
