// DynamicCubemap's lookups (marea/gl/reflection.hpp): the mirrored-eye
// capture along r (exact for a flat surface), and the refraction capture
// re-aimed at the point where t reaches the bed (parallax: the map was
// taken at u_dyn_refraction_origin, not at p).
#include "cube_lod.glsl"
uniform samplerCube u_dyn_reflection;
uniform samplerCube u_dyn_refraction;
uniform float u_dyn_face = 0.0;  // level-0 texels per face
uniform float u_dyn_lods = 0.0;  // last mip level of the reflection map; 0: no mips
uniform vec3 u_dyn_refraction_origin;

vec3 reflection_radiance(vec3 p, vec3 r, float alpha) {
  if (alpha <= 0.0 || u_dyn_lods <= 0.0) return texture(u_dyn_reflection, r).rgb;
  return textureLod(u_dyn_reflection, r, cube_lobe_lod(alpha, u_dyn_face, u_dyn_lods)).rgb;
}

vec3 refraction_radiance(vec3 p, vec3 t, float path_m) {
  return texture(u_dyn_refraction, normalize(p + t * path_m - u_dyn_refraction_origin)).rgb;
}
