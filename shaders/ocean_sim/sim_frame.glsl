// ocean_sim/sim_frame.glsl -- the GPU simulation's per-frame constants,
// read by evolve.comp, foam.comp and pack.comp (not by the FFT passes,
// which keep their transform length and stage as uniforms of their own).
// One std140 block at binding 16, filled once per OceanSimulation::update
// (src/gl/ocean_simulation_gpu.cpp); its C++ twin is OceanSimBlock
// (src/gl/uniform_blocks.hpp), checked by tests/gl/uniform_blocks_gl_test.cpp.
// Scalar arrays have a 16-byte stride in std140.
layout(std140, binding = 16) uniform OceanSim {
  int u_n;                          // resolution
  int u_cascades;                   // layers in use
  float u_dt_ref_s;                 // t - t_ref, seconds, small
  float u_lambda;                   // minus the choppiness (crests sharpen: src/sim/cascade.cpp)
  float u_decay;                    // foam: exp(-dt / tau)
  float u_gain;                     // foam: rate * dt
  float u_threshold;                // J_sum below which foam forms
  float u_softness;                 // width of the coverage ramp in J
  float u_dk[MAX_CASCADES];         // 2 pi / L_c, rad/m
  float u_patch_m[MAX_CASCADES];    // L_c, metres
  int u_foam_cascade;               // the cascade whose texels hold the one foam state
  int u_foam_r0x, u_foam_r0z;       // the foam window's corner modulo n (marea::FoamWindow)
  int u_foam_p0x, u_foam_p0z;       // the same at the previous update
  int u_foam_shift_x, u_foam_shift_z;  // the corner's move since then, clamped to +-(n + 1)
  vec2 u_foam_base[MAX_CASCADES];   // the corner in each cascade's texel coordinates, modulo n
};
