// The ocean's vertex stage: a vertex of the LOD lattice (marea/ocean_mesh.hpp)
// placed on its level, geomorphed toward the next coarser level with the
// distance from the camera (the CPU twin is marea::morph_vertex, whose tests
// prove the ring borders meet exactly), then displaced by every cascade
// whose waves the local cell can carry: P = (x + lambda Dx, h, z + lambda Dz).
// Per-frame constants (u_view_proj_rel, u_half2, u_skirt_scale, the
// cascades) come from the OceanFrame block, u_eye from ScenePass.
#include "surface.glsl"
#include "catmull_rom.glsl"
#include "../common/scene.glsl"
#include "../common/surface_layers.glsl"
layout(location = 0) in vec3 a_lattice;  // i, j (0..4M), far (1 = the skirt's far ring)

uniform vec2 u_centre_rel;     // the level's snapped centre minus the eye (x, z), m (from doubles)
uniform float u_cell;          // the level's cell, m
uniform float u_morph_start;   // m, Chebyshev distance where the morph starts
uniform float u_morph_end;     // m, where the vertex has become the coarser level's
uniform float u_alt_morph;     // floor on the morph (finest level at altitude), 0..1

out vec3 v_rel;        // displaced position relative to the eye, m
out vec2 v_rest;       // rest position (x0, z0), world m (float: for the layers and gusts)
out vec2 v_rest_rel;   // rest position minus the eye's (x, z), m: where the cascades are sampled
out float v_height;    // displaced height h, m
out vec2 v_geo_slope;  // slopes carried by the geometry (the cascades it keeps)

void main() {
  vec2 g = a_lattice.xy;
  // Morph factor from the Chebyshev distance of the unmorphed rest position.
  // Camera-relative throughout (surface.glsl): precise at any distance from the origin.
  vec2 rest0 = u_centre_rel + (g - u_half2) * u_cell;
  vec2 dcam = abs(rest0);
  float m = clamp((max(dcam.x, dcam.y) - u_morph_start) / (u_morph_end - u_morph_start), 0.0, 1.0);
  m = max(m, u_alt_morph);
  // Odd lattice coordinates slide toward the even neighbour below.
  vec2 gm = g - 2.0 * fract(g * 0.5) * m;
  vec2 rest = u_centre_rel + (gm - u_half2) * u_cell;
  float cell = u_cell * (1.0 + m);  // continuous across level borders
  if (a_lattice.z > 0.5) {
    // The skirt's far ring: flat, far beyond the last ring (toward the horizon).
    rest = u_centre_rel + (g - u_half2) * (u_cell * u_skirt_scale);
    cell = 1e9;
  }
  vec3 p = vec3(rest.x, 0.0, rest.y);  // relative to the eye's (x, z); y absolute
  vec2 slope = vec2(0.0);
  for (int c = 0; c < u_cascades; ++c) {
    float w = geometry_weight(c, cell);
    if (w <= 0.0) continue;
    // Mip level of the local cell: the texture filters out waves shorter
    // than the cell before the fade removes the whole cascade.
    float lod = cascade_lod(c, cell);
    vec3 uv = cascade_uv_rel(rest, c);
    vec3 d = textureLod(u_displacement, uv, lod).xyz;
    // Magnified: the CPU queries' bicubic (catmull_rom.glsl), faded into the mips over the first level.
    if (lod < 1.0) d = mix(displacement_catmull_rom(uv), d, lod);
    p += w * d;
    slope += w * textureLod(u_slope_foam, uv, lod).xy;
  }
  // Extra layers (dynamic waves, deformers) on top, at the same rest position.
  vec2 rest_world = rest + u_eye.xz;  // world rectangles: as precise as a float world position
  if (u_layer_count > 0) {
    p += layers_displacement(rest_world);
    slope += layers_slope(rest_world, vec2(0.0), vec2(0.0));
  }
  v_rest = rest_world;
  v_rest_rel = rest;
  v_height = p.y;
  v_geo_slope = slope;
  v_rel = p - vec3(0.0, u_eye.y, 0.0);
  gl_Position = u_view_proj_rel * vec4(v_rel, 1.0);
}
