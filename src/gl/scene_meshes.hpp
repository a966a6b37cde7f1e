// CPU mesh generation for the lake scene (internal): the terrain grid from
// the heightfield and the objects (posts, rock, buoy). GL-free.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "marea/gl/scene.hpp"
#include "marea/terrain.hpp"

namespace marea::gl::detail {

struct MeshVertex {
  glm::vec3 position;  // world, m
  glm::vec3 normal;
  glm::vec3 albedo;  // linear
};

struct MeshData {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from outside
  void append(const MeshData& other);
};

// One vertex per heightfield sample, normals from central differences.
MeshData terrain_mesh(const Heightfield& hf);

// Primitives, each with smooth normals.
MeshData cylinder(const glm::vec3& base, float radius, float height, int segments, const glm::vec3& albedo);
MeshData ellipsoid(const glm::vec3& centre, const glm::vec3& radii, int rings, int segments, const glm::vec3& albedo,
                   float roughness_m, uint32_t seed);

// Where the default scene's objects stand.
struct ObjectPlacement {
  glm::vec3 buoy_centre{4.0f, 0.25f, 42.0f};
  float buoy_radius_m = 1.0f;
  glm::vec3 rock_centre{-21.0f, -0.6f, 38.0f};
  glm::vec3 rock_radii{3.6f, 2.4f, 3.0f};
};
MeshData lake_objects(const SceneObjectsDesc& desc, const ObjectPlacement& where = {});

}  // namespace marea::gl::detail
