// Caustics, vertex stage (marea/gl/caustics.hpp): one vertex of a grid over
// the water surface. The sun's ray is refracted through the surface normal
// here -- the lake's ripples (lake/ripples.glsl), its surface layers' slopes
// and displacement (common/surface_layers.glsl) and the gusts, as the water
// is drawn -- and followed down to the bed (the terrain height map); the
// same ray through a flat surface is followed too. The vertex lands where
// the refracted ray meets the bed, in the caustics texture's square; the
// fragment stage compares the two beams' areas (Wallace 2011).
// The LakeWater block (binding 10) gives the ripples' constants, the water
// level and the ior; the surface grid and the texture's square come as
// uniforms.
#include "common/surface_layers.glsl"
#include "common/gusts.glsl"
#include "lake/ripples.glsl"
layout(location = 0) in vec2 a_grid;  // 0..1 over the surface grid
uniform vec4 u_surface_rect;          // x0, z0, side_x, side_z of the surface grid, m
uniform vec4 u_bed_rect;              // x0, z0, 1/side_x, 1/side_z of the caustics texture
uniform float u_cell_m;               // grid spacing, m: the ripples shorter than ~3 cells are left out
uniform vec3 u_caustics_sun;          // unit, toward the sun
uniform sampler2D u_heightmap;        // terrain height, m (u_heightmap_rect)
out vec2 v_flat;                      // where the flat surface's ray meets the bed, xz m
out vec2 v_bent;                      // where this surface's ray meets the bed, xz m
#ifdef CAUSTICS_RGB
// Dispersion: the same for each channel's n (caustics_rgb.geom emits the
// triangle once per channel); the normal above is computed once for all three.
uniform vec3 u_ior_rgb;
out vec2 v_flat_r, v_flat_g, v_flat_b;
out vec2 v_bent_r, v_bent_g, v_bent_b;
#endif

float bed_height(vec2 xz) { return textureLod(u_heightmap, (xz - u_heightmap_rect.xy) * u_heightmap_rect.zw, 0.0).r; }

// Follows the ray p + s t (t.y < 0) to the bed: the depth under the last
// landing point stands for the depth along the way (a fixed-point step,
// exact over a flat bed; three steps settle over the gentle basin).
vec3 to_bed(vec3 p, vec3 t) {
  float s = max(p.y - bed_height(p.xz), 0.0) / -t.y;
  for (int k = 0; k < 3; ++k) s = max(p.y - bed_height(p.xz + s * t.xz), 0.0) / -t.y;
  return p + s * t;
}

void main() {
  vec2 rest = u_surface_rect.xy + a_grid * u_surface_rect.zw;
  vec3 p = vec3(rest.x, u_water_level, rest.y);
  vec3 flat_p = p;
  if (u_layer_count > 0) p += layers_displacement(rest);
  // The surface's normal, as lake.frag builds it: ripples (filtered at the
  // grid's spacing), gusts, then the layers' slopes (small-slope sum).
  vec3 n = vec3(0.0, 1.0, 0.0);
  if (u_ripple_strength > 0.0) {
    float unresolved;
    n = ripple_normal(p.xz, u_cell_m, unresolved);
    if (u_gust_on != 0) {
      float m = max(gust_at(p.xz).g, 0.0);
      n = normalize(vec3(n.x * sqrt(m), n.y, n.z * sqrt(m)));
    }
  }
  if (u_layer_count > 0) {
    vec2 s = layers_slope(rest, vec2(0.0), vec2(0.0));
    n = normalize(vec3(n.x / n.y - s.x, 1.0, n.z / n.y - s.y));
  }
  // Snell's law for the sun's ray (from the air into the water).
  vec3 t_flat = refract(-u_caustics_sun, vec3(0.0, 1.0, 0.0), 1.0 / u_ior);
  vec3 t = refract(-u_caustics_sun, n, 1.0 / u_ior);
  if (t.y > -1e-3) t = t_flat;  // a facet the sun grazes from behind: no light bent sideways
  v_flat = to_bed(flat_p, t_flat).xz;
  v_bent = to_bed(p, t).xz;
#ifdef CAUSTICS_RGB
  vec2 f[3], b[3];
  for (int c = 0; c < 3; ++c) {
    vec3 tf = refract(-u_caustics_sun, vec3(0.0, 1.0, 0.0), 1.0 / u_ior_rgb[c]);
    vec3 tc = refract(-u_caustics_sun, n, 1.0 / u_ior_rgb[c]);
    if (tc.y > -1e-3) tc = tf;
    f[c] = to_bed(flat_p, tf).xz;
    b[c] = to_bed(p, tc).xz;
  }
  v_flat_r = f[0]; v_flat_g = f[1]; v_flat_b = f[2];
  v_bent_r = b[0]; v_bent_g = b[1]; v_bent_b = b[2];
#endif
  vec2 uv = (v_bent - u_bed_rect.xy) * u_bed_rect.zw;
  gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
