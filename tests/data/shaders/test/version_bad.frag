// Another #version than 450 is refused (line 3).
layout(location = 0) out vec4 o_color;
#version 330 core

void main() { o_color = vec4(1.0); }
