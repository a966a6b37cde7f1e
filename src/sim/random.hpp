// random.hpp (internal) -- a portable, counter-based Gaussian generator for
// the ocean's random amplitudes.
//
// Why not <random>: std::normal_distribution is implemented differently by
// each standard library, so the same seed would give a different sea on
// libstdc++ and MSVC. Here the integer stream is SplitMix64 (Steele, Lea &
// Flood 2014, "Fast splittable pseudorandom number generators"), keyed by
// (seed, stream, index) so that every spectral bin draws its own numbers no
// matter in which order or on which thread it is generated; the Gaussian
// pair comes from Box-Muller (Box & Muller 1958). The only libm calls are
// log, sqrt, cos and sin in double precision.
#pragma once

#include <cstdint>

namespace marea::detail {

// One step of SplitMix64's output function (a strong 64-bit mixer).
constexpr uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// A 64-bit key for stream `stream` (e.g. the cascade index) of `seed`.
constexpr uint64_t stream_key(uint64_t seed, uint64_t stream) {
  return splitmix64(splitmix64(seed) ^ (stream * 0xd1b54a32d192ed03ull));
}

// Uniform double in (0, 1]: 53 random bits, never 0 (log-safe).
constexpr double uniform_open0(uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 1.0) * (1.0 / 9007199254740992.0);
}

struct GaussianPair {
  double a = 0;
  double b = 0;
};

// Two independent N(0, 1) numbers for element `index` of the stream `key`.
GaussianPair gaussian_pair(uint64_t key, uint64_t index);

}  // namespace marea::detail
