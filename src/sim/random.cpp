// random.cpp -- Box-Muller over SplitMix64; see random.hpp for why.
#include "random.hpp"

#include <cmath>
#include <numbers>

namespace marea::detail {

GaussianPair gaussian_pair(uint64_t key, uint64_t index) {
  // Two independent 64-bit words per element: counters 2i and 2i+1.
  const uint64_t w1 = splitmix64(key ^ splitmix64(2 * index));
  const uint64_t w2 = splitmix64(key ^ splitmix64(2 * index + 1));
  // Box-Muller (1958): r = sqrt(-2 ln u1), theta = 2 pi u2.
  const double u1 = uniform_open0(w1);
  const double u2 = uniform_open0(w2);
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double theta = 2.0 * std::numbers::pi * u2;
  return {r * std::cos(theta), r * std::sin(theta)};
}

}  // namespace marea::detail
