// A shallow sea's bed, fragment stage: the sand lit in air (bed_light.glsl)
// times the share of the sunlight that entered the water, then the water
// the sun's ray came down through and the view's path to the eye
// (common/underwater.glsl's fog). Not aerial_perspective: its air haze, the
// sky's radiance over kilometres, does not reach a bed under the water.
#include "ocean_frame.glsl"
#include "../common/tonemap.glsl"
#include "../common/lighting.glsl"
#include "../common/water_column.glsl"
#include "bed_light.glsl"
in vec3 v_rel;
layout(location = 0) out vec4 o_colour;

void main() {
  if (u_bed_on == 0) discard;  // drawn only with a bed (ocean_bed.cpp); the uniform is the ocean's too
  vec3 world = v_rel + u_eye;
  vec3 l = bed_lit_in_air(world.xz, dFdx(world.xz), dFdy(world.xz)) * u_down_transmission;
  o_colour = encode_output(underwater_fog(l, world));
}
