// What the surface mirrors to an eye under the water (total internal
// reflection outside Snell's window, the weak reflection inside it): the
// water below along the reflected ray r from the surface point. The first
// of: the caller's scene (FrameTarget's scene textures) met by marching r
// in screen space against its depth, the floor the caller gives (the
// ocean's flat bed: ocean/bed_light.glsl), and beyond both the deep body's
// in-scattered radiance -- each seen through the water between it and the
// surface (Beer-Lambert with the Underwater block's sigma and L_w, as
// underwater.glsl). Needs common/underwater.glsl and
// common/scene_refraction.glsl.

// Radiance l seen through s metres of water (in-scattering fills the loss).
vec3 underwater_segment(vec3 l, float s) {
  vec3 t = exp(-u_uw_extinction * max(s, 0.0));
  return l * t + u_uw_radiance * (1.0 - t);
}

// The caller's scene along r from p_rel (relative to the eye), marched in
// screen space in 12 steps growing geometrically to max_m: the first step
// point that lies behind the scene's depth there, under the water, is the
// hit. False without scene textures, off screen or with nothing met.
bool scene_mirrored(vec3 p_rel, vec3 r, float max_m, out vec3 radiance, out float path_m) {
  radiance = vec3(0.0);
  path_m = 0.0;
  if (u_scene_refraction == 0) return false;
  float s = 0.05;
  float grow = pow(max(max_m, 0.1) / 0.05, 1.0 / 11.0);
  for (int k = 0; k < 12; ++k, s *= grow) {
    vec3 q = p_rel + r * s;
    if (q.y + u_uw_eye.y > u_uw_level) break;
    vec4 clip = u_scene_view_proj_rel * vec4(q, 1.0);
    if (clip.w <= 0.0) break;
    vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) break;
    vec3 b;
    if (scene_point_rel(uv, b) && dot(b, b) < dot(q, q) && b.y + u_uw_eye.y <= u_uw_level) {
      radiance = scene_radiance(uv);
      path_m = s;
      return true;
    }
  }
  return false;
}

// The radiance the reflected ray r (unit, downward) brings up to the
// surface point p_rel: the caller's scene if it is met before the floor,
// else the floor (floor_radiance as lit where it lies, floor_m along r;
// floor_m <= 0: no floor), else the deep body.
vec3 underwater_below(vec3 p_rel, vec3 r, float floor_m, vec3 floor_radiance) {
  float reach = floor_m > 0.0 ? floor_m : 60.0;
  vec3 l_scene;
  float s_scene;
  if (scene_mirrored(p_rel, r, reach, l_scene, s_scene)) return underwater_segment(l_scene, s_scene);
  if (floor_m > 0.0) return underwater_segment(floor_radiance, floor_m);
  return u_uw_radiance;
}
