// The displacement of one cascade where the mesh magnifies its texture
// (mip level 0), as the CPU queries read it: Catmull-Rom bicubic over the
// 4 x 4 texels around the point (Catmull & Rom 1974; the cubic convolution
// of Keys 1981, a = -1/2), periodic -- the kernel marea::Ocean::query uses
// (src/sim/query.cpp), so a body's waterline and the drawn surface agree.
// Hardware bilinear filtering, which the coarser levels keep, reads a wave
// of 4 texels up to 30 % lower between its texels.
// Needs surface.glsl (u_displacement, u_resolution) included first.

vec4 catmull_rom_weights(float t) {
  float t2 = t * t, t3 = t2 * t;
  return 0.5 * vec4(-t3 + 2.0 * t2 - t, 3.0 * t3 - 5.0 * t2 + 2.0, -3.0 * t3 + 4.0 * t2 + t, t3 - t2);
}

// uv as cascade_uv_rel gives it (texel i at uv = (i + 0.5) / n).
vec3 displacement_catmull_rom(vec3 uv) {
  int n = int(u_resolution);
  int mask = n - 1;  // n is a power of two: & wraps negative indices too (two's complement)
  vec2 t = uv.xy * u_resolution - 0.5;
  vec2 i0 = floor(t);
  vec2 f = t - i0;
  vec4 wu = catmull_rom_weights(f.x), wv = catmull_rom_weights(f.y);
  ivec2 b = ivec2(i0) - 1;
  int layer = int(uv.z);
  vec3 s = vec3(0.0);
  for (int y = 0; y < 4; ++y) {
    int row = (b.y + y) & mask;
    vec3 r = wu.x * texelFetch(u_displacement, ivec3((b.x) & mask, row, layer), 0).xyz +
             wu.y * texelFetch(u_displacement, ivec3((b.x + 1) & mask, row, layer), 0).xyz +
             wu.z * texelFetch(u_displacement, ivec3((b.x + 2) & mask, row, layer), 0).xyz +
             wu.w * texelFetch(u_displacement, ivec3((b.x + 3) & mask, row, layer), 0).xyz;
    s += wv[y] * r;
  }
  return s;
}
