#include "diamond_shared.glsl"
float left() { return shared_value() * 0.0; }
