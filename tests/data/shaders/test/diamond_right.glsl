#include "diamond_shared.glsl"
float right() { return shared_value(); }
