// The simulation's textures as the ocean's vertex and fragment stages read
// them (marea/gl/ocean_simulation.hpp): one layer per cascade, texel (i, j)
// at rest position (i, j) L_c / n, so rest position x samples at
// uv = x / L_c + 0.5 / n. Per-cascade constants (u_cascade[c]) come from
// the OceanFrame block.
#include "ocean_frame.glsl"
uniform sampler2DArray u_displacement;  // r = lambda Dx, g = h, b = lambda Dz (m)
uniform sampler2DArray u_slope_foam;    // r = dh/dx0, g = dh/dz0, b = Jacobian, a = foam

vec3 cascade_uv(vec2 rest, int c) { return vec3(rest * u_cascade[c].inv_patch + 0.5 / u_resolution, float(c)); }

// Far from the origin a float world position has lost the centimetres the
// finest cascades need (0.06 m steps at 1000 km, 1 m at 10 000 km): the
// sea turns to speckle. So the stages carry rest positions relative to the
// eye, and the CPU reduces the eye modulo each cascade's period in double
// precision: u_eye_phase[c] = frac(eye.xz / L_c). The uv below is the
// world one's up to a whole number of periods (the texture repeats).
uniform vec2 u_eye_phase[MAX_CASCADES];
vec3 cascade_uv_rel(vec2 rest_rel, int c) {
  return vec3(rest_rel * u_cascade[c].inv_patch + u_eye_phase[c] + 0.5 / u_resolution, float(c));
}
// Weight of cascade c in the geometry of a mesh whose local cell is `cell`
// metres: 1 while its longest wave spans 4 cells or more, 0 at 2 cells
// (Nyquist) and below; the slopes of what is faded remain in the normals.
float geometry_weight(int c, float cell) { return clamp(0.5 * u_cascade[c].longest_m / cell - 1.0, 0.0, 1.0); }

// The mip level whose texels are `size_m` wide for cascade c.
float cascade_lod(int c, float size_m) { return clamp(log2(max(size_m, 1e-6) / u_cascade[c].texel_m), 0.0, u_max_lod); }
