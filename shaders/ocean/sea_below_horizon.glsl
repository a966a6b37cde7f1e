// What a ray sees that leaves the sea surface pointing below the horizon:
// another wave. The ocean's sky cube map stores this in its lower
// hemisphere (ocean/sky_capture.frag), so every reflection technique's
// lookup along a downward ray, and the mips that blur a rough reflection
// across the horizon, read the sea's own radiance and not a grey sky.
//
// Model. The ray d (d.y = -sin(eps), eps the depression below the horizon)
// lands on the sea; the facets it sees are those turned toward it, each
// weighted by its area projected on the ray (the visible-normal
// distribution: Smith 1967; Heitz 2014, Eq. 2) -- which is also how the
// pixels of the drawn sea sample its facets. For a Gaussian slope s along
// the ray's azimuth, rms sigma = sqrt(mss / 2), a facet rising toward the
// ray by s shows the area (sin eps + s cos eps) per unit of sea, so with
// u = s / sigma and t = tan(eps) / sigma the visible density is
//   w(u) = (t + u) phi(u) / (t Phi(t) + phi(t)),   u > -t
// (phi, Phi the normal pdf and CDF). Each facet shows what the drawn
// surface shows (ocean/ocean.frag): the Fresnel-weighted sky along the ray
// reflected there plus the water body's upwelling radiance through it,
//   L = integral w(u) [F(theta_u) L_sky(reflect(d, n_u)) + (1 - F(theta_u)) L_body] du,
// evaluated by the midpoint rule on 24 points of u in (-t, 4), and over the
// slope across the ray (which tilts the facet sideways: a larger angle of
// incidence, the same projected area) by 4-point Gauss-Hermite. A still sea
// (sigma = 0) is the mirror: F -> 1 and the sky at +eps, continuous across
// the horizon; a rough one shows facets at cos(theta) ~ 1.25 sigma on
// average near grazing (the mean of u is Phi(t) / (t Phi(t) + phi(t))).
// The map is rendered only when the sky or the sea changes, so the loop
// costs nothing per frame.
//
// What it leaves out: the sun's glitter in the other wave (the map carries
// no sun), the azimuthal anisotropy of the slopes (sigma^2 = mss / 2 on
// both axes), shadowing of one wave by the next, and foam.
//
// The including shader defines the sky above the horizon:
vec3 below_horizon_sky(vec3 dir);

float sbh_phi(float x) { return 0.3989423 * exp(-0.5 * x * x); }

// d: unit direction with d.y < 0. mss: the sea's total mean-square slope
// (both axes). body: the water body's radiance before (1 - F), kcd/m^2.
// fresnel_term is common/optics.glsl's.
vec3 sea_below_horizon(vec3 d, float mss, vec3 body, float ior, int exact) {
  float sin_e = clamp(-d.y, 0.0, 1.0);
  float cos_e = sqrt(max(1.0 - sin_e * sin_e, 0.0));
  vec2 g = vec2(d.x, d.z);
  g = dot(g, g) > 1e-12 ? normalize(g) : vec2(1.0, 0.0);
  float sigma = sqrt(max(0.5 * mss, 0.0));
  if (sigma < 1e-4) {
    // Still water: the mirror.
    vec3 r = vec3(d.x, max(-d.y, 1e-3), d.z);
    float f = fresnel_term(sin_e, 1.0, ior, exact);
    return f * below_horizon_sky(normalize(r)) + (1.0 - f) * body;
  }
  float t = min(sin_e / max(cos_e, 1e-4) / sigma, 8.0);
  const int N = 24;
  float du = (4.0 + t) / float(N);
  vec3 sum = vec3(0.0);
  float wsum = 0.0;
  for (int i = 0; i < N; ++i) {
    float u = -t + (float(i) + 0.5) * du;
    float w = (t + u) * sbh_phi(u);
    float s = sigma * u;  // rising toward the eye: the normal leans back along -g
    // The slope across the ray, c: 4-point Gauss-Hermite (it does not
    // change the projected area, only the angle of incidence).
    for (int j = 0; j < 4; ++j) {
      float c = sigma * (j < 2 ? (j == 0 ? -2.3344142 : -0.7419637) : (j == 2 ? 0.7419637 : 2.3344142));
      float wc = (j == 0 || j == 3) ? 0.0458759 : 0.4541241;
      vec3 n = normalize(vec3(-s * g.x + c * g.y, 1.0, -s * g.y - c * g.x));
      float cos_i = clamp(dot(n, -d), 1e-4, 1.0);
      vec3 r = reflect(d, n);
      r.y = max(r.y, 1e-3);
      float f = fresnel_term(cos_i, 1.0, ior, exact);
      sum += w * wc * (f * below_horizon_sky(normalize(r)) + (1.0 - f) * body);
    }
    wsum += w;
  }
  return sum / max(wsum, 1e-8);
}
