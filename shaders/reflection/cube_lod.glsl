// The mip level of a cube map whose texel matches a Beckmann lobe of
// roughness alpha: the lobe's cone is ~2 alpha wide after reflection; a
// level-0 texel spans (pi / 2) / face radians.
float cube_lobe_lod(float alpha, float face, float lods) {
  return clamp(log2(2.0 * alpha * face / 1.5708), 0.0, lods);
}
