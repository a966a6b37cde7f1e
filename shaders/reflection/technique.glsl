// The lookups a reflection technique's fragment module defines
// (marea/gl/reflection.hpp); the water's fragment stages include this and
// call them. Linear radiance, kcd/m^2.
//   p      the surface point, world m
//   r, t   the unit reflected / refracted ray
//   alpha  Beckmann roughness (rms slope) to blur by; 0 = sharp
//   path_m length of t from the surface to the bed (parallax), m
vec3 reflection_radiance(vec3 p, vec3 r, float alpha);
vec3 refraction_radiance(vec3 p, vec3 t, float path_m);
