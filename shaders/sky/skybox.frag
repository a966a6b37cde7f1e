// The sky behind the scene: the environment cube map (procedural sky or the
// user's) plus, for the procedural sky, the sun disc with limb darkening.
#include "common/tonemap.glsl"
#include "common/underwater.glsl"
in vec3 v_dir;
uniform samplerCube u_environment;
// One std140 block at binding 14; its C++ twin is SkyboxBlock
// (src/gl/uniform_blocks.hpp).
layout(std140, binding = 14) uniform Skybox {
  vec3 u_sun_dir;                     // unit, toward the sun
  float u_sun_cos_radius;             // cos of the disc's angular radius
  vec3 u_sun_radiance;                // disc radiance, kcd/m^2 (irradiance / disc solid angle)
  float u_env_scale;                  // kcd/m^2 per unit of a user environment
  int u_draw_sun;
  float u_limb_u;                     // limb darkening I(mu) / I(1) = 1 - u (1 - mu^alpha)
  vec3 u_limb_alpha;                  // per channel (1: the linear law)
};
layout(location = 0) out vec4 o_colour;

void main() {
  vec3 d = normalize(v_dir);
  vec3 l = texture(u_environment, d).rgb * u_env_scale;
  if (u_draw_sun != 0) {
    float c = dot(d, u_sun_dir);
    // Limb darkening, the model's law (marea::SunDisc, limb_darkening()):
    // Preetham's disc the linear u = 0.6, the physical sky's mu^alpha.
    // r: the fraction of the disc's radius (small-angle: 1 - cos grows as angle^2).
    float r = sqrt(clamp((1.0 - c) / (1.0 - u_sun_cos_radius), 0.0, 1.0));
    float mu = sqrt(1.0 - r * r);
    float edge = 1.0 - smoothstep(0.85, 1.0, r);
    l += u_sun_radiance * (1.0 - u_limb_u * (1.0 - pow(vec3(mu), u_limb_alpha))) * edge;
  }
  o_colour = encode_output(underwater_fog_dir(l, d));  // seen from under the water: its body
}
