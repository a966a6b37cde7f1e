// Terrain grid and object primitives for the lake scene.
#include "scene_meshes.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace marea::gl::detail {

void MeshData::append(const MeshData& other) {
  const auto base = static_cast<uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (uint32_t i : other.indices) indices.push_back(base + i);
}

MeshData terrain_mesh(const Heightfield& hf) {
  MeshData m;
  const int n = hf.resolution;
  const float x0 = -0.5f * hf.size_m, h = hf.spacing_m();
  m.vertices.reserve(static_cast<size_t>(n) * static_cast<size_t>(n));
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      // Central differences of the samples: n = (-dh/dx, 1, -dh/dz) normalised.
      const float dx = (hf.sample(ix + 1, iz) - hf.sample(ix - 1, iz)) / (2 * h);
      const float dz = (hf.sample(ix, iz + 1) - hf.sample(ix, iz - 1)) / (2 * h);
      m.vertices.push_back({{x0 + static_cast<float>(ix) * h, hf.sample(ix, iz), x0 + static_cast<float>(iz) * h},
                            glm::normalize(glm::vec3(-dx, 1.0f, -dz)),
                            glm::vec3(0)});
    }
  m.indices.reserve(static_cast<size_t>(n - 1) * static_cast<size_t>(n - 1) * 6);
  for (int iz = 0; iz + 1 < n; ++iz)
    for (int ix = 0; ix + 1 < n; ++ix) {
      const auto a = static_cast<uint32_t>(iz * n + ix), b = a + 1, c = a + static_cast<uint32_t>(n), d = c + 1;
      // Counter-clockwise seen from above (+Y): x right, z toward the viewer.
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  return m;
}

MeshData cylinder(const glm::vec3& base, float radius, float height, int segments, const glm::vec3& albedo) {
  MeshData m;
  const float two_pi = glm::two_pi<float>();
  // Side: two rings of vertices with radial normals.
  for (int i = 0; i <= segments; ++i) {
    const float a = two_pi * static_cast<float>(i) / static_cast<float>(segments);
    const glm::vec3 r(std::cos(a), 0.0f, std::sin(a));
    m.vertices.push_back({base + radius * r, r, albedo});
    m.vertices.push_back({base + radius * r + glm::vec3(0, height, 0), r, albedo});
  }
  for (int i = 0; i < segments; ++i) {
    const auto k = static_cast<uint32_t>(2 * i);
    m.indices.insert(m.indices.end(), {k, k + 1, k + 2, k + 2, k + 1, k + 3});
  }
  // Top cap (the bottom is buried).
  const auto centre = static_cast<uint32_t>(m.vertices.size());
  m.vertices.push_back({base + glm::vec3(0, height, 0), {0, 1, 0}, albedo * 0.8f});
  for (int i = 0; i <= segments; ++i) {
    const float a = two_pi * static_cast<float>(i) / static_cast<float>(segments);
    m.vertices.push_back(
        {base + glm::vec3(radius * std::cos(a), height, radius * std::sin(a)), {0, 1, 0}, albedo * 0.8f});
  }
  for (int i = 0; i < segments; ++i)
    m.indices.insert(m.indices.end(),
                     {centre, centre + 2 + static_cast<uint32_t>(i), centre + 1 + static_cast<uint32_t>(i)});
  return m;
}

namespace {
float hash3(int x, int y, int z, uint32_t seed) {
  uint32_t h = static_cast<uint32_t>(x) * 0x8da6b343u ^ static_cast<uint32_t>(y) * 0xd8163841u ^
               static_cast<uint32_t>(z) * 0xcb1ab31fu ^ seed * 0x9e3779b9u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f) * 2.0f - 1.0f;
}
// Trilinear value noise on a lattice of spacing 1, in [-1, 1].
float noise3(const glm::vec3& p, uint32_t seed) {
  const glm::vec3 f = glm::floor(p), t = p - f;
  const glm::vec3 u = t * t * (3.0f - 2.0f * t);
  const int x = static_cast<int>(f.x), y = static_cast<int>(f.y), z = static_cast<int>(f.z);
  float c[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) c[i][j][k] = hash3(x + i, y + j, z + k, seed);
  auto lerp = [](float a, float b, float s) { return a + (b - a) * s; };
  return lerp(lerp(lerp(c[0][0][0], c[1][0][0], u.x), lerp(c[0][1][0], c[1][1][0], u.x), u.y),
              lerp(lerp(c[0][0][1], c[1][0][1], u.x), lerp(c[0][1][1], c[1][1][1], u.x), u.y), u.z);
}
}  // namespace

MeshData ellipsoid(const glm::vec3& centre, const glm::vec3& radii, int rings, int segments, const glm::vec3& albedo,
                   float roughness_m, uint32_t seed) {
  MeshData m;
  const float pi = glm::pi<float>();
  for (int r = 0; r <= rings; ++r) {
    const float th = pi * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float ph = 2.0f * pi * static_cast<float>(s % segments) / static_cast<float>(segments);
      const glm::vec3 d(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      // Displace along the direction by two octaves of noise (a lumpy rock).
      float disp = 0;
      if (roughness_m > 0) disp = roughness_m * (noise3(d * 2.5f, seed) + 0.5f * noise3(d * 6.0f, seed + 1));
      m.vertices.push_back({centre + d * (radii + disp), glm::vec3(0), albedo});
    }
  }
  const auto stride = static_cast<uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = static_cast<uint32_t>(r) * stride + static_cast<uint32_t>(s), b = a + 1, c = a + stride,
                     d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
    }
  // Smooth normals: area-weighted face normals accumulated per vertex.
  for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
    auto& v0 = m.vertices[m.indices[i]];
    auto& v1 = m.vertices[m.indices[i + 1]];
    auto& v2 = m.vertices[m.indices[i + 2]];
    const glm::vec3 fn = glm::cross(v1.position - v0.position, v2.position - v0.position);
    v0.normal += fn;
    v1.normal += fn;
    v2.normal += fn;
  }
  for (auto& v : m.vertices) {
    const float l = glm::length(v.normal);
    v.normal = l > 0 ? v.normal / l : glm::normalize(v.position - centre);
    // Outward: the winding above makes the cross products point inward on
    // some rings at the poles; orient by the radial direction.
    if (glm::dot(v.normal, v.position - centre) < 0) v.normal = -v.normal;
  }
  return m;
}

MeshData lake_objects(const SceneObjectsDesc& desc, const ObjectPlacement& where) {
  MeshData all;
  if (desc.posts) {
    // The remains of a jetty: two rows of weathered wooden posts (oak, albedo
    // ~0.15-0.25) from the bed up to ~1.3 m above the water.
    const glm::vec3 wood(0.20f, 0.13f, 0.07f);
    for (int i = 0; i < 5; ++i)
      for (int row = 0; row < 2; ++row) {
        const float x = 14.0f + 4.2f * static_cast<float>(i) + (row ? 0.3f : 0.0f);
        const float z = 34.0f + 3.0f * static_cast<float>(row) - 0.6f * static_cast<float>(i);
        const float top = 1.8f + 0.4f * std::sin(1.7f * static_cast<float>(i + 3 * row));
        all.append(cylinder({x, -8.0f, z}, 0.22f, 8.0f + top, 12, wood * (0.85f + 0.1f * static_cast<float>(row))));
      }
  }
  if (desc.rock) {
    all.append(ellipsoid(where.rock_centre, where.rock_radii, 18, 28, glm::vec3(0.13f, 0.12f, 0.105f), 0.55f, 5u));
  }
  if (desc.buoy) {
    // A red mooring buoy (paint albedo ~0.5 in red), floating half submerged.
    all.append(
        ellipsoid(where.buoy_centre, glm::vec3(where.buoy_radius_m), 16, 24, glm::vec3(0.55f, 0.04f, 0.03f), 0.0f, 0u));
  }
  return all;
}

}  // namespace marea::gl::detail
