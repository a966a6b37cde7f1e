// A fragment stage that calls a function another compilation unit defines
// (Program::build with modules).
vec4 module_colour();
layout(location = 0) out vec4 o_colour;
void main() { o_colour = module_colour(); }
