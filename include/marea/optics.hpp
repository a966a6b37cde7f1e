// marea/optics.hpp -- the optics of a water surface in C++: Fresnel
// reflectance (Schlick's approximation and the exact dielectric formula),
// Snell refraction, total internal reflection, mirror reflection.
//
// What it is for: these are the C++ twins of shaders/common/optics.glsl,
// which the lake shader uses per vertex and per fragment. Tests check them
// against closed forms, so the GLSL (a line-for-line transcription) can be
// trusted; tools and the simulation core can use them without a GPU.
//
// What it does NOT do: no polarisation state is tracked (the exact formula
// returns the unpolarised mean of Rs and Rp), no absorption, no dispersion
// (one refractive index per call; call once per wavelength for dispersion).
//
// Conventions: angles in radians; `incident` points TOWARD the surface (from
// the eye to the surface point), `normal` is unit and points to the side the
// light comes from (cos_i = -dot(incident, normal) > 0), n1 is the index of
// the medium the light comes from, n2 the one it enters.
//
// Usage:
//   double f0 = marea::optics::fresnel_f0(1.0, 1.333);        // ~0.0204
//   double F  = marea::optics::fresnel_schlick(cos_i, f0);
//   auto   T  = marea::optics::refract(I, N, 1.0 / 1.333);    // nullopt on TIR
//
// Errors: the functions are pure; out-of-domain inputs (n <= 0, NaN) are
// programmer errors and assert in debug builds.
// Thread safety: all functions are pure and thread-safe.
#pragma once

#include <glm/vec3.hpp>

#include <optional>

namespace marea::optics {

// Refractive index of fresh water for visible light at ~20 C (IAPWS; 1.333 at
// 589 nm) and of air (1.0003, taken as 1).
inline constexpr double kWaterIor = 1.333;
inline constexpr double kAirIor = 1.0;

// Reflectance at normal incidence, f = ((1 - n1/n2) / (1 + n1/n2))^2
// (Schlick 1994, Eq. 24; the thesis's f). Symmetric in n1, n2.
double fresnel_f0(double n1, double n2);

// Schlick's approximation F = f + (1 - f)(1 - cos_i)^5 (Schlick 1994).
// cos_i is clamped to [0, 1]. Note: for light coming from the denser medium
// this ignores total internal reflection; use fresnel_schlick_tir for that.
double fresnel_schlick(double cos_i, double f0);

// Schlick with total internal reflection: when n1 > n2 the cosine used is the
// one of the transmitted ray (Lazanyi & Szirmay-Kalos 2005), and F = 1 beyond
// the critical angle.
double fresnel_schlick_tir(double cos_i, double n1, double n2);

// Exact unpolarised dielectric reflectance (Fresnel equations; Born & Wolf
// 1999, sec. 1.5.2): F = (Rs + Rp) / 2 with
//   Rs = ((n1 cos_i - n2 cos_t) / (n1 cos_i + n2 cos_t))^2,
//   Rp = ((n1 cos_t - n2 cos_i) / (n1 cos_t + n2 cos_i))^2.
// Returns 1 under total internal reflection.
double fresnel_dielectric(double cos_i, double n1, double n2);

// Snell's law n1 sin(theta_i) = n2 sin(theta_t): the refraction angle, or
// nullopt beyond the critical angle (total internal reflection).
std::optional<double> snell_angle(double theta_i, double n1, double n2);

// Critical angle asin(n2/n1) for n1 > n2; nullopt when n1 <= n2 (no TIR).
std::optional<double> critical_angle(double n1, double n2);

// Mirror reflection of `incident` about `normal`: I - 2 (N.I) N (GLSL reflect).
glm::dvec3 reflect(const glm::dvec3& incident, const glm::dvec3& normal);

// Refraction of unit `incident` through a surface with unit `normal` and
// eta = n1/n2 (GLSL refract): eta I + (eta cos_i - cos_t) N, with
// cos_t = sqrt(1 - eta^2 (1 - cos_i^2)); nullopt on total internal reflection.
std::optional<glm::dvec3> refract(const glm::dvec3& incident, const glm::dvec3& normal, double eta);

}  // namespace marea::optics
