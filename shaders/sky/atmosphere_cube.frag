// Renders the physically based sky (no sun disc) into one face of the float
// sky cube map: linear radiance, kcd/m^2 (as sky_cube.frag does Preetham's).
#include "atmosphere.glsl"
in vec3 v_dir;
layout(location = 0) out vec4 o_radiance;

void main() { o_radiance = vec4(atmosphere_radiance(normalize(v_dir)), 1.0); }
