// The simulation's textures as the ocean's vertex and fragment stages read
// them (marea/gl/ocean_simulation.hpp): one layer per cascade, texel (i, j)
// at rest position (i, j) L_c / n, so rest position x samples at
// uv = x / L_c + 0.5 / n. Per-cascade constants come from the renderer.
#define MAX_CASCADES 8
uniform sampler2DArray u_displacement;  // r = lambda Dx, g = h, b = lambda Dz (m)
uniform sampler2DArray u_slope_foam;    // r = dh/dx0, g = dh/dz0, b = Jacobian, a = foam
uniform int u_cascades = 0;             // layers in use, 0 = flat sea
uniform float u_resolution = 256.0;     // n
uniform float u_max_lod = 8.0;          // log2(n), the last mip
uniform float u_inv_patch[MAX_CASCADES];   // 1 / L_c, 1/m
uniform float u_texel_m[MAX_CASCADES];     // L_c / n, m
uniform float u_longest_m[MAX_CASCADES];   // 2 pi / k_lo, longest wave of the cascade's band, m
uniform float u_slope_var[MAX_CASCADES];   // mean-square slope of the band (both axes)
uniform float u_log_band[MAX_CASCADES];    // ln(k_hi / k_lo) of the band

vec3 cascade_uv(vec2 rest, int c) { return vec3(rest * u_inv_patch[c] + 0.5 / u_resolution, float(c)); }

// Weight of cascade c in the geometry of a mesh whose local cell is `cell`
// metres: 1 while its longest wave spans 4 cells or more, 0 at 2 cells
// (Nyquist) and below; the slopes of what is faded remain in the normals.
float geometry_weight(int c, float cell) { return clamp(0.5 * u_longest_m[c] / cell - 1.0, 0.0, 1.0); }

// The mip level whose texels are `size_m` wide for cascade c.
float cascade_lod(int c, float size_m) { return clamp(log2(max(size_m, 1e-6) / u_texel_m[c]), 0.0, u_max_lod); }
