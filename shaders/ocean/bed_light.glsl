// A shallow sea's flat bed (OceanRenderSettings::bed_depth_m): sand at
// y = -u_bed_depth, its direct sunlight multiplied by the caustics of the
// sea's surface (Caustics::update_ocean: E / E_flat on the bed). Included
// by ocean.frag (the bed seen through the surface from above) and bed.frag
// (the bed drawn for an eye under the water). Needs common/lighting.glsl
// (shade_lambert), common/water_column.glsl and common/underwater.glsl
// before it.
uniform int u_bed_on;               // 1: there is a bed
uniform float u_bed_depth;          // m below the mean level y = 0
uniform vec3 u_bed_albedo;          // Lambertian albedo of the sand per channel
uniform sampler2D u_bed_caustics;   // E / E_flat on the bed, R32F, mipmapped
uniform vec4 u_bed_caustics_rect;   // x0, z0, 1/side_x, 1/side_z
uniform int u_bed_caustics_on;      // 0: no caustics this frame (the sun down, or off)

// The caustics' factor at bed point xz with its screen derivatives (the
// pixel's footprint picks the mip: the mean irradiance over what it covers).
// Faded to 1 over the square's outer eighth (beams from beyond its grid are
// not drawn there) and outside it.
float bed_caustics(vec2 xz, vec2 xz_dx, vec2 xz_dy) {
  vec2 uv = (xz - u_bed_caustics_rect.xy) * u_bed_caustics_rect.zw;
  float e = textureGrad(u_bed_caustics, uv, xz_dx * u_bed_caustics_rect.zw, xz_dy * u_bed_caustics_rect.zw).r;
  vec2 edge = min(uv, 1.0 - uv);
  float w = u_bed_caustics_on != 0 ? smoothstep(0.0, 0.125, edge.x) * smoothstep(0.0, 0.125, edge.y) : 0.0;
  return mix(1.0, e, w);
}

// The sand's radiance as if lit in air (the sun times the caustics, the
// sky's ambient); the water's share is the caller's (water_column, fog).
vec3 bed_lit_in_air(vec2 xz, vec2 xz_dx, vec2 xz_dy) {
  return shade_lambert(u_bed_albedo, vec3(0.0, 1.0, 0.0), bed_caustics(xz, xz_dx, xz_dy));
}

// The bed seen from the surface point `world` (eye above) along the view
// ray refracted through the normal n (v toward the eye): its lit sand
// through the water column up the refracted ray and the sun's path down
// (common/water_column.glsl), before the surface's (1 - F). Call in uniform
// control flow (derivatives).
vec3 bed_seen_from_above(vec3 world, vec3 v, vec3 n, vec3 body) {
  vec3 t = refract(-v, n, 1.0 / u_ior);
  t = t.y < -1e-3 ? normalize(t) : vec3(0.0, -1.0, 0.0);
  float s_up = max(world.y + u_bed_depth, 0.0) / -t.y;
  vec3 b = world + s_up * t;
  vec3 l_bed = bed_lit_in_air(b.xz, dFdx(b.xz), dFdy(b.xz));
  float sin_s = sqrt(max(1.0 - u_sun_dir.y * u_sun_dir.y, 0.0)) / u_ior;
  float s_down = u_bed_depth / sqrt(max(1.0 - sin_s * sin_s, 0.05));
  return water_column(l_bed, s_up, s_down, u_absorption, body, u_down_transmission);
}

// Where the ray r (unit, downward) from the surface point `world` meets the
// bed, for an eye under the water (the surface's reflection,
// common/underwater_mirror.glsl): the path along r, m (0 without a bed or
// for a ray that does not go down), and the sand's radiance there under the
// water (the light that entered and came down to it). Call in uniform
// control flow (derivatives).
float bed_along(vec3 world, vec3 r, out vec3 radiance) {
  float s = r.y < -1e-3 ? max(world.y + u_bed_depth, 0.0) / -r.y : 0.0;
  vec3 b = world + s * r;
  radiance = bed_lit_in_air(b.xz, dFdx(b.xz), dFdy(b.xz)) * u_down_transmission *
             exp(-u_uw_extinction * u_bed_depth / u_uw_sun_cos_t);
  return u_bed_on != 0 ? s : 0.0;
}
