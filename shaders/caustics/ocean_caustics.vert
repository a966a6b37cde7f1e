// Caustics of the open sea, vertex stage (marea/gl/caustics.hpp,
// Caustics::update_ocean): one vertex of a grid over the sea's rest plane,
// displaced and tilted as the ocean draws it -- every cascade's displacement
// (lambda Dx, h, lambda Dz) and slopes, filtered at the grid's spacing, plus
// the extra layers (common/surface_layers.glsl) -- with the sun's ray
// refracted through its normal by Snell's law and followed to a flat bed at
// y = -u_bed_depth. The flat beam that gives the triangle its flux starts
// where the displaced facet's shadow along the sun meets the mean level: the
// flux a facet intercepts is the sun's irradiance times the facet's area
// projected along the sun onto a horizontal plane, so crests crowded by the
// choppy displacement (Jacobian < 1) catch less light per rest area and the
// mean over a period stays the flat sea's. caustics.frag compares the areas.
#include "common/surface_layers.glsl"
#define MAX_OCEAN_CASCADES 8
layout(location = 0) in vec2 a_grid;    // 0..1 over the surface grid
uniform vec4 u_surface_rect;            // x0, z0, side_x, side_z of the surface grid, m
uniform vec4 u_bed_rect;                // x0, z0, 1/side_x, 1/side_z of the caustics texture
uniform float u_cell_m;                 // grid spacing, m: the cascades' mip of that size
uniform vec3 u_caustics_sun;            // unit, toward the sun
uniform float u_bed_depth;              // m below the mean level y = 0
uniform float u_ocean_ior;              // refractive index of the sea
uniform sampler2DArray u_displacement;  // r = lambda Dx, g = h, b = lambda Dz (m)
uniform sampler2DArray u_slope_foam;    // r = dh/dx0, g = dh/dz0
uniform int u_cascade_count;            // 0 = a flat sea
uniform float u_resolution;             // n texels per cascade side
uniform float u_inv_patch[MAX_OCEAN_CASCADES];  // 1 / L_c
out vec2 v_flat;                        // where the flat beam meets the bed, xz m
out vec2 v_bent;                        // where this surface's ray meets the bed, xz m

void main() {
  vec2 rest = u_surface_rect.xy + a_grid * u_surface_rect.zw;
  vec3 p = vec3(rest.x, 0.0, rest.y);
  vec2 slope = vec2(0.0);
  // A constant bound (unrolled, constant offsets), as ocean.frag does.
  for (int c = 0; c < MAX_OCEAN_CASCADES; ++c) {
    if (c >= u_cascade_count) break;
    // Texel (i, j) sits at rest (i, j) L / n (ocean/surface.glsl); the mip
    // whose texels are one grid cell wide keeps the waves the grid resolves.
    vec3 uv = vec3(rest * u_inv_patch[c] + 0.5 / u_resolution, float(c));
    float lod = clamp(log2(max(u_cell_m * u_inv_patch[c] * u_resolution, 1e-6)), 0.0, log2(u_resolution));
    p += textureLod(u_displacement, uv, lod).xyz;
    slope += textureLod(u_slope_foam, uv, lod).xy;
  }
  if (u_layer_count > 0) {
    p += layers_displacement(rest);
    slope += layers_slope(rest, vec2(0.0), vec2(0.0));
  }
  vec3 n = normalize(vec3(-slope.x, 1.0, -slope.y));  // as ocean.frag's shading normal
  // Snell's law for the sun's ray (air into the sea), through this facet and
  // through the flat mean level.
  vec3 t_flat = refract(-u_caustics_sun, vec3(0.0, 1.0, 0.0), 1.0 / u_ocean_ior);
  vec3 t = refract(-u_caustics_sun, n, 1.0 / u_ocean_ior);
  if (t.y > -1e-3) t = t_flat;  // a facet the sun grazes from behind: no light bent sideways
  float bed_y = -u_bed_depth;
  v_bent = (p + max(p.y - bed_y, 0.0) / -t.y * t).xz;
  // The facet's shadow along the sun on the mean level, then the flat beam.
  vec3 q = p - u_caustics_sun * (p.y / u_caustics_sun.y);
  v_flat = (q + u_bed_depth / -t_flat.y * t_flat).xz;
  vec2 uv = (v_bent - u_bed_rect.xy) * u_bed_rect.zw;
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
