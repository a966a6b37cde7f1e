// ocean_sim/fft_horizontal.comp -- one inverse FFT stage along rows (x).
#define FFT_VERTICAL 0
#include "fft_stage.glsl"
