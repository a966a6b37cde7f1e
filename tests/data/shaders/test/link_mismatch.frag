// Reads v_value as vec2; link_mismatch.vert writes a vec3: link error.
in vec2 v_value;
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(v_value, 0.0, 1.0); }
