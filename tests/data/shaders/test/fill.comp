// Writes u_value into every element of the buffer at binding 0.
layout(local_size_x = 4) in;
layout(std430, binding = 0) buffer Data { int data[]; };
uniform int u_value;

void main() { data[gl_GlobalInvocationID.x] = u_value; }
