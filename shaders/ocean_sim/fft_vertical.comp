// ocean_sim/fft_vertical.comp -- one inverse FFT stage along columns (z).
#define FFT_VERTICAL 1
#include "fft_stage.glsl"
