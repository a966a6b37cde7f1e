// Extra displacement layers over world rectangles (marea/gl/surface_inputs.hpp):
// dynamic waves and other deformers added to the water surface. Texture
// (u, v) = ((x, z) - origin) / size; each layer fades to zero over its
// fade band inside the edges, so no seam shows where it ends.
#define MAX_SURFACE_LAYERS 2
// One sampler per slot, not sampler arrays (Mesa 22's llvmpipe crashes
// compiling a sampler array indexed in a loop).
uniform sampler2D u_layer_displacement0, u_layer_displacement1;  // rgb = (dx, dy, dz), m; a = foam coverage
uniform sampler2D u_layer_slopes0, u_layer_slopes1;              // rg = (d eta/dx, d eta/dz)
// One std140 block at binding 18, filled for each water draw
// (src/gl/surface_layers.cpp); its C++ twin is SurfaceLayersBlock
// (src/gl/uniform_blocks.hpp), checked by tests/gl/uniform_blocks_gl_test.cpp.
layout(std140, binding = 18) uniform SurfaceLayers {
  int u_layer_count;
  vec4 u_layer_rect[MAX_SURFACE_LAYERS];         // x0, z0, 1/size_x, 1/size_z
  vec2 u_layer_fade[MAX_SURFACE_LAYERS];         // fade width in (u, v)
  float u_layer_weight[MAX_SURFACE_LAYERS];
  int u_layer_has_slopes[MAX_SURFACE_LAYERS];
};

// 0 outside the rectangle, 1 inside the fade band, smooth in between.
float layer_weight(int i, vec2 uv) {
  vec2 edge = min(uv, 1.0 - uv);
  if (edge.x < 0.0 || edge.y < 0.0) return 0.0;
  vec2 f = u_layer_fade[i];
  float wx = f.x > 0.0 ? smoothstep(0.0, f.x, edge.x) : 1.0;
  float wz = f.y > 0.0 ? smoothstep(0.0, f.y, edge.y) : 1.0;
  return wx * wz * u_layer_weight[i];
}

vec2 layer_uv(int i, vec2 xz) { return (xz - u_layer_rect[i].xy) * u_layer_rect[i].zw; }

vec3 layer_displacement(int i, sampler2D tex, vec2 xz) {
  vec2 uv = layer_uv(i, xz);
  float w = layer_weight(i, uv);
  return w > 0.0 ? w * textureLod(tex, uv, 0.0).xyz : vec3(0.0);
}

// Sum of the layers' displacement at rest position xz, m.
vec3 layers_displacement(vec2 xz) {
  vec3 d = vec3(0.0);
  if (u_layer_count > 0) d += layer_displacement(0, u_layer_displacement0, xz);
  if (u_layer_count > 1) d += layer_displacement(1, u_layer_displacement1, xz);
  return d;
}

float layer_foam(int i, sampler2D tex, vec2 xz) {
  vec2 uv = layer_uv(i, xz);
  float w = layer_weight(i, uv);
  return w > 0.0 ? w * textureLod(tex, uv, 0.0).a : 0.0;
}

// Sum of the layers' foam coverage at xz (wake and splash foam), >= 0.
float layers_foam(vec2 xz) {
  float f = 0.0;
  if (u_layer_count > 0) f += layer_foam(0, u_layer_displacement0, xz);
  if (u_layer_count > 1) f += layer_foam(1, u_layer_displacement1, xz);
  return max(f, 0.0);
}

vec2 layer_slope(int i, sampler2D tex, vec2 xz, vec2 dx, vec2 dy) {
  if (u_layer_has_slopes[i] == 0) return vec2(0.0);
  vec2 uv = layer_uv(i, xz);
  float w = layer_weight(i, uv);
  vec2 k = u_layer_rect[i].zw;
  return w > 0.0 ? w * textureGrad(tex, uv, dx * k, dy * k).xy : vec2(0.0);
}

// Sum of the layers' height slopes at xz (the fade's own gradient is
// neglected: it is spread over the fade band, small against the waves').
// dx, dy: the footprint of a pixel on the plane (dFdx/dFdy of xz, taken in
// uniform control flow by the caller); zero in a vertex stage (level 0).
vec2 layers_slope(vec2 xz, vec2 dx, vec2 dy) {
  vec2 s = vec2(0.0);
  if (u_layer_count > 0) s += layer_slope(0, u_layer_slopes0, xz, dx, dy);
  if (u_layer_count > 1) s += layer_slope(1, u_layer_slopes1, xz, dx, dy);
  return s;
}
