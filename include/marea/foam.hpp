// marea/foam.hpp -- whitecap foam from the Jacobian of the displacement:
// its parameters (FoamDesc), their validation, and the integration on the
// CPU. GL-free. marea::gl::OceanSimulation runs the same rule on either path:
// these functions on its cpu_upload path, shaders/ocean_sim/foam.comp (with
// the step factors from foam_step()) on the GPU.
//
// The model (per texel, in rest coordinates): driven by the Jacobian of the
// SUMMED displacement of all cascades, to first order
//   J_sum(x) = 1 + sum_c (J_c(x) - 1),
// each J_c sampled (bilinear, periodic) at the texel's world rest position
// x, i.e. at texel coordinates (i, j) L_c' / L_c for texel (i, j) of
// cascade c' -- crests fold where the sum does, which a single cascade's
// J_c rarely shows.
//   coverage c = saturate((J_threshold - J_sum) / softness)
//   foam(t) = min(1, foam(t - dt) * exp(-dt / tau) + rate * c * dt),
//   dt = clamp(t - t_prev, 0, max_step_s): an explicit step of
//   dfoam/dt = -foam / tau + rate c, so it persists on breaking crests,
//   decays where they stop, and does not depend on the frame rate.
//
// The state lives in rest coordinates, which move with the water: the
// renderer draws texel x0 at x0 + lambda D(x0, t), the orbital motion of its
// water particle, so foam rides the waves with no advection step.
//
// What it does NOT do: no advection by a mean drift or current (Stokes
// drift, the dynamic surface flow), no spray, no textures (a renderer
// modulates the foam amount with its own pattern).
//
// Usage:
//   marea::FoamDesc fd = marea::validated_foam({}, log);  // the rule's constants
//   const int c = marea::foam_state_cascade(patch_sizes_m, n);
//   std::vector<float> foam(n * n, 0.0f), j_sum;
//   each frame (window: marea::foam_window_around(eye_x, eye_z, L_c / n, n)):
//     marea::scroll_foam(foam, n, previous_window, window);
//     marea::summed_jacobian(ocean, c, j_sum, window);
//     marea::integrate_foam(std::span(foam), j_sum, fd, marea::foam_step(fd, dt_s));
//   double w = marea::whitecap_coverage(foam);  // against Monahan's W(U10)
//
// Thread safety: pure functions; summed_jacobian() reads the Ocean's fields,
// so not while another thread updates that Ocean.
#pragma once

#include <span>
#include <vector>

#include "marea/log.hpp"
#include "marea/ocean.hpp"

namespace marea {

// The rule's physical constants: one value for every sea state.
//
// kWhitecapDecaySaltS: the e-folding time of a whitecap's area once it stops
// breaking, 3.85 s in salt water (2.54 s in fresh; Monahan 1971, J. Phys.
// Oceanogr. 1, "Oceanic whitecaps"; single whitecaps 0.5-8 s), the same
// constant as SurfaceFlowDesc::foam_decay_s.
inline constexpr double kWhitecapDecaySaltS = 3.85;
// kWhitecapJacobianThreshold: J_sum below which crests make foam. Calibrated
// ONCE, at U10 = 10 m/s (sea_preset_for_wind(10), 256^2 x 4 cascades,
// seed 7), so that whitecap_coverage matches Monahan & O'Muircheartaigh
// (1980)'s W = 3.84e-6 U^3.41 = 0.99 %; tests/sim/whitecap_coverage_test.cpp
// holds it to W at other winds (docs/ocean_rendering.md "Foam").
inline constexpr double kWhitecapJacobianThreshold = 0.51;

struct FoamDesc {
  double decay_s = kWhitecapDecaySaltS;                     // tau, e-folding time of foam left alone (s), > 0
  double jacobian_threshold = kWhitecapJacobianThreshold;  // J_sum below which crests make foam
  double softness = 0.3;            // coverage ramps 0 -> 1 as J falls this far below the threshold, > 0
  double rate_per_s = 4.0;          // foam added per second at full coverage (1/s), >= 0
  double max_step_s = 0.25;         // longer gaps between updates count as this (s), > 0
};

// `in` with each field out of range replaced by its default, each one
// logged as the error "ocean.bad_foam" naming the field, its value and the
// valid range: decay_s, softness, max_step_s finite and > 0; rate_per_s
// finite and >= 0; jacobian_threshold finite, in [-10, 10].
FoamDesc validated_foam(const FoamDesc& in, const Logger& log);

// The factors of one explicit step over dt_s (>= 0) seconds:
// decay = exp(-dt / tau), gain = rate * dt.
struct FoamStep {
  float decay = 1, gain = 0;
};
FoamStep foam_step(const FoamDesc& foam, double dt_s);

// Where the foam state's texels are: a camera-following toroidal window.
// Texel (i, j) of the state's cascade c holds the world rest point (I, J) h,
// h = L_c / n, with I = i0 + ((i - i0) mod n) and J likewise: the n x n
// points from (i0, j0) h on, each in the texel it falls in when the tile
// repeats (so a renderer sampling uv = x / L_c finds it, unchanged). {0, 0}:
// the tile at the origin. Cascade c's own J_c repeats with the tile; the
// others (longer and shorter) are sampled at the true world points.
struct FoamWindow {
  long long i0 = 0, j0 = 0;  // world texel index of the window's corner
  bool operator==(const FoamWindow&) const = default;
};
// The window whose centre texel holds the rest point (x, z):
// i0 = floor(x / texel_m) - n / 2. Precondition: texel_m > 0, n > 0.
FoamWindow foam_window_around(double x_m, double z_m, double texel_m, int n);
// For one axis: the world texel index of state texel i, i0 + ((i - i0) mod n).
long long foam_window_index(long long i0, int i, int n);

// J_sum over cascade `cascade`'s n x n texels (row-major) at the world rest
// points of `window`: 1 + sum_c' (J_c'(x) - 1), each J_c' of
// ocean.fields(c') bilinear and periodic at texel coordinates x n / L_c'
// (for its own cascade, texel (i, j) itself) -- the arithmetic of
// shaders/ocean_sim/foam.comp, in float after a double reduction of the
// window's corner. `out` is resized to n*n.
void summed_jacobian(const Ocean& ocean, int cascade, std::vector<float>& out, FoamWindow window = {});

// The window moved from `from` to `to`: texels that now hold another world
// point start without foam (set to 0); the others keep theirs.
void scroll_foam(std::span<float> foam, int n, FoamWindow from, FoamWindow to);

// One step for every texel: foam[i] = min(1, foam[i] * step.decay +
// step.gain * coverage(jacobian_sum[i])), coverage as above from `foam_desc`
// (already validated). Precondition (asserted): equal sizes.
void integrate_foam(std::span<float> foam, std::span<const float> jacobian_sum, const FoamDesc& foam_desc,
                    const FoamStep& step);

// The cascade whose texels hold THE foam state (one per sea, not one per
// cascade): the coarsest whose texel patch / n is at most
// kFoamStateMaxTexelM (so foam keeps bubble-patch detail), the finest if
// none is. Its tile repeats every patch_sizes_m[c] metres; cascades that
// are longer still enter J_sum as they are over the tile at the origin
// (docs/ocean_rendering.md "Foam": the far field). 0 for an empty span.
inline constexpr double kFoamStateMaxTexelM = 1.5;
int foam_state_cascade(std::span<const double> patch_sizes_m, int resolution);

// Whitecap coverage of a foam state: the mean of its texels (equal areas),
// each texel's foam being the fraction of its area that foam covers (how
// shaders/ocean/foam_look.glsl draws it). A mean, not the share of texels
// above a level: the mean of the explicit step is the same for any step
// length (0.25 s or a 60 Hz viewer), a thresholded share is not (a crest
// that passes a texel in 0.1 s is caught whole or missed by a 0.25 s step).
// 0 for an empty span.
double whitecap_coverage(std::span<const float> foam);

}  // namespace marea
