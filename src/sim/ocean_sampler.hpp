// ocean_sampler.hpp -- the ocean's cascades as a Sampler of
// surface_inversion.hpp, for Ocean's own queries and for surfaces that add
// layers on top of it (marea/water_surface.hpp).
#pragma once

#include <cstddef>

#include "marea/ocean.hpp"
#include "surface_inversion.hpp"

namespace marea::detail {

class Cascade;
struct OceanState;

// Sums the first `count` cascades (longest waves first), Catmull-Rom
// bicubic in each periodic field (Catmull & Rom 1974; Keys 1981, a = -1/2):
// C1 and through the texel values.
struct OceanSampler {
  const Cascade* first = nullptr;
  size_t count = 0;
  void operator()(double x0, double z0, int set, SurfaceSum& s) const;
};

// The cascades `options` asks for (max_cascades clamped to [1, count]).
OceanSampler ocean_sampler(const OceanState& ocean, const QueryOptions& options);
// The Newton tolerance of `options`, clamped to [1e-9, 1] m (1e-6 if not finite).
double query_tolerance(const QueryOptions& options);

}  // namespace marea::detail
