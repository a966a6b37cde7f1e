// A vertex stage that does not compile, on line 5 (program_gl_test: both
// stage files broken, both named in one build).
out vec2 v_uv;
void main() {
  gl_Position = vec4(undeclared_position, 1.0);
  v_uv = vec2(0.0);
}
