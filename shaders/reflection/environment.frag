// StaticEnvironment's lookups (marea/gl/reflection.hpp): one cube map at
// infinity for both the reflection and what is seen through the surface.
#include "cube_lod.glsl"
uniform samplerCube u_env_cube;
uniform float u_env_scale = 1.0;  // map value -> kcd/m^2
uniform float u_env_face = 0.0;   // level-0 texels per face (rough lookups)
uniform float u_env_lods = 0.0;   // its last mip level; 0: no mips, sharp lookups only

vec3 reflection_radiance(vec3 p, vec3 r, float alpha) {
  if (alpha <= 0.0 || u_env_lods <= 0.0) return texture(u_env_cube, r).rgb * u_env_scale;
  return textureLod(u_env_cube, r, cube_lobe_lod(alpha, u_env_face, u_env_lods)).rgb * u_env_scale;
}

vec3 refraction_radiance(vec3 p, vec3 t, float path_m) { return texture(u_env_cube, t).rgb * u_env_scale; }
