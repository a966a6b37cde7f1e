// The ocean LOD grid's GL buffers (see marea/gl/ocean_mesh.hpp).
#include "marea/gl/ocean_mesh.hpp"

#include <epoxy/gl.h>

#include <cstdint>

#include "gl_util.hpp"

namespace marea::gl {

OceanMeshBuffers::OceanMeshBuffers(const OceanMeshDesc& desc) : desc_(desc), geometry_(build_ocean_mesh(desc)) {
  // Size: 12 bytes per vertex ((4M + 1)^2 + 16M vertices), 4 bytes per index.
  vbo_ = detail::make_buffer(geometry_.vertices);
  ibo_ = detail::make_buffer(geometry_.indices);
  vao_ = detail::make_vertex_array();
  glVertexArrayVertexBuffer(vao_.id(), 0, vbo_.id(), 0, 3 * sizeof(float));
  glVertexArrayElementBuffer(vao_.id(), ibo_.id());
  detail::vertex_attribute(vao_.id(), 0, 3, 0);
}

void OceanMeshBuffers::draw(const OceanMeshGeometry::Range& range) const {
  if (range.count == 0) return;
  const auto offset = static_cast<uintptr_t>(range.first) * sizeof(uint32_t);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(range.count), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(offset));  // NOLINT: GL's offset-as-pointer
}

}  // namespace marea::gl
