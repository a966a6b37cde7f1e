// Uses one uniform of each type Program can set, so that all are active.
uniform int u_int;
uniform float u_float;
uniform vec2 u_vec2;
uniform vec3 u_vec3;
uniform vec4 u_vec4;
uniform ivec2 u_ivec2;
uniform mat3 u_mat3;
uniform mat4 u_mat4;
uniform sampler2D u_tex;

in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() {
  float sum = float(u_int) + u_float + u_vec2.x + u_vec2.y + dot(u_vec3, vec3(1.0)) + dot(u_vec4, vec4(1.0)) +
              float(u_ivec2.x + u_ivec2.y) + dot(u_mat3 * vec3(1.0), vec3(1.0)) + dot(u_mat4 * vec4(1.0), vec4(1.0));
  o_color = texture(u_tex, v_uv) + vec4(sum);
}
