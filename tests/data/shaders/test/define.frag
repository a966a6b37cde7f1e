// Test fragment stage: the colour comes from a prepended define.
layout(location = 0) out vec4 o_color;

void main() {
#ifdef TEST_RED
  o_color = vec4(1.0, 0.0, 0.0, 1.0);
#else
  o_color = vec4(0.0, 0.0, 1.0, 1.0);
#endif
}
