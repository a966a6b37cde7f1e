// The sky passes' std140 blocks (sky_blocks.hpp). GL-free.
#include "sky_blocks.hpp"

#include <algorithm>
#include <cmath>

namespace marea::gl::detail {

PreethamSkyBlock preetham_sky_block(const PreethamSky& m) {
  const auto& k = m.coefficients();
  PreethamSkyBlock b;
  b.u_perez_a = glm::vec3(k.A);
  b.u_perez_b = glm::vec3(k.B);
  b.u_perez_c = glm::vec3(k.C);
  b.u_perez_d = glm::vec3(k.D);
  b.u_perez_e = glm::vec3(k.E);
  b.u_zenith = glm::vec3(k.zenith);
  b.u_inv_norm = glm::vec3(k.inv_norm);
  b.u_dim = static_cast<float>(k.dim);
  glm::dvec3 s = m.sun_direction();
  if (s.y < 0) s = glm::normalize(glm::dvec3(s.x, 0.0, s.z));  // held on the horizon, as in the CPU model
  b.u_sky_sun_dir = glm::vec3(s);
  b.u_ground = glm::vec3(m.ground_radiance());
  return b;
}

AtmosphereSkyBlock atmosphere_sky_block(const AtmosphereSky& m) {
  AtmosphereSkyBlock b;
  b.u_atmo_sun_dir = glm::vec3(m.sun_direction());
  b.u_atmo_ground = glm::vec3(m.ground_radiance());
  return b;
}

SkyViewBlock sky_view_block(const glm::mat4& view_proj_rotation, const DepthConvention& depth) {
  return {.u_inv_view_proj = glm::inverse(view_proj_rotation), .u_far_z = ndc_far_z(depth),
          .u_near_z = ndc_near_z(depth)};
}

SkyboxBlock skybox_block(const SkyModel& m, const SkyDrawParams& p) {
  const SunDisc disc = m.sun_disc();
  const double radius_deg = disc.radius_deg > 0 ? disc.radius_deg : static_cast<double>(p.sun_disc_radius_deg);
  const double r = glm::radians(std::max(radius_deg, 0.05));
  const double omega = 2.0 * 3.14159265358979 * (1.0 - std::cos(r));  // the literal the goldens were made with
  // The mean of 1 - u (1 - mu^alpha) over the disc's area: with mu^2 = 1 - rho^2,
  // int_0^1 mu^alpha 2 rho d rho = 2 / (alpha + 2).
  glm::dvec3 mean(1.0);
  if (disc.conserve_irradiance)
    for (int c = 0; c < 3; ++c) mean[c] = 1.0 - disc.limb_u[c] + disc.limb_u[c] * 2.0 / (disc.limb_alpha[c] + 2.0);
  const glm::dvec3 l_sun = glm::min(m.sun_irradiance() / (omega * mean), glm::dvec3(6.0e4));
  // One u for the three channels in the block (both models' laws have one).
  return {.u_sun_dir = glm::vec3(m.sun_direction()),
          .u_sun_cos_radius = static_cast<float>(std::cos(r)),
          .u_sun_radiance = glm::vec3(l_sun),
          .u_env_scale = p.environment ? p.environment_scale : 1.0f,
          .u_draw_sun = p.sun_disc && m.sun_direction().y > -0.02 ? 1 : 0,
          .u_limb_u = static_cast<float>(disc.limb_u.g),
          .u_limb_alpha = glm::vec3(disc.limb_alpha)};
}

}  // namespace marea::gl::detail
