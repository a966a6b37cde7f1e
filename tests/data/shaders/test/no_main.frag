// Compiles, but has no main(): the program does not link.
layout(location = 0) out vec4 o_color;

vec4 not_main() { return vec4(1.0); }
