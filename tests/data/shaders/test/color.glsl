// Included by solid.frag: the colour it draws, settable as a uniform.
uniform vec4 u_color = vec4(0.0, 1.0, 0.0, 1.0);

vec4 solid_color() { return u_color; }
