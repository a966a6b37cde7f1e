// The soft waterline of the lake renderer's own objects (posts, rock,
// buoy): their depth, drawn alone into a texture of the viewport
// (LakeDrawParams::objects_depth), gives the water in front of them along
// the view at this pixel, and the water's edge fades over its first
// centimetres (common/water_edge.glsl) as it does into the terrain and the
// caller's scene. Without the texture, nothing changes.
uniform sampler2D u_objects_depth;    // window depth of the objects alone, the main view's convention
uniform int u_objects_depth_on = 0;   // 1: bound
uniform mat4 u_objects_inv_view_proj; // the main view's inverse projection * view (world)
uniform vec4 u_objects_viewport;      // x, y, w, h of the window the texture covers, px
uniform int u_objects_zero_to_one;    // 1: depth range 0..1 (glClipControl), else -1..1
uniform float u_objects_far_depth;    // the window depth of "nothing drawn" (0 with reversed Z)

// The water between the surface point p (world m) and the object behind it
// along the view, m, or `otherwise_m` where no object lies there under the
// surface.
float water_before_objects(vec3 p, float otherwise_m) {
  if (u_objects_depth_on == 0) return otherwise_m;
  vec2 uv = (gl_FragCoord.xy - u_objects_viewport.xy) / u_objects_viewport.zw;
  float d = textureLod(u_objects_depth, uv, 0.0).r;
  if (abs(d - u_objects_far_depth) < 1e-7) return otherwise_m;
  float z = u_objects_zero_to_one != 0 ? d : 2.0 * d - 1.0;
  vec4 w = u_objects_inv_view_proj * vec4(uv * 2.0 - 1.0, z, 1.0);
  vec3 b = w.xyz / w.w;
  return b.y <= p.y ? min(otherwise_m, distance(b, p)) : otherwise_m;
}
