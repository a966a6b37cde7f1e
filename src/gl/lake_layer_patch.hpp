// lake_layer_patch.hpp (internal) -- the lake's water grid refined under
// its first surface layer. The lake's grid is coarse (2.7 m cells over the
// default basin), and a vertex stage samples a layer only at its vertices:
// dynamic waves of 0.25 m texels drawn on it were flattened between them
// (a body's waterline missed the rings by up to 3 cm,
// tests/gl/body_waterline_gl_test.cpp). So the grid's cells that touch the
// layer's rectangle are left out and a patch of cells no wider than the
// layer's texel is drawn there instead. The hole's border lies outside the
// rectangle, where the layer's weight is 0: both meshes stand at the water
// level there, so they meet without cracks.
#pragma once

#include <epoxy/gl.h>

#include <vector>

#include "marea/gl/gl_object.hpp"
#include "marea/gl/surface_inputs.hpp"

namespace marea::gl::detail {

class LakeLayerPatch {
 public:
  // Draws the lake's n x n grid over [-e, e]^2 (vertices in `grid_vbo`,
  // vec3 each; `full_vao` / `full_count`: the whole grid's triangles), with
  // the patch under layers[0] when there is one. Binds vertex arrays; leaves
  // 0 bound.
  void draw(const std::vector<SurfaceLayer>& layers, GLuint grid_vbo, GLuint full_vao, GLsizei full_count, int n,
            float e);
  GLsizei patch_vertices() const { return fine_vertices_; }  // 0 without a patch

 private:
  struct Key {
    int i0 = 0, j0 = 0, i1 = 0, j1 = 0, mx = 0, mz = 0;
    bool operator==(const Key&) const = default;
  };
  Key key_ = {};
  GlObject hole_ibo_ = {}, hole_vao_ = {}, fine_vbo_ = {}, fine_ibo_ = {}, fine_vao_ = {};
  GLsizei hole_count_ = 0, fine_count_ = 0, fine_vertices_ = 0;
};

}  // namespace marea::gl::detail
