// The ocean's fragment stage: per-pixel normals from the slopes of every
// cascade (mip-mapped), the slope variance those mips average away moved
// into the roughness of a Beckmann lobe (sun) and of the sky lookup, Fresnel
// between the reflected sky and the water body's colour, light through thin
// crests, foam from the simulation's Jacobian, and aerial perspective.
// Radiance in kcd/m^2 (the sky model's unit), irradiance in klux.
#include "surface.glsl"
#include "../common/optics.glsl"
#include "../common/tonemap.glsl"
#include "../common/lighting.glsl"
#include "../common/noise.glsl"
#include "../reflection/technique.glsl"
#include "../common/surface_layers.glsl"
#include "../common/scene_refraction.glsl"
#include "../common/gusts.glsl"
#include "aov.glsl"
#include "../common/underwater_surface.glsl"
#include "../common/water_column.glsl"
#include "../common/water_edge.glsl"
#include "bed_light.glsl"
#include "../common/underwater_mirror.glsl"
#include "foam_look.glsl"

in vec3 v_rel;
in vec2 v_rest;
in vec2 v_rest_rel;  // minus the eye's: the cascades' lookups (surface.glsl)
in float v_height;
in vec2 v_geo_slope;

// The optics, foam and sky constants are the OceanFrame block's
// (ocean_frame.glsl), the sun and the eye the ScenePass block's.
uniform int u_wire = 0;            // 1: the wireframe overlay pass
layout(location = 0) out vec4 o_colour;

bool on(int bit) { return (u_flags & bit) != 0; }

// Smith masking for the Beckmann distribution, Walter et al. 2007's
// rational fit (Eq. 27), a = 1 / (alpha tan(theta)).
float smith_g1(float cos_t, float alpha) {
  float c = clamp(cos_t, 1e-4, 1.0);
  float a = c / (alpha * sqrt(max(1.0 - c * c, 1e-8)));
  if (a >= 1.6) return 1.0;
  return (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a);
}

void main() {
  if (u_wire != 0) {
    o_colour = vec4(0.05, 0.05, 0.05, 1.0);
    return;
  }
  vec3 world = v_rel + u_eye;
  vec3 v = normalize(-v_rel);  // toward the eye
  // Footprint of the pixel on the rest plane, m: the mip the hardware picks
  // for each cascade is log2(footprint / texel).
  float footprint = max(length(dFdx(v_rest_rel)), length(dFdy(v_rest_rel)));

  // Slopes of all cascades, and the slope variance their mips have averaged away.
  vec2 slope = vec2(0.0);
  float foam = 0.0;
  vec3 foam_p = vec3(0.0, 0.0, 1.0);  // rest position modulo the foam state's tile, and the tile (foam_look.glsl)
  float jacobian = 1.0;  // of the summed displacement, to first order 1 + sum (J_c - 1)
  float var_lost = 0.0;
  float mss_resolved = 0.0;
  // A constant bound, so the loop unrolls and u_cascade[c] is read at
  // constant offsets: with c < u_cascades the block is indexed per lane, and
  // llvmpipe (Mesa 22, LLVM 15, AVX2) emits an invalid gather for it here
  // (SIGILL in guest_frame_gl_test's hook capture).
  for (int c = 0; c < MAX_CASCADES; ++c) {
    if (c >= u_cascades) break;
    vec4 sf = texture(u_slope_foam, cascade_uv_rel(v_rest_rel, c));
    slope += sf.xy;
    if (c == u_foam_cascade) {  // the one foam state (foam_look.glsl), read once
      foam = sf.w;
      foam_p = foam_tile_position(cascade_uv_rel(v_rest_rel, c).xy, c);
    }
    jacobian += sf.z - 1.0;
    // Equal slope variance per octave of k (k^-4 saturation range): a mip
    // level lod has lost the top lod ln 2 of the band's ln(k_hi / k_lo).
    float lod = cascade_lod(c, footprint);
    var_lost += u_cascade[c].slope_var * clamp(lod * 0.693147 / max(u_cascade[c].log_band, 1e-3), 0.0, 1.0);
    mss_resolved += u_cascade[c].slope_var;
  }
  // Extra layers' foam (wake, splash) joins the simulation's.
  if (u_layer_count > 0) foam += layers_foam(v_rest);
  // Extra layers' slopes (dynamic waves, deformers), filtered by the pixel's footprint.
  vec2 rest_dx = dFdx(v_rest_rel), rest_dy = dFdy(v_rest_rel);
  if (u_layer_count > 0) slope += layers_slope(v_rest, rest_dx, rest_dy);
  if (!on(64)) {
    // Geometry normals only: everything the mesh does not carry is missing.
    slope = v_geo_slope;
  }
  float var_unresolved = on(128) ? var_lost + u_sub_mss : 0.0;
  // Wind gusts: the short waves answer the local wind within seconds, so
  // inside a patch the unresolved slope variance gains Cox & Munk's
  // mss(U F) - mss(U) (marea/gusts.hpp); the resolved cascades keep the mean wind.
  float var_calm = var_unresolved;  // without the gust, for the masking's change below
  if (on(128) && u_gust_on != 0) var_unresolved += gust_at(v_rest).b;
  // Beckmann alpha^2 = mean-square slope (both axes); the floor keeps the
  // sun's own 0.27 deg disc and avoids a singular lobe.
  float alpha2 = max(var_unresolved, 2e-4);
  float alpha = sqrt(alpha2);

  vec3 n = normalize(vec3(-slope.x, 1.0, -slope.y));
  // An eye under the sea sees the surface from below: Snell's window, then
  // the water between (common/underwater_surface.glsl).
  if (u_uw_on != 0 && u_uw_eye.y < u_uw_level) {
    // What the surface mirrors: the bed, the caller's scene, the deep water (common/underwater_mirror.glsl).
    vec3 r = reflect(-v, -n), l_bed;
    vec3 below = underwater_below(v_rel, r, bed_along(world, r, l_bed), l_bed);
    o_colour = encode_output(underwater_fog(underwater_surface_over(world, -v, -n, u_fresnel_exact, below), world));
    return;
  }
  // A normal tilted away from the eye would show the back of a wave.
  float ndv = dot(n, v);
  if (ndv < 0.02) {
    n = normalize(n + (0.02 - ndv) * v);
    ndv = dot(n, v);
  }
  ndv = max(ndv, 1e-3);
  float fresnel = fresnel_term(ndv, 1.0, u_ior, u_fresnel_exact);

  // Sky reflection along the reflected ray, blurred by the unresolved
  // roughness (the reflection technique picks the matching blur).
  vec3 l_sky = vec3(0.0);
  if (on(2)) {
    // A ray into the sea meets another wave: the sky map's lower hemisphere
    // holds that wave's radiance (ocean/sea_below_horizon.glsl).
    l_sky = reflection_radiance(world, reflect(-v, n), alpha);
  }

  // The sun: Cook-Torrance with the Beckmann distribution whose variance is
  // the unresolved slope variance (Cox & Munk's glitter statistics).
  vec3 l_sun = vec3(0.0);
  if (on(1) && u_sun_dir.y > -0.01) {
    vec3 h = normalize(u_sun_dir + v);
    float ndl = dot(n, u_sun_dir), ndh = dot(n, h);
    if (ndl > 0.0 && ndh > 0.0) {
      float c2 = ndh * ndh;
      float tan2 = (1.0 - c2) / c2;
      float d = exp(-tan2 / alpha2) / (PI * alpha2 * c2 * c2);
      float g = smith_g1(ndv, alpha) * smith_g1(ndl, alpha);
      float f_sun = fresnel_term(max(dot(v, h), 0.0), 1.0, u_ior, u_fresnel_exact);
      // L = E_sun BRDF cos = E_sun F D G / (4 n.v).
      l_sun = u_sun_irradiance * (f_sun * d * g / (4.0 * ndv));
    }
  }

  // Light from the water body (what is refracted back out).
  vec3 l_body = on(4) ? u_body_radiance * (1.0 - fresnel) : vec3(0.0);
  // A shallow sea's bed through the water (bed_light.glsl).
  if (u_bed_on != 0) l_body = (1.0 - fresnel) * bed_seen_from_above(world, v, n, on(4) ? u_body_radiance : vec3(0.0));
  // The caller's scene under the surface (FrameTarget's scene textures):
  // seen through the water column in front of it (common/water_column.glsl).
  {
    vec3 l_scene;
    float scene_path, scene_depth;
    vec3 t = refract(-v, n, 1.0 / u_ior);
    if (dot(t, t) > 0.0 && scene_refracted(v_rel, normalize(t), l_scene, scene_path, scene_depth)) {
      float sin_s = sqrt(max(1.0 - u_sun_dir.y * u_sun_dir.y, 0.0)) / u_ior;
      float path_down = scene_depth / sqrt(max(1.0 - sin_s * sin_s, 0.05));
      vec3 body = on(4) ? u_body_radiance : vec3(0.0);
      l_body = (1.0 - fresnel) * water_column(l_scene, scene_path, path_down, u_absorption, body, u_down_transmission);
    }
  }

  // Light through thin crests: tall parts of the wave seen against the sun
  // (forward scattering through ~1-2 m of water, coloured by Beer-Lambert
  // absorption), plus some on the crest faces turned toward the sun.
  vec3 l_sss = vec3(0.0);
  if (on(8)) {
    float crest = clamp(v_height / max(0.35 * u_hs, 0.05), 0.0, 1.0);
    vec3 sun_h = normalize(vec3(u_sun_dir.x, 0.0, u_sun_dir.z) + vec3(1e-5, 0.0, 0.0));
    float toward_sun = pow(clamp(dot(-v, sun_h), 0.0, 1.0), 4.0);   // eye looks toward the sun
    float facing = clamp(dot(normalize(vec3(n.x, 0.0, n.z) + vec3(1e-5, 0.0, 0.0)), sun_h), 0.0, 1.0);
    float low_sun = 1.0 - clamp(u_sun_dir.y, 0.0, 1.0);           // grazing light crosses the crest
    float path_m = mix(2.5, 1.0, crest);
    vec3 transmit = exp(-u_absorption * path_m);
    float w = crest * crest * (toward_sun * (0.6 + 0.4 * low_sun) + 0.25 * facing) * (1.0 - fresnel);
    vec3 e_in = u_sun_irradiance * clamp(u_sun_dir.y + 0.15, 0.0, 1.0) + 0.3 * u_sky_irradiance;
    l_sss = u_subsurface * 0.012 * w * transmit * e_in;
  }

  // Inside a gust its rougher facets hide more of the sky's reflection at
  // grazing views (common/gusts.glsl): the patch darkens.
  if (var_unresolved > var_calm) l_sky *= gust_masking_change(ndv, max(var_calm, 2e-4), alpha2);
  vec3 l = fresnel * l_sky + l_body + l_sss + l_sun;
  float foam_drawn = 0.0;  // the coverage mixed in below (render outputs, aov.glsl)

  // Foam: the one foam state (plus the layers' wake and splash foam), drawn
  // by foam_look.glsl; Lambertian whitewater lit by the sun and the sky.
  if (on(16)) {
    // Crests breaking now (the summed surface folds: J below the threshold) mark fresh whitecaps.
    float crest = clamp((u_foam_threshold - jacobian) / u_foam_softness, 0.0, 1.0);
    vec2 look = foam_look(clamp(foam * u_foam_intensity, 0.0, 1.0), crest, foam_p, footprint);
    float f = look.x * look.y;
    vec3 n_foam = normalize(n + vec3(0.0, 1.0, 0.0));
    vec3 l_foam = shade_lambert(vec3(u_foam_albedo), n_foam, 1.0);
    l = mix(l, l_foam, clamp(f, 0.0, 1.0));
    foam_drawn = clamp(look.x, 0.0, 1.0);
  }
  if (u_aov != 0) {
    o_colour = ocean_aov(foam_drawn, v_height, slope, v_rel);
    return;
  }

  if (on(32)) l = aerial_perspective(l, world);
  // Where the caller's object pierces the sea, the water fades into it
  // (common/water_edge.glsl; 1 everywhere else).
  o_colour = vec4(encode_output(l).rgb, water_edge_alpha(water_before_scene(v_rel, 1e4)));
}
