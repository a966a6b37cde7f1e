// Renders the Preetham sky (no sun disc) into one face of the float sky cube
// map: linear radiance, kcd/m^2. The disc is drawn analytically by the
// skybox and the water's sun glint, so it never enters the ambient term.
#include "preetham.glsl"
in vec3 v_dir;
layout(location = 0) out vec4 o_radiance;

void main() { o_radiance = vec4(preetham_radiance(normalize(v_dir)), 1.0); }
