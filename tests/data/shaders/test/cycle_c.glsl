// Part of the include cycle test (see cycle_a.frag): back to cycle_b.glsl.
#include "cycle_b.glsl"
