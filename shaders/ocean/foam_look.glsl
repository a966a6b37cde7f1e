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

// (x, z) = the rest position modulo the foam state's tile, m, from the
// cascade's uv (cascade_uv_rel: the eye reduced modulo the tile in double),
// and its side L (m): the patterns repeat with the state, and stay exact
// however far from the origin.
vec3 foam_tile_position(vec2 uv, int c) {
  float tile = 1.0 / u_cascade[c].inv_patch;
  return vec3(fract(uv - 0.5 / u_resolution) * tile, tile);
}

// Value noise of p stretched along the wind: `along` and `across` are the
// frequencies (1/m) along and across it.
float foam_streak_noise(vec2 p, float along, float across) {
  vec2 q = vec2(dot(p, u_foam_wind), dot(p, vec2(-u_foam_wind.y, u_foam_wind.x)));
  return fbm3(q * vec2(along, across));
}

// The patterns' mix (mean 0.499) at p in the tile, and the bubbles alone;
// fade_s and fade_b fade the streaks and the bubbles to their mean.
vec2 foam_pattern(vec2 p, float fade_s, float fade_b) {
  float streak = mix(foam_streak_noise(p, 0.1, 0.8), 0.5, fade_s);
  float bubble = mix(fbm3(p * 18.0 + 100.0), 0.5, fade_b);
  return vec2(0.6 * streak + 0.4 * bubble, bubble);
}

// The same, continuous across the tile's edges: within 4 m of the far edge
// of each axis it is blended into the pattern continued from the near edge
// (p - L), the deviation from the mean rescaled by 1 / |(1 - a, a)| so that
// the blend of two independent values keeps the pattern's spread. y: the
// bubbles at p (unblended; the opacity's texture).
vec2 foam_pattern_tiled(vec3 tp, float fade_s, float fade_b) {
  const float band = 4.0;
  vec2 p = tp.xy;
  float L = tp.z;
  vec2 a = smoothstep(vec2(L - band), vec2(L), p);
  vec2 here = foam_pattern(p, fade_s, fade_b);
  float v = here.x;
  if (a.x > 0.0) v = mix(v, foam_pattern(p - vec2(L, 0.0), fade_s, fade_b).x, a.x);
  if (a.y > 0.0) {
    float v2 = foam_pattern(p - vec2(0.0, L), fade_s, fade_b).x;
    if (a.x > 0.0) v2 = mix(v2, foam_pattern(p - vec2(L), fade_s, fade_b).x, a.x);
    v = mix(v, v2, a.y);
  }
  float spread = length(vec2(1.0 - a.x, a.x)) * length(vec2(1.0 - a.y, a.y));
  return vec2(0.499 + (v - 0.499) / spread, here.y);
}

// A normal CDF, Phi(z) (the tanh form of Page 1977, |error| < 2e-4).
float foam_phi(float z) { return 0.5 * (1.0 + tanh(0.7978846 * (z + 0.044715 * z * z * z))); }

// state: the foam state 0..1 at the pixel (mip-filtered by the footprint);
// fresh: 0..1, the surface folding now (the crest term from J_sum);
// tp: foam_tile_position (the rest position moves with the water);
// footprint: the pixel's size on the rest plane (m).
// Returns (covered fraction, opacity), both 0..1.
vec2 foam_look(float state, float fresh, vec3 tp, float footprint) {
  // No foam: nothing to draw, and most of the sea's pixels skip the
  // patterns (no derivatives are taken below, so the branch is legal).
  if (state <= 1e-6) return vec2(0.0, 1.0);
  // Each pattern fades to its mean 0.5 as the pixel grows past it: the
  // bubbles by a 15 cm footprint, the streaks by 3 m.
  float fade_b = clamp(footprint / 0.15, 0.0, 1.0);
  float fade_s = clamp(footprint / 3.0, 0.0, 1.0);
  // fbm3 has mean 0.499 and standard deviation 0.132 (measured over 4e5
  // points of a C++ copy of common/noise.glsl; 0.6 streaks + 0.4 bubbles:
  // 0.0953), so the mix is made uniform on [0, 1] by the normal CDF: the
  // covered share of the area is the state within 0.01 (0.1 -> 0.103,
  // 0.3 -> 0.305, 0.6 -> 0.598, measured the same way).
  float sigma = 0.132 * length(vec2(0.6 * (1.0 - fade_s), 0.4 * (1.0 - fade_b)));
  vec2 pattern = foam_pattern_tiled(tp, fade_s, fade_b);
  float g = foam_phi((pattern.x - 0.499) / max(sigma, 0.01));
  // A soft edge (foam thins out over a few cm), never narrower than a pixel:
  // g changes by about 9 per metre of footprint while the bubbles show
  // (slope of the CDF 4.2 x their weight 0.4 x fbm3's gradient ~5.4 /m at
  // 18 /m), so half of that per pixel.
  // Where the state is within w of 0 or 1 the edge narrows, so that no
  // foam is drawn where there is none and the covered share stays the state.
  // (Never 0: smoothstep with equal edges is undefined.)
  float w = clamp(min(state, 1.0 - state), 1e-4, max(4.5 * footprint * (1.0 - fade_b), 0.05));
  float cover = mix(smoothstep(g - w, g + w, state), state, fade_s);
  // Fresh whitewater is dense; aging foam thins and lets the sea through,
  // unevenly (the bubble pattern; its mean where the pixel covers it).
  float young = max(fresh, clamp((state - 0.6) / 0.4, 0.0, 1.0));
  float bubble = mix(pattern.y, 0.5, smoothstep(tp.z - 4.0, tp.z, max(tp.x, tp.y)));
  // Aged foam at 0.4 of the fresh opacity: with the fresh albedo 0.55
  // (Whitlock et al. 1982) a reflectance of 0.22, Koepke's (1984)
  // effective whitecap reflectance.
  float opacity = mix(0.4 + 0.4 * (bubble - 0.5), 1.0, young);
  return vec2(clamp(cover, 0.0, 1.0), opacity);
}
