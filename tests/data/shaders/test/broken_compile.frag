// Compiles only if broken_helper.glsl does (it does not: line 5 there).
#include "broken_helper.glsl"

layout(location = 0) out vec4 o_color;

void main() { o_color = helper(); }
