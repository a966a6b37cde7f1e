// The lake's vertex stage, as the thesis specifies ("Crear Lago", R9-R13):
// world position, incidence vector, normal, Fresnel term, reflection and
// refraction vectors of the flat water plane. The fragment stage refines
// them with the ripple normal.
// u_view_proj and u_eye come from the ScenePass block, u_water_level,
// u_ior and u_fresnel_exact from LakeWater.
#include "common/optics.glsl"
#include "common/scene.glsl"
#include "lake_water.glsl"
#include "common/surface_layers.glsl"
layout(location = 0) in vec3 a_position;  // on the plane y = 0, m
out vec3 v_world;
out vec2 v_rest;  // rest position on the plane, where the layers are sampled
out vec3 v_incident;
out vec3 v_normal;
out float v_fresnel;
out vec3 v_reflect;
out vec3 v_refract;

void main() {
  // R9: world position.
  vec3 p = vec3(a_position.x, u_water_level, a_position.z);
  // Extra layers (dynamic waves) move the grid; their slopes are per pixel.
  if (u_layer_count > 0) p += layers_displacement(a_position.xz);
  v_world = p;
  v_rest = a_position.xz;
  // R10: incidence vector, from the eye to the surface.
  vec3 i = normalize(p - u_eye);
  v_incident = i;
  // R11: normal, facing the eye (from below the surface it points down).
  bool above = u_eye.y >= u_water_level;
  vec3 n = above ? vec3(0.0, 1.0, 0.0) : vec3(0.0, -1.0, 0.0);
  v_normal = n;
  float n1 = above ? 1.0 : u_ior, n2 = above ? u_ior : 1.0;
  // R12: Fresnel term (Schlick, f from n1/n2; or exact).
  v_fresnel = fresnel_term(dot(-i, n), n1, n2, u_fresnel_exact);
  // R13: reflection and refraction vectors.
  v_reflect = reflect(i, n);
  v_refract = refract(i, n, n1 / n2);  // zero vector under total internal reflection
  gl_Position = u_view_proj * vec4(p, 1.0);
}
