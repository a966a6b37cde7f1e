// Defines what module_main.frag calls, through an include of its own:
// u_color (green unless set).
#include "color.glsl"
vec4 module_colour() { return solid_color(); }
