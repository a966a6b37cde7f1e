// A full-screen triangle from gl_VertexID (no vertex buffer), and the
// direction through each pixel for sky passes: u_inv_view_proj maps clip
// space back to world, with the view at the origin (no translation).
uniform mat4 u_inv_view_proj;
out vec3 v_dir;

void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2) * 2.0 - 1.0;
  // Far plane (depth 1): the sky is behind everything.
  gl_Position = vec4(p, 1.0, 1.0);
  vec4 w = u_inv_view_proj * vec4(p, 1.0, 1.0);
  v_dir = w.xyz / w.w;
}
