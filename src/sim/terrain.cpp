// The lake basin heightfield: a radial shore profile plus fractal value noise.
#include "marea/terrain.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace marea {
namespace {

// Integer hash (Wang/Jenkins style mixing) to [0, 1): deterministic on every
// platform, unlike std:: distributions.
float hash2(int x, int y, uint32_t seed) {
  uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

// Value noise with a quintic fade, in [-1, 1].
float value_noise(float x, float y, uint32_t seed) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
  const float tx = x - fx, ty = y - fy;
  auto fade = [](float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); };
  const float u = fade(tx), v = fade(ty);
  const float a = hash2(ix, iy, seed), b = hash2(ix + 1, iy, seed);
  const float c = hash2(ix, iy + 1, seed), d = hash2(ix + 1, iy + 1, seed);
  return 2.0f * ((a + (b - a) * u) + ((c + (d - c) * u) - (a + (b - a) * u)) * v) - 1.0f;
}

// Fractional Brownian motion: `octaves` of value noise, gain 1/2, lacunarity ~2.
float fbm(float x, float y, int octaves, uint32_t seed) {
  float sum = 0, amp = 0.5f, norm = 0;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * value_noise(x, y, seed + static_cast<uint32_t>(o) * 1013u);
    norm += amp;
    x = x * 2.03f + 17.1f;
    y = y * 2.03f - 5.7f;
    amp *= 0.5f;
  }
  return sum / norm;
}

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

float Heightfield::sample(int ix, int iz) const {
  ix = std::clamp(ix, 0, resolution - 1);
  iz = std::clamp(iz, 0, resolution - 1);
  return heights[static_cast<size_t>(iz) * static_cast<size_t>(resolution) + static_cast<size_t>(ix)];
}

float Heightfield::height_at(float x, float z) const {
  // World -> continuous sample coordinates.
  const float fx = std::clamp((x + 0.5f * size_m) / spacing_m(), 0.0f, static_cast<float>(resolution - 1));
  const float fz = std::clamp((z + 0.5f * size_m) / spacing_m(), 0.0f, static_cast<float>(resolution - 1));
  const int ix = static_cast<int>(std::floor(fx)), iz = static_cast<int>(std::floor(fz));
  const float tx = fx - static_cast<float>(ix), tz = fz - static_cast<float>(iz);
  const float a = sample(ix, iz), b = sample(ix + 1, iz), c = sample(ix, iz + 1), d = sample(ix + 1, iz + 1);
  return (a * (1 - tx) + b * tx) * (1 - tz) + (c * (1 - tx) + d * tx) * tz;
}

glm::vec3 Heightfield::normal_at(float x, float z) const {
  const float e = spacing_m();
  const float dx = height_at(x + e, z) - height_at(x - e, z);
  const float dz = height_at(x, z + e) - height_at(x, z - e);
  return glm::normalize(glm::vec3(-dx, 2.0f * e, -dz));
}

float Heightfield::min_height() const { return *std::min_element(heights.begin(), heights.end()); }
float Heightfield::max_height() const { return *std::max_element(heights.begin(), heights.end()); }

Heightfield make_lake_basin(const LakeBasinDesc& in) {
  // Clamp the description (NaN -> defaults).
  LakeBasinDesc d = in;
  auto fix = [](float v, float lo, float hi, float def) { return std::isfinite(v) ? std::clamp(v, lo, hi) : def; };
  d.resolution = std::clamp(in.resolution, 16, 2048);
  d.size_m = fix(in.size_m, 10.0f, 100000.0f, 900.0f);
  d.lake_radius_m = fix(in.lake_radius_m, 1.0f, d.size_m / 3.0f, 75.0f);
  d.lake_depth_m = fix(in.lake_depth_m, 0.1f, 1000.0f, 6.0f);
  d.hill_height_m = fix(in.hill_height_m, 0.0f, 5000.0f, 45.0f);

  Heightfield hf;
  hf.resolution = d.resolution;
  hf.size_m = d.size_m;
  hf.heights.resize(static_cast<size_t>(d.resolution) * static_cast<size_t>(d.resolution));
  const float R = d.lake_radius_m;
  constexpr float kShoreSlope = 0.08f;  // 8 % beach gradient, typical of a sandy lake shore
  constexpr float kBedSlope = 0.16f;    // the bed drops faster below the waterline (a littoral shelf)
  for (int iz = 0; iz < d.resolution; ++iz) {
    for (int ix = 0; ix < d.resolution; ++ix) {
      const float x = -0.5f * d.size_m + static_cast<float>(ix) * hf.spacing_m();
      const float z = -0.5f * d.size_m + static_cast<float>(iz) * hf.spacing_m();
      // Distance beyond a wandering shoreline: the shore radius varies by
      // +-15 % with low-frequency noise along the angle.
      const float r = std::sqrt(x * x + z * z);
      const float wander = 0.15f * fbm(x / (0.9f * R), z / (0.9f * R), 3, d.seed + 11u);
      const float s = r - R * (1.0f + wander);  // m; < 0 inside the lake
      float h;
      if (s < 0) {
        // Under water: the bed drops with slope k at the shore and levels off
        // at the floor, h = -D (1 - exp(k s / D)),
        // with a gently undulating bed.
        h = -d.lake_depth_m * (1.0f - std::exp(kBedSlope * s / d.lake_depth_m));
        h += 0.4f * fbm(x / 15.0f, z / 15.0f, 3, d.seed + 3u) * smoothstep(0.0f, 10.0f, -s);
      } else {
        // On land: beach, then grassy slopes rising into hills 30..300 m
        // from the shore, shaped by fractal noise.
        const float hills = d.hill_height_m * smoothstep(20.0f, 260.0f, s) *
                            (0.55f + 0.45f * fbm(x / 180.0f, z / 180.0f, 5, d.seed + 5u));
        const float undulation = 2.5f * fbm(x / 40.0f, z / 40.0f, 4, d.seed + 7u) * smoothstep(5.0f, 40.0f, s);
        h = kShoreSlope * s * (1.0f - smoothstep(5.0f, 60.0f, s)) + 2.0f * smoothstep(5.0f, 60.0f, s) + hills +
            undulation;
      }
      hf.heights[static_cast<size_t>(iz) * static_cast<size_t>(d.resolution) + static_cast<size_t>(ix)] = h;
    }
  }
  return hf;
}

}  // namespace marea
