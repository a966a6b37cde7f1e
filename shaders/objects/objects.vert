// The scene's objects (posts, rock, buoy): one static mesh in world space
// with a per-vertex albedo.
#include "common/scene.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec3 a_albedo;
out vec3 v_world;
out vec3 v_normal;
out vec3 v_albedo;

void main() {
  v_world = a_position;
  v_normal = a_normal;
  v_albedo = a_albedo;
  gl_ClipDistance[0] = dot(u_clip_plane, vec4(a_position, 1.0));
  gl_Position = u_view_proj * vec4(a_position, 1.0);
}
