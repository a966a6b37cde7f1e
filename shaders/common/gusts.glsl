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
