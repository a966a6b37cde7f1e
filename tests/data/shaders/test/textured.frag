// Draws the texture bound to u_tex.
uniform sampler2D u_tex;

in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() { o_color = texture(u_tex, clamp(v_uv, 0.0, 1.0)); }
