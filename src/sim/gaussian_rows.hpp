// gaussian_rows.hpp (internal) -- a Gaussian exp(-r^2 / R^2) on a texel grid
// as the product of its row and column factors, exp(-dx^2 / R^2)
// exp(-dz^2 / R^2): 2 n exp() per source instead of n^2 (the splats of the
// bodies' sources were 41 % of a 32-hull tick in exp). The product differs
// from the exp of the sum by rounding only (a few 1e-16, relative).
#pragma once

#include <cmath>
#include <vector>

namespace marea::detail {

// factors[k] = exp(-(origin + (first + k) texel - centre)^2 / R^2) for k in
// [0, last - first]. `factors` is the caller's scratch, grown once and
// reused (no allocation per source once it holds the widest footprint).
inline const double* gaussian_factors(std::vector<double>& factors, double origin_m, double texel_m, double centre_m,
                                      double inv_r2, int first, int last) {
  const size_t count = last >= first ? static_cast<size_t>(last - first + 1) : 0;
  if (factors.size() < count) factors.resize(count);
  for (size_t k = 0; k < count; ++k) {
    const double d = origin_m + (first + static_cast<int>(k)) * texel_m - centre_m;
    factors[k] = std::exp(-d * d * inv_r2);
  }
  return factors.data();
}

}  // namespace marea::detail
