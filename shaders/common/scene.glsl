// Per-pass uniforms of every scene program (terrain, objects): the camera
// (or cube map face) transform and a clip plane that keeps what is above
// (reflection capture) or below (refraction capture) the water.
uniform mat4 u_view_proj;
uniform vec4 u_clip_plane = vec4(0.0, 0.0, 0.0, 1.0);  // kept where dot(plane, (p, 1)) >= 0
