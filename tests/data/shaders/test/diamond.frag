// Includes diamond_left.glsl and diamond_right.glsl, which both include
// diamond_shared.glsl; it must be expanded once, or shared() is redefined.
#include "diamond_left.glsl"
#include "diamond_right.glsl"

layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(left(), right(), shared_value(), 1.0); }
