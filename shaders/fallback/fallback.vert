// The fallback program's vertex stage (see docs/shaders.md, "The business
// rule"): it stands in for any draw program whose files are bad, so it may
// only assume what every draw call has. Position comes from attribute 0 and
// is transformed by whichever of the usual matrices the caller sets (each
// defaults to identity). With no attribute 0 enabled -- its default value
// (0,0,0,1) -- as in full-screen passes drawn from gl_VertexID, it draws a
// full-screen triangle instead, so the stripes still show.
layout(location = 0) in vec4 a_position;

uniform mat4 u_mvp = mat4(1.0);
uniform mat4 u_projection = mat4(1.0);
uniform mat4 u_view = mat4(1.0);
uniform mat4 u_view_proj = mat4(1.0);
uniform mat4 u_model = mat4(1.0);

void main() {
  if (a_position == vec4(0.0, 0.0, 0.0, 1.0)) {
    // Vertices 0, 1, 2 -> (-1,-1), (3,-1), (-1,3): one triangle covering the screen.
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
  } else {
    gl_Position = u_mvp * u_projection * u_view * u_view_proj * u_model * a_position;
  }
}
