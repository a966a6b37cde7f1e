// marea/wave_foam.hpp -- the dynamic waves' own foam: where a WaveField's
// surface is steeper than a breaking wave can be, foam is made. GL-free.
// The foam itself lives in a SurfaceFlow (marea/surface_flow.hpp), which
// carries it and lets it decay; this file only says where and how fast it
// is produced (SurfaceFlow::add_foam_rate).
//
// The rule (docs/interaction.md, "Foam from the waves"): one threshold on the
// local steepness s (the ak of a plane wave), read from the field one of two
// ways:
//   choppiness lambda > 0: from the Jacobian of the horizontal displacement
//     x' = x + lambda D (Tessendorf 2001, "Simulating Ocean Water", sec. 4.5;
//     Dupuy & Bruneton 2012, "Real-time animation and rendering of ocean
//     whitecaps", SIGGRAPH Asia tech. briefs),
//       J = (1 + d(lDx)/dx)(1 + d(lDz)/dz) - d(lDx)/dz d(lDz)/dx,
//       s = (1 - J) / lambda
//     (a plane wave a cos(kx) has J = 1 - lambda a k at its crest, so s is
//     its ak there, whatever lambda; J < 0 is a fold);
//   lambda = 0: the slope magnitude s = |grad eta| (a plane wave's largest
//     slope is ak, on its faces).
// Foam is made where s passes the limiting steepness of a steady wave, ak =
// 0.443 (Stokes 1880, "Supplement to a paper on the theory of oscillatory
// waves"; H/L = 0.1412, Michell 1893; the crest angle of 120 degrees;
// Longuet-Higgins 1975 computed it for deep water), ramping in over
// `softness`:
//   rate = rate_per_s * saturate((s - breaking_steepness) / softness) * mask
// (coverage per second; mask 0 on dry land and obstacles). The Jacobian's
// derivatives are central differences over one texel (one-sided at the
// window's edges): a wave of 16 texels reads 2.6 % less steep than it is
// (the field's own slope fields read it to 0.1 %; without them, central
// differences of the height stand in).
//
// Where the foam lands: where the displaced surface crowds. The field
// displaces x + lambda D with D = IFFT(+i k/|k| eta^), the sign that
// crowds the crests (as the Gerstner trochoid; src/sim/cascade.cpp), so
// the foam sits on the crests (tests/sim/wave_foam_test.cpp measures
// where).
//
// What it does NOT do: no foam of its own state (the flow holds it), no
// spray, no energy taken out of the waves (a breaking crest keeps its height
// in the field; the absorbing margin and the field's damping still apply).
//
// Usage (what ScenarioRunner does every kScenarioCouplingS):
//   std::vector<float> rate(flow.window().resolution * flow.window().resolution);
//   if (!marea::wave_foam_rate_on(field, flow.window(), {}, rate)) return;
//   if (!flow.add_foam_rate(rate)) return;  // before each flow step it should count for
//
// Errors: Result<> with "wave_foam.bad_desc" (a field out of range, named)
// and "wave_foam.bad_span" (a buffer of the wrong size); logged, never thrown.
// Thread safety: pure functions of const inputs.
#pragma once

#include <span>

#include "marea/log.hpp"
#include "marea/result.hpp"
#include "marea/waves.hpp"

namespace marea {

struct WaveFoamDesc {
  // The steepness ak past which a crest breaks, (0, 10]: Stokes' limiting
  // wave (ak = pi H/L = pi * 0.1412 = 0.443).
  double breaking_steepness = 0.443;
  // The rate ramps from 0 to rate_per_s as s goes this far past the
  // threshold, (0, 10]: a modelling choice (the ocean's FoamDesc ramps over
  // 0.3 of J at lambda = 1; 0.1 of ak keeps the foam on the breaking crests).
  double softness = 0.1;
  // Coverage made per second at full ramp, [0, 1e3] 1/s: a modelling
  // choice, the same 4 /s as the flow's wake_foam_per_s and the ocean's
  // FoamDesc::rate_per_s (a breaking crest covers itself in about 1/4 s).
  double rate_per_s = 4.0;
};

// Ok, or Error{"wave_foam.bad_desc", "<field> = <value>: <why>"}.
Result<void> validate(const WaveFoamDesc& desc);

// The local steepness s per texel of `field` (n*n, layout of WaveFields),
// as above: from the Jacobian when its choppiness > 0, else the slope
// magnitude (the field's slope fields, or central differences of the height
// when it keeps none). @errors "wave_foam.bad_span".
// `excluded` (a field of the same window, stepped with it): its waves are
// taken out of `field`'s first -- a floating body's own radiated waves
// (marea::BodyWaveCoupling), which are no breakers (docs/bodies.md, "The
// foam halo"); also "wave_foam.bad_span" when its window differs.
Result<void> wave_steepness(const WaveField& field, std::span<float> out, const Logger& log = {},
                            const WaveField* excluded = nullptr);

// The foam production rate per texel of `field` (n*n, coverage per second).
// @errors "wave_foam.bad_desc", "wave_foam.bad_span".
Result<void> wave_foam_rate(const WaveField& field, const WaveFoamDesc& desc, std::span<float> out,
                            const Logger& log = {}, const WaveField* excluded = nullptr);

// The same rate on another window's texels (a SurfaceFlow's, for
// add_foam_rate): each target texel the mean of m x m bilinear samples of the
// field's rate spread over it, m = ceil(target texel / field texel) (a box
// filter when the target is coarser, so a crest one texel wide still counts;
// bilinear when it is finer), 0 outside the field's window. `out` holds
// target.resolution^2 floats. @errors "wave_foam.bad_desc", "wave_foam.bad_span".
Result<void> wave_foam_rate_on(const WaveField& field, const WaveWindow& target, const WaveFoamDesc& desc,
                               std::span<float> out, const Logger& log = {}, const WaveField* excluded = nullptr);

}  // namespace marea
