// Includes a file that exists nowhere (line 3).
layout(location = 0) out vec4 o_color;
#include "does_not_exist.glsl"

void main() { o_color = vec4(1.0); }
