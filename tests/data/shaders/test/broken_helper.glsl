// Included by broken_compile.frag. Line 5 uses an undeclared name, so the
// compile error must be reported as test/broken_helper.glsl:5.
vec4 helper() {
  vec4 c = vec4(1.0);
  return c * undeclared_factor;
}
