// Fresnel, Snell and reflection: the C++ twins of shaders/common/optics.glsl.
#include "marea/optics.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace marea::optics {

double fresnel_f0(double n1, double n2) {
  assert(n1 > 0 && n2 > 0 && "fresnel_f0: refractive indices must be positive");
  // Schlick 1994, Eq. 24: f = ((1 - n)/(1 + n))^2 with n = n1/n2.
  const double n = n1 / n2;
  const double r = (1.0 - n) / (1.0 + n);
  return r * r;
}

double fresnel_schlick(double cos_i, double f0) {
  const double c = 1.0 - std::clamp(cos_i, 0.0, 1.0);
  const double c2 = c * c;
  return f0 + (1.0 - f0) * c2 * c2 * c;
}

double fresnel_schlick_tir(double cos_i, double n1, double n2) {
  const double f0 = fresnel_f0(n1, n2);
  if (n1 <= n2) return fresnel_schlick(cos_i, f0);
  // From the denser side, Schlick's form holds in the transmitted angle.
  const double eta = n1 / n2;
  const double c = std::clamp(cos_i, 0.0, 1.0);
  const double sin2_t = eta * eta * (1.0 - c * c);
  if (sin2_t >= 1.0) return 1.0;
  return fresnel_schlick(std::sqrt(1.0 - sin2_t), f0);
}

double fresnel_dielectric(double cos_i, double n1, double n2) {
  assert(n1 > 0 && n2 > 0 && "fresnel_dielectric: refractive indices must be positive");
  const double ci = std::clamp(cos_i, 0.0, 1.0);
  // Snell: sin_t = (n1/n2) sin_i; beyond the critical angle all is reflected.
  const double eta = n1 / n2;
  const double sin2_t = eta * eta * (1.0 - ci * ci);
  if (sin2_t >= 1.0) return 1.0;
  const double ct = std::sqrt(1.0 - sin2_t);
  // Fresnel equations for s- and p-polarised light, unpolarised mean.
  const double rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);
  const double rp = (n1 * ct - n2 * ci) / (n1 * ct + n2 * ci);
  return 0.5 * (rs * rs + rp * rp);
}

std::optional<double> snell_angle(double theta_i, double n1, double n2) {
  assert(n1 > 0 && n2 > 0 && "snell_angle: refractive indices must be positive");
  const double s = n1 / n2 * std::sin(theta_i);
  if (std::abs(s) > 1.0) return std::nullopt;
  return std::asin(s);
}

std::optional<double> critical_angle(double n1, double n2) {
  if (n1 <= n2) return std::nullopt;
  return std::asin(n2 / n1);
}

glm::dvec3 reflect(const glm::dvec3& incident, const glm::dvec3& normal) {
  return incident - 2.0 * glm::dot(normal, incident) * normal;
}

std::optional<glm::dvec3> refract(const glm::dvec3& incident, const glm::dvec3& normal, double eta) {
  // GLSL refract(): k = 1 - eta^2 (1 - (N.I)^2); k < 0 is total internal reflection.
  const double d = glm::dot(normal, incident);
  const double k = 1.0 - eta * eta * (1.0 - d * d);
  if (k < 0.0) return std::nullopt;
  return eta * incident - (eta * d + std::sqrt(k)) * normal;
}

}  // namespace marea::optics
