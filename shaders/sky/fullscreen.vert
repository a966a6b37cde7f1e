// A full-screen triangle from gl_VertexID (no vertex buffer), and the
// direction through each pixel for sky passes: u_inv_view_proj maps clip
// space back to world, with the view at the origin (no translation). The
// direction is unprojected at the near plane (finite for any projection,
// infinite far planes included); the triangle lies on the far plane of the
// depth convention (u_far_z, u_near_z: NDC z of far and near), so a sky
// drawn with LEQUAL (GEQUAL reversed) fills only what nothing else covers.
// One std140 block at binding 12, filled for each draw (each cube face);
// its C++ twin is SkyViewBlock (src/gl/uniform_blocks.hpp).
layout(std140, binding = 12) uniform SkyView {
  mat4 u_inv_view_proj;
  float u_far_z;     // NDC z of the far plane: 1, or 0 reversed
  float u_near_z;    // NDC z of the near plane
};
out vec3 v_dir;

void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
  gl_Position = vec4(p, u_far_z, 1.0);
  // Homogeneous, not divided: the inverse is linear in p, so the
  // interpolated xyz is exact per pixel even for oblique projections (whose
  // w varies across the screen); the fragment stage normalises.
  vec4 w = u_inv_view_proj * vec4(p, u_near_z, 1.0);
  v_dir = w.w < 0.0 ? -w.xyz : w.xyz;
}
