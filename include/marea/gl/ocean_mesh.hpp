// marea/gl/ocean_mesh.hpp -- the ocean's LOD grid (marea/ocean_mesh.hpp) in
// GL buffers: one vertex array holding the shared lattice and the far
// skirt, one index buffer holding the full square, the four ring parities
// and the skirt. Built once; every frame only the per-level uniforms change.
//
// What it does NOT do: no shading, no displacement (the vertex shader
// shaders/ocean/ocean.vert does it), no per-frame uploads.
//
// Usage (GL thread):
//   marea::gl::OceanMeshBuffers mesh(desc);          // desc passed marea::validate
//   glBindVertexArray(mesh.vertex_array().id);
//   mesh.draw(mesh.geometry().ring[level.parity]);   // glDrawElements of that range
//
// Attribute 0: vec3 (i, j, far). Thread safety: GL thread only.
#pragma once

#include "marea/gl/gl_object.hpp"
#include "marea/ocean_mesh.hpp"

namespace marea::gl {

class OceanMeshBuffers {
 public:
  OceanMeshBuffers() = default;
  // Precondition: validate(desc) succeeded (asserted by build_ocean_mesh).
  explicit OceanMeshBuffers(const OceanMeshDesc& desc);

  const OceanMeshDesc& desc() const { return desc_; }
  const OceanMeshGeometry& geometry() const { return geometry_; }
  VertexArrayRef vertex_array() const { return {vao_.id()}; }
  // Draws one index range as triangles; the vertex array must be bound.
  void draw(const OceanMeshGeometry::Range& range) const;

 private:
  OceanMeshDesc desc_{};
  OceanMeshGeometry geometry_{};
  GlObject vbo_, ibo_, vao_;
};

}  // namespace marea::gl
