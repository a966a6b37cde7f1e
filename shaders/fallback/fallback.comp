// The fallback compute program: does nothing, so no code of a broken compute
// shader runs and the buffers it would have written keep their contents.
layout(local_size_x = 1) in;

void main() {}
