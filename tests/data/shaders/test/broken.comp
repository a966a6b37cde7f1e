// Does not compile (line 6): the fallback compute program stands in.
layout(local_size_x = 4) in;
layout(std430, binding = 0) buffer Data { int data[]; };

void main() {
  data[gl_GlobalInvocationID.x] = not_a_variable;
}
