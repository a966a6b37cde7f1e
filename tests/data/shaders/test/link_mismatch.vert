// Declares v_value as vec3; link_mismatch.frag reads it as vec2: link error.
out vec3 v_value;

void main() {
  vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
  v_value = vec3(p, 0.0);
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
