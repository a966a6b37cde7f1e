// Caustics, fragment stage (marea/gl/caustics.hpp): the irradiance a
// triangle of the surface grid brings to the bed, relative to a flat
// surface, is the ratio of the areas its beam covers on the bed through a
// flat surface and through this one (the flux through the triangle is the
// same): E / E_flat = A_flat / A_bent (Wallace 2011). Both positions are
// affine over the triangle, so their screen-space derivatives give the two
// areas exactly; added up (blend ONE, ONE) where triangles overlap (folds
// of the beam: the bright lines).
in vec2 v_flat;
in vec2 v_bent;
#ifdef CAUSTICS_RGB
flat in int g_channel;  // caustics_rgb.geom: the channel this copy of the triangle lights
#endif
layout(location = 0) out vec4 o_ratio;

void main() {
  vec2 fx = dFdx(v_flat), fy = dFdy(v_flat);
  vec2 bx = dFdx(v_bent), by = dFdy(v_bent);
  float a_flat = abs(fx.x * fy.y - fx.y * fy.x);
  float a_bent = abs(bx.x * by.y - bx.y * by.x);
  // A beam focused to a line: bounded (its flux still lands, on few texels).
  float ratio = min(a_flat / max(a_bent, 1e-20), 1e8);
#ifdef CAUSTICS_RGB
  vec4 o = vec4(0.0, 0.0, 0.0, 1.0);
  o[g_channel] = ratio;
  o_ratio = o;  // the other channels add nothing
#else
  o_ratio = vec4(vec3(ratio), 1.0);  // every channel the same
#endif
}
