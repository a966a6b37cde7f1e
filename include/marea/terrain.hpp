// marea/terrain.hpp -- a GL-free heightfield: the procedural basin that holds
// the lake (a bowl below the water, a sandy shore, grassy slopes rising into
// rocky hills), with bilinear height and normal queries in world metres.
//
// What it is for: the lake scene's terrain mesh (marea/gl/scene.hpp, LakeScene, builds
// its vertex buffer and a height texture from it), the lake's water depth
// (depth-darkened refraction), and simulation queries (is this point wet?).
//
// What it does NOT do: no erosion, no LOD, no texture synthesis. Deterministic:
// the same description gives the same heights bit for bit (integer hashing,
// no global RNG).
//
// Frame: +Y up, water level y = 0, the lake centred on the origin; the
// square of side size_m centred on the origin is covered.
//
// Usage:
//   marea::Heightfield hf = marea::make_lake_basin({.resolution = 192});
//   float h = hf.height_at(10.0f, -5.0f);     // m, < 0 under water
//
// Errors: out-of-range descriptions are clamped (see LakeBasinDesc); queries
// outside the square clamp to its edge. Thread safety: immutable value type.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace marea {

struct LakeBasinDesc {
  int resolution = 192;       // 16..2048 samples per side
  float size_m = 900.0f;      // 10..100000, side of the square
  float lake_radius_m = 75.0f;// 1..size/3, mean shoreline radius (the shore wanders +-15 %)
  float lake_depth_m = 6.0f;  // 0.1..1000, depth of the bowl's floor
  float hill_height_m = 45.0f;// 0..5000, height of the surrounding hills
  uint32_t seed = 7;
};

struct Heightfield {
  int resolution = 0;          // samples per side
  float size_m = 0;            // side of the square, centred on the origin
  std::vector<float> heights;  // resolution^2, row-major, row = z index (from -size/2), column = x index

  float spacing_m() const { return size_m / static_cast<float>(resolution - 1); }
  float sample(int ix, int iz) const;  // clamped indices
  // Bilinear height at world (x, z), m.
  float height_at(float x, float z) const;
  // Unit normal from central differences of the samples around (x, z).
  glm::vec3 normal_at(float x, float z) const;
  float min_height() const;
  float max_height() const;
};

Heightfield make_lake_basin(const LakeBasinDesc& desc = {});

}  // namespace marea
