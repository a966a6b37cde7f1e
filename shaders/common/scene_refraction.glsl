// The caller's opaque scene seen through the water (FrameTarget::
// scene_colour / scene_depth, marea/gl/frame.hpp): screen-space refraction.
// From the surface point P the view ray continues to the scene point B
// behind it (the depth texture); the refracted ray T is followed for the
// same distance, P + |B - P| T, and that point's pixel is what shows (one
// step of the usual screen-space approximation: exact for a flat object at
// that distance). Where the bent pixel leaves the screen, or shows
// something in front of the surface, the unbent pixel is used.
// Positions are relative to the eye (camera-relative, as the ocean draws).
// Needs common/tonemap.glsl (u_display, u_exposure) for the decoding.
uniform sampler2D u_scene_colour;        // in the frame's output encoding
uniform sampler2D u_scene_depth;         // window depth, the frame's convention
// One std140 block at binding 17, filled for each water draw
// (src/gl/scene_refraction.cpp); its C++ twin is SceneRefractionBlock
// (src/gl/uniform_blocks.hpp), checked by tests/gl/uniform_blocks_gl_test.cpp.
layout(std140, binding = 17) uniform SceneRefraction {
  mat4 u_scene_view_proj_rel;      // projection * view * translate(eye)
  mat4 u_scene_inv_view_proj_rel;  // its inverse
  vec2 u_scene_inv_size;           // 1 / texture size, px
  int u_scene_refraction;          // 1: the textures above are bound
  int u_scene_depth_zero_to_one;
  float u_scene_far_depth;         // the window depth of "nothing there" (0 with reversed Z)
};

vec3 srgb_to_linear(vec3 c) {
  bvec3 lo = lessThanEqual(c, vec3(0.04045));
  vec3 hi = pow((c + 0.055) / 1.055, vec3(2.4));
  return mix(hi, c / 12.92, vec3(lo));
}

// The inverse of aces_narkowicz: y (c x^2 + d x + e) = a x^2 + b x, the
// positive root; y is kept below the curve's asymptote 2.51 / 2.43 > 1.
vec3 aces_narkowicz_inverse(vec3 y) {
  const float a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14;
  y = clamp(y, vec3(0.0), vec3(0.995));
  vec3 qa = a - c * y, qb = b - d * y, qc = -e * y;
  return (-qb + sqrt(qb * qb - 4.0 * qa * qc)) / (2.0 * qa);
}

// Linear radiance, kcd/m^2, of the caller's colour at uv.
vec3 scene_radiance(vec2 uv) {
  vec3 c = textureLod(u_scene_colour, uv, 0.0).rgb;
  if (u_display == 2) return c / u_exposure;
  return aces_narkowicz_inverse(srgb_to_linear(c)) / u_exposure;
}

// The scene point at uv, relative to the eye; false where nothing was drawn.
bool scene_point_rel(vec2 uv, out vec3 rel) {
  float d = textureLod(u_scene_depth, uv, 0.0).r;
  rel = vec3(0.0);
  if (abs(d - u_scene_far_depth) < 1e-7) return false;
  float z = u_scene_depth_zero_to_one != 0 ? d : 2.0 * d - 1.0;
  vec4 w = u_scene_inv_view_proj_rel * vec4(uv * 2.0 - 1.0, z, 1.0);
  rel = w.xyz / w.w;
  return true;
}

// What the caller's scene shows along the refracted ray t from the surface
// point p_rel (this fragment): its radiance, the path length through the
// water to it, m, and how deep it lies under the surface point, m. False
// where the scene has nothing below the surface here (the caller's sky or
// a cleared depth): the water's own refraction stands.
bool scene_refracted(vec3 p_rel, vec3 t, out vec3 radiance, out float path_m, out float depth_m) {
  radiance = vec3(0.0);
  path_m = 0.0;
  depth_m = 0.0;
  if (u_scene_refraction == 0) return false;
  vec2 uv = gl_FragCoord.xy * u_scene_inv_size;
  vec3 b;
  if (!scene_point_rel(uv, b) || b.y > p_rel.y) return false;
  vec3 bent = p_rel + t * distance(b, p_rel);
  vec4 clip = u_scene_view_proj_rel * vec4(bent, 1.0);
  vec2 uv_t = clip.w > 0.0 ? clip.xy / clip.w * 0.5 + 0.5 : vec2(-1.0);
  vec3 bt;
  if (any(lessThan(uv_t, vec2(0.0))) || any(greaterThan(uv_t, vec2(1.0))) || !scene_point_rel(uv_t, bt) ||
      bt.y > p_rel.y) {
    uv_t = uv;  // the bent pixel is off screen or shows something above the surface
    bt = b;
  }
  radiance = scene_radiance(uv_t);
  path_m = distance(bt, p_rel);
  depth_m = max(p_rel.y - bt.y, 0.0);
  return true;
}
