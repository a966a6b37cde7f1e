// Per-pass constants of every scene program (terrain, objects, ocean): the
// camera (or cube map face) transform, a clip plane that keeps what is
// above (reflection capture) or below (refraction capture) the water, the
// eye, and the sun and sky light of common/lighting.glsl. One std140 block
// at binding 8, filled once per pass; its C++ twin is ScenePassBlock
// (src/gl/uniform_blocks.hpp), checked member by member by
// tests/gl/uniform_blocks_gl_test.cpp.
layout(std140, binding = 8) uniform ScenePass {
  mat4 u_view_proj;
  vec4 u_clip_plane;         // kept where dot(plane, (p, 1)) >= 0; (0, 0, 0, 1) keeps all
  vec3 u_eye;                // camera (or capture point), world m
  float u_sky_ambient_lod;   // mip of u_sky sampled for ambient light
  vec3 u_sun_dir;            // unit, toward the sun
  float u_visibility_m;      // meteorological visibility, m (Koschmieder)
  vec3 u_sun_irradiance;     // klux, linear sRGB, at normal incidence
};
