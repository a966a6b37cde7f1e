// wave_height_at.hpp (internal) -- the height alone of WaveField::sample:
// the same bilinear arithmetic on fields().height, so the answer is
// bit-identical to sample(x, z).height_m, without the five other fields
// (the hull's surface queries and the sources' mean heights ask for the
// height only: sample() was 16 % of a 32-hull tick, then 31 % once the
// splats were separable).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "marea/waves.hpp"

namespace marea::detail {

// The bilinear height at world (x, z) of a field over window `w` (its
// window()); false (h untouched) outside [origin, origin + (n - 1) texel],
// as sample()'s inside.
inline bool wave_height_at(const WaveField& field, const WaveWindow& w, double x_m, double z_m, double& h) {
  const int n = w.resolution;
  const double u = (x_m - w.origin_x_m) / w.texel_m, v = (z_m - w.origin_z_m) / w.texel_m;
  if (!(u >= 0 && v >= 0 && u <= n - 1 && v <= n - 1)) return false;
  const std::vector<float>& f = field.fields().height;
  if (f.empty()) {
    h = 0.0;
    return true;
  }
  const int i0 = std::min(static_cast<int>(u), n - 2), j0 = std::min(static_cast<int>(v), n - 2);
  const double fu = u - i0, fv = v - j0;
  const size_t p = static_cast<size_t>(j0) * static_cast<size_t>(n) + static_cast<size_t>(i0);
  const size_t sn = static_cast<size_t>(n);
  const double a = f[p], b = f[p + 1], c = f[p + sn], d = f[p + sn + 1];
  h = (a * (1 - fu) + b * fu) * (1 - fv) + (c * (1 - fu) + d * fu) * fv;
  return true;
}

}  // namespace marea::detail
