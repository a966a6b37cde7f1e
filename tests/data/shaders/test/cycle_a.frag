// cycle_a.frag -> cycle_b.glsl -> cycle_c.glsl -> cycle_b.glsl: a cycle.
#include "cycle_b.glsl"

layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(1.0); }
