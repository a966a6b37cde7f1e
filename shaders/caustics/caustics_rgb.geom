// Caustics with dispersion, geometry stage (marea/gl/caustics.hpp,
// CausticsParams::ior_rgb): each triangle of the surface grid, whose
// vertices carry the landing points of every channel's refracted ray
// (caustics.vert with CAUSTICS_RGB: the surface's normal computed once),
// is emitted three times, once per channel at that channel's landing
// points; caustics.frag adds its irradiance ratio into that channel only.
layout(triangles) in;
layout(triangle_strip, max_vertices = 9) out;
in vec2 v_flat_r[], v_flat_g[], v_flat_b[];
in vec2 v_bent_r[], v_bent_g[], v_bent_b[];
uniform vec4 u_bed_rect;  // x0, z0, 1/side_x, 1/side_z of the caustics texture
out vec2 v_flat;
out vec2 v_bent;
flat out int g_channel;

void emit_vertex(vec2 f, vec2 b, int c) {
  v_flat = f;
  v_bent = b;
  g_channel = c;
  vec2 uv = (b - u_bed_rect.xy) * u_bed_rect.zw;
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
  EmitVertex();
}

void main() {
  for (int k = 0; k < 3; ++k) emit_vertex(v_flat_r[k], v_bent_r[k], 0);
  EndPrimitive();
  for (int k = 0; k < 3; ++k) emit_vertex(v_flat_g[k], v_bent_g[k], 1);
  EndPrimitive();
  for (int k = 0; k < 3; ++k) emit_vertex(v_flat_b[k], v_bent_b[k], 2);
  EndPrimitive();
}
