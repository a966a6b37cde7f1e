// Binding extra displacement layers (marea/gl/surface_inputs.hpp) to a
// water program that includes shaders/common/surface_layers.glsl (internal
// to marea::gl).
#pragma once

#include <span>

#include "marea/gl/program.hpp"
#include "marea/gl/surface_inputs.hpp"
#include "marea/log.hpp"
#include "uniform_blocks.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl::detail {

// Units the layers take: two per layer slot, used or not (every sampler
// needs a unit of its own: samplers of different types on one unit are a
// draw-time GL error).
inline constexpr int kSurfaceLayerUnits = 2 * kMaxSurfaceLayers;
static_assert(kMaxLayers == kMaxSurfaceLayers, "SurfaceLayersBlock's arrays hold every layer slot");

// The layers that can be drawn: a layer without a displacement texture, of
// the wrong target, or with a non-finite or empty rectangle is skipped, as
// are layers past kMaxSurfaceLayers. Only the first problem a renderer
// meets is logged ("surface.bad_layer" or "surface.too_many_layers"):
// `logged` remembers that one was said; later problems are silent.
std::vector<SurfaceLayer> usable_layers(std::span<const SurfaceLayer> layers, const Logger& log, bool& logged);

// Binds `layers` (usable ones, at most kMaxSurfaceLayers) to units
// first_unit .. first_unit + kSurfaceLayerUnits - 1 and uploads their
// rectangles, fades and weights to `block` (the SurfaceLayers block).
void bind_surface_layers(const Program& program, std::span<const SurfaceLayer> layers, int first_unit,
                         const UniformBuffer<SurfaceLayersBlock>& block);

}  // namespace marea::gl::detail
