// A stage file may carry its own #version 450 core as its first directive:
// it is dropped (the library prepends the same line).
#version 450 core

layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(1.0, 1.0, 0.0, 1.0); }
