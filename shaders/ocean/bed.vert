// A shallow sea's bed (ocean/bed_light.glsl), vertex stage: one square of
// side 2 u_bed_extent centred under the eye at y = -u_bed_depth, camera-
// relative as the sea's mesh (u_view_proj_rel: OceanFrame block), drawn as
// a 4-vertex strip from gl_VertexID. Under the water the fog hides it long
// before its edge.
#include "ocean_frame.glsl"
#include "../common/scene.glsl"
uniform float u_bed_depth;   // m below the mean level
uniform float u_bed_extent;  // m, half the square's side
out vec3 v_rel;              // position relative to the eye, m

void main() {
  vec2 corner = vec2((gl_VertexID & 1) != 0 ? 1.0 : -1.0, (gl_VertexID & 2) != 0 ? 1.0 : -1.0);
  v_rel = vec3(corner.x * u_bed_extent, -u_bed_depth - u_eye.y, corner.y * u_bed_extent);
  gl_Position = u_view_proj_rel * vec4(v_rel, 1.0);
}
