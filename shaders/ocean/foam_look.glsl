// ocean/foam_look.glsl -- how the ONE foam state (marea/foam.hpp, read once
// from layer u_foam_cascade of u_slope_foam) is drawn.
//
// The state is the fraction of a texel's area that foam covers (what
// marea::whitecap_coverage averages and what is calibrated against
// Monahan), so the drawing keeps that fraction: a pattern g, uniform on
// [0, 1], covers the pixel where g < state, which is a share `state` of
// the area. g is shaped like foam in photographs (docs/ocean_rendering.md
// "Foam"): streaks ~10 m along the wind and ~1.2 m across (aging foam
// drawn into windrows; Beaufort 7-8, "foam blown in streaks along the
// direction of the wind", WMO No. 8), broken by bubble-scale blobs (~5 cm)
// near the eye. Where the pixel covers many of them they fade to their
// mean and the pixel takes the state itself. A fresh whitecap (the surface
// folding now, or foam near 1) is dense and opaque; aging foam is thinner.
//
// Uniforms (plain, set by src/gl/ocean_renderer.cpp):
uniform int u_foam_cascade = 0;             // layer of u_slope_foam holding the foam state
uniform vec2 u_foam_wind = vec2(1.0, 0.0);  // unit (x, z) the wind blows toward

// Value noise of p stretched along the wind: `along` and `across` are the
// frequencies (1/m) along and across it.
float foam_streak_noise(vec2 p, float along, float across) {
  vec2 q = vec2(dot(p, u_foam_wind), dot(p, vec2(-u_foam_wind.y, u_foam_wind.x)));
  return fbm3(q * vec2(along, across));
}

// A normal CDF, Phi(z) (the tanh form of Page 1977, |error| < 2e-4).
float foam_phi(float z) { return 0.5 * (1.0 + tanh(0.7978846 * (z + 0.044715 * z * z * z))); }

// state: the foam state 0..1 at the pixel (mip-filtered by the footprint);
// fresh: 0..1, the surface folding now (the crest term from J_sum);
// p: rest position (m), which moves with the water; footprint: the pixel's
// size on the rest plane (m). Returns (covered fraction, opacity), both 0..1.
vec2 foam_look(float state, float fresh, vec2 p, float footprint) {
  // Each pattern fades to its mean 0.5 as the pixel grows past it: the
  // bubbles by a 15 cm footprint, the streaks by 3 m.
  float fade_b = clamp(footprint / 0.15, 0.0, 1.0);
  float fade_s = clamp(footprint / 3.0, 0.0, 1.0);
  float streak = mix(foam_streak_noise(p, 0.1, 0.8), 0.5, fade_s);
  float bubble = mix(fbm3(p * 18.0 + 100.0), 0.5, fade_b);
  // fbm3 has mean 0.499 and standard deviation 0.132 (measured over 4e5
  // points of a C++ copy of common/noise.glsl; 0.6 streaks + 0.4 bubbles:
  // 0.0953), so the mix is made uniform on [0, 1] by the normal CDF: the
  // covered share of the area is the state within 0.01 (0.1 -> 0.103,
  // 0.3 -> 0.305, 0.6 -> 0.598, measured the same way).
  float sigma = 0.132 * length(vec2(0.6 * (1.0 - fade_s), 0.4 * (1.0 - fade_b)));
  float g = foam_phi((0.6 * streak + 0.4 * bubble - 0.499) / max(sigma, 0.01));
  float w = max(0.5 * fwidth(g), 0.02);
  float cover = mix(smoothstep(g - w, g + w, state), state, fade_s);
  // Fresh whitewater is dense; aging foam thins and lets the sea through.
  float young = max(fresh, clamp((state - 0.6) / 0.4, 0.0, 1.0));
  float opacity = mix(0.6, 1.0, young);
  return vec2(clamp(cover, 0.0, 1.0), opacity);
}
