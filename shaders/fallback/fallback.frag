// The fallback program's fragment stage: 45-degree magenta and black stripes,
// 8 pixels each, a pattern no real shader of marea draws, so a broken shader
// is seen at a glance (and measured by tests: every pixel is pure magenta or
// pure black).
layout(location = 0) out vec4 o_color;

void main() {
  bool magenta = (int(floor((gl_FragCoord.x + gl_FragCoord.y) / 8.0)) & 1) == 0;
  o_color = magenta ? vec4(1.0, 0.0, 1.0, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
}
