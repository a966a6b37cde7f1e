// Test fragment stage: a solid colour, from an include beside this file.
#include "color.glsl"

layout(location = 0) out vec4 o_color;

void main() { o_color = solid_color(); }
