// Fresnel and refraction for the water surface; the GLSL twins of
// src/sim/optics.cpp (tested there against closed forms).
// Conventions: cos_i = dot(-incident, normal) >= 0; n1 the medium the light
// comes from, n2 the one it enters.

// f = ((1 - n1/n2) / (1 + n1/n2))^2, reflectance at normal incidence (Schlick 1994, Eq. 24).
float fresnel_f0(float n1, float n2) {
  float n = n1 / n2;
  float r = (1.0 - n) / (1.0 + n);
  return r * r;
}

// Schlick's approximation F = f + (1 - f)(1 - cos_i)^5.
float fresnel_schlick(float cos_i, float f0) {
  float c = 1.0 - clamp(cos_i, 0.0, 1.0);
  float c2 = c * c;
  return f0 + (1.0 - f0) * c2 * c2 * c;
}

// Exact unpolarised dielectric Fresnel reflectance, (Rs + Rp) / 2 (Born & Wolf
// 1.5.2); 1 under total internal reflection.
float fresnel_dielectric(float cos_i, float n1, float n2) {
  float ci = clamp(cos_i, 0.0, 1.0);
  float eta = n1 / n2;
  float sin2_t = eta * eta * (1.0 - ci * ci);
  if (sin2_t >= 1.0) return 1.0;
  float ct = sqrt(1.0 - sin2_t);
  float rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);
  float rp = (n1 * ct - n2 * ci) / (n1 * ct + n2 * ci);
  return 0.5 * (rs * rs + rp * rp);
}

// Schlick from the denser side: the cosine of the transmitted ray, and 1
// beyond the critical angle (twin of optics::fresnel_schlick_tir).
float fresnel_schlick_tir(float cos_i, float n1, float n2) {
  float f0 = fresnel_f0(n1, n2);
  if (n1 <= n2) return fresnel_schlick(cos_i, f0);
  float eta = n1 / n2;
  float c = clamp(cos_i, 0.0, 1.0);
  float sin2_t = eta * eta * (1.0 - c * c);
  if (sin2_t >= 1.0) return 1.0;
  return fresnel_schlick(sqrt(1.0 - sin2_t), f0);
}

// The Fresnel model the renderer selects: u_fresnel_exact = 0 Schlick, 1 exact.
float fresnel_term(float cos_i, float n1, float n2, int exact) {
  return exact != 0 ? fresnel_dielectric(cos_i, n1, n2) : fresnel_schlick_tir(cos_i, n1, n2);
}
