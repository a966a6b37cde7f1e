// PlanarReflection's lookups (marea/gl/planar_reflection.hpp): the capture
// from the mirrored camera, read at the surface point's own screen position
// moved by the rippled normal's distortion, and the capture of what lies
// under the water, read where the refracted ray meets the bed.
//
// Distortion: the flat mirror sends the ray at p along r0 to the reflected
// point q0 = p + d r0 (d from the capture's depth). A rippled normal sends
// it along r; the lookup follows r for the same distance, q = p + d r, and
// reads the capture where the main camera sees q's mirror image. The offset
// is the projection of d (r - r0): proportional to the normal's horizontal
// tilt (r - r0 = 2 [(n.i) n - (y.i) y]) and to the distance to what is
// reflected; exact for a flat surface (q = q0 lies under p's own pixel).
// Where the mirror shows the sky at p (window depth 1: nothing drawn), d is
// infinite: the lookup reads the capture at the vanishing point of r's
// mirror image, which shows the sky along r. Where q's image leaves the
// screen, or for rays that cross the surface, the sky cube map along r (at
// infinity that is the exact reflection); without a sky, the capture
// clamped to the screen.
//
// Roughness: the slope variance alpha^2 the pixel does not resolve (a
// Beckmann lobe: per-axis slope std alpha / sqrt 2, doubled by reflection)
// spreads the reflected rays over sqrt(2) alpha rad per axis. At the
// distance d past p, seen from the mirrored eye |p - eye| + d away, that
// covers sigma = sqrt(2) alpha d / (|p - eye| + d) rad of the view (alpha
// itself for the sky); the capture is read at the mip whose boxes of 2^l
// texels have that std (2^l / sqrt 12 = sigma / texel angle). The tilt
// across the plane of incidence turns the reflected ray by only cos(theta_i)
// of that, so the blur is sigma along the view's vertical and
// sigma cos(theta_i) across it (reflections streak vertically at grazing
// angles): four reads spread along the vertical box, each from the mip of
// the larger of the cross box and a quarter of the vertical one.
uniform sampler2D u_planar_colour;      // linear radiance, kcd/m^2, in the main view's orientation
uniform sampler2D u_planar_depth;       // its window depth (0..1; 1 = nothing drawn)
uniform samplerCube u_planar_sky;       // the renderer's sky, x u_planar_sky_scale -> kcd/m^2
uniform float u_planar_sky_scale = 1.0;
uniform int u_planar_has_sky = 0;
uniform mat4 u_planar_view_proj;        // world -> the main camera's clip space
uniform mat4 u_planar_inv_reflection;   // the reflection capture's clip space -> world
uniform float u_planar_level;           // the mirror plane y, m
uniform float u_planar_side = 1.0;      // +1: the camera (and the mirrored world) above the water
uniform vec3 u_planar_eye;             // the main camera, world m
uniform float u_planar_texel_angle = 1e-3;  // rad one capture texel spans (view centre)
uniform sampler2D u_planar_refraction;  // linear radiance of what lies beyond the water, the main camera's view
uniform int u_planar_has_refraction = 0;

// Where the main camera sees the homogeneous world point q (w = 0: a
// direction, its vanishing point), uv 0..1; false behind the camera.
bool planar_uv(vec4 q, out vec2 uv) {
  vec4 c = u_planar_view_proj * q;
  uv = c.w > 0.0 ? c.xy / c.w * 0.5 + 0.5 : vec2(-1.0);
  return c.w > 0.0;
}

// Written without texture reads in branches: llvmpipe runs branches under
// an execution mask (measured: a version with its fallbacks' reads in
// branches cost as much as if every pixel took all of them). Three reads:
// the depth at p, the capture at the moved point, the sky along r.
vec3 reflection_radiance(vec3 p, vec3 r, float alpha) {
  vec2 uv0;
  bool ok = planar_uv(vec4(p, 1.0), uv0) && r.y * u_planar_side > 0.0;  // else a ray through the surface
  uv0 = clamp(uv0, 0.0, 1.0);
  // The reflected point of the flat mirror, q0 = p + d r0, from the capture's depth.
  float z = textureLod(u_planar_depth, uv0, 0.0).r;
  bool far = z >= 1.0;  // the sky: at infinity
  vec4 w = u_planar_inv_reflection * vec4(uv0 * 2.0 - 1.0, (far ? 0.0 : z) * 2.0 - 1.0, 1.0);
  float d = distance(w.xyz / w.w, p);
  // Follow r as far, then mirror; for the sky, r's own direction mirrored
  // (whose vanishing point in the capture shows the sky along r exactly).
  vec3 q = p + d * r;
  vec4 qh = far ? vec4(r.x, -r.y, r.z, 0.0) : vec4(q.x, 2.0 * u_planar_level - q.y, q.z, 1.0);
  vec2 uv;
  ok = planar_uv(qh, uv) && ok;
  ok = ok && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0)));
  float sigma = 1.41421356 * alpha * (far ? 1.0 : d / max(d + distance(p, u_planar_eye), 1e-3));
  vec2 size = vec2(textureSize(u_planar_colour, 0));
  float box = 3.4641016 * sigma / u_planar_texel_angle;  // texels along the view's vertical
  float lod = log2(max(max(box * abs(r.y), 0.25 * box), 1.0));
  vec2 uv_c = clamp(uv, 0.0, 1.0);
  vec3 captured = vec3(0.0);
  for (int k = 0; k < 4; ++k) {
    vec2 at = vec2(uv_c.x, clamp(uv_c.y + (float(k) - 1.5) * 0.25 * box / size.y, 0.0, 1.0));
    captured += 0.25 * textureLod(u_planar_colour, at, lod).rgb;
  }
  vec3 sky = textureLod(u_planar_sky, r, 0.0).rgb * u_planar_sky_scale;
  return ok || u_planar_has_sky == 0 ? captured : sky;
}

vec3 refraction_radiance(vec3 p, vec3 t, float path_m) {
  if (u_planar_has_refraction == 0)
    return u_planar_has_sky != 0 ? textureLod(u_planar_sky, t, 0.0).rgb * u_planar_sky_scale : vec3(0.0);
  // The bed point the refracted ray reaches, as the main camera sees it
  // (clamped to the screen's edge: the bed goes on there).
  vec2 uv;
  if (!planar_uv(vec4(p + t * path_m, 1.0), uv)) planar_uv(vec4(p, 1.0), uv);
  return textureLod(u_planar_refraction, clamp(uv, 0.0, 1.0), 0.0).rgb;
}
