// Wind gusts over a world rectangle (marea/gl/gust_layer.hpp): the gust
// field's texture, RGBA = (F, mss ratio, mss excess, P) -- the local wind
// factor, Cox & Munk's mss(U F) / mss(U) and mss(U F) - mss(U), the patch
// field. Texture (u, v) = ((x, z) - origin) / size; the effect fades to
// none over u_gust_fade inside the edges and is none outside. With
// u_gust_on = 0 (no gusts) the callers skip their gust code entirely.
uniform int u_gust_on = 0;
uniform sampler2D u_gust;
uniform vec4 u_gust_rect;          // x0, z0, 1/size_x, 1/size_z
uniform vec2 u_gust_fade;          // fade width in (u, v)
uniform float u_gust_weight = 1.0; // multiplies the effect

// (F, mss ratio, mss excess, P) at world xz: (1, 1, 0, 0) where there are
// no gusts; in the fade band each channel is blended toward that.
vec4 gust_at(vec2 xz) {
  vec2 uv = (xz - u_gust_rect.xy) * u_gust_rect.zw;
  vec2 edge = min(uv, 1.0 - uv);
  if (edge.x < 0.0 || edge.y < 0.0) return vec4(1.0, 1.0, 0.0, 0.0);
  float wx = u_gust_fade.x > 0.0 ? smoothstep(0.0, u_gust_fade.x, edge.x) : 1.0;
  float wz = u_gust_fade.y > 0.0 ? smoothstep(0.0, u_gust_fade.y, edge.y) : 1.0;
  float w = wx * wz * u_gust_weight;
  vec4 g = textureLod(u_gust, uv, 0.0);
  return vec4(1.0 + w * (g.r - 1.0), 1.0 + w * (g.g - 1.0), w * g.b, w * g.a);
}

// Smith masking of a Beckmann surface of roughness alpha seen at cos_t
// from the normal: Walter et al. 2007's rational fit (Eq. 27), the same as
// the ocean's sun lobe uses.
float gust_smith_g1(float cos_t, float alpha) {
  float c = clamp(cos_t, 1e-4, 1.0);
  float a = c / (max(alpha, 1e-4) * sqrt(max(1.0 - c * c, 1e-8)));
  if (a >= 1.6) return 1.0;
  return (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a);
}

// The share of the reflection a gust's extra slope variance hides behind
// neighbouring waves: G1(alpha_gust) / G1(alpha_base) <= 1, 1 at normal
// view and for no extra roughness. The renderers leave masking out of the
// sky's (and the lake's) reflection; inside a gust they apply its change,
// so a patch darkens at grazing views as much as its rougher facets hide --
// the classic dark cat's paw.
float gust_masking_change(float cos_v, float alpha2_base, float alpha2_gust) {
  return gust_smith_g1(cos_v, sqrt(alpha2_gust)) / gust_smith_g1(cos_v, sqrt(alpha2_base));
}
