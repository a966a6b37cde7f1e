// Part of the include cycle test (see cycle_a.frag).
#include "cycle_c.glsl"
