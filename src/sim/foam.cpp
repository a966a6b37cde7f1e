// Foam on the CPU (marea/foam.hpp): the validation of FoamDesc, the step
// factors, the summed Jacobian of all cascades and the explicit step. The
// GPU twin is shaders/ocean_sim/foam.comp; both are checked against an
// independent reference in tests/gl/ocean_simulation_gl_test.cpp, and this
// file alone in tests/sim/foam_test.cpp.
#include "marea/foam.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace marea {

FoamDesc validated_foam(const FoamDesc& in, const Logger& log) {
  FoamDesc out = in;
  const FoamDesc def;
  auto check = [&](double& v, double d, bool ok, const char* name, const char* range) {
    if (ok) return;
    log.error("ocean.bad_foam", std::string("FoamDesc: ") + name + " = " + std::to_string(v) + " must be " + range +
                                    "; using the default " + std::to_string(d));
    v = d;
  };
  check(out.decay_s, def.decay_s, std::isfinite(in.decay_s) && in.decay_s > 0, "decay_s", "finite and > 0 s");
  check(out.jacobian_threshold, def.jacobian_threshold,
        std::isfinite(in.jacobian_threshold) && std::abs(in.jacobian_threshold) <= 10, "jacobian_threshold",
        "finite, in [-10, 10]");
  check(out.softness, def.softness, std::isfinite(in.softness) && in.softness > 0, "softness", "finite and > 0");
  check(out.rate_per_s, def.rate_per_s, std::isfinite(in.rate_per_s) && in.rate_per_s >= 0, "rate_per_s",
        "finite and >= 0 per s");
  check(out.max_step_s, def.max_step_s, std::isfinite(in.max_step_s) && in.max_step_s > 0, "max_step_s",
        "finite and > 0 s");
  return out;
}

FoamStep foam_step(const FoamDesc& foam, double dt_s) {
  // Explicit step of dfoam/dt = -foam / tau + rate c over dt.
  return {static_cast<float>(std::exp(-dt_s / foam.decay_s)), static_cast<float>(foam.rate_per_s * dt_s)};
}

void summed_jacobian(const Ocean& ocean, int cascade, std::vector<float>& out) {
  const int n = ocean.resolution();
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  out.assign(nn, 1.0f);
  for (int c2 = 0; c2 < ocean.cascade_count(); ++c2) {
    const std::vector<float>& J = ocean.fields(c2).jacobian;
    if (c2 == cascade) {
      // Its own texels: no resampling.
      for (size_t i = 0; i < nn; ++i) out[i] += J[i] - 1.0f;
      continue;
    }
    // Another cascade: bilinear and periodic at texel coordinates (i, j) L_c / L_c'.
    const float ratio =
        static_cast<float>(ocean.band(cascade).patch_size_m) / static_cast<float>(ocean.band(c2).patch_size_m);
    auto at = [&](int x, int y) { return J[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)]; };
    for (int y = 0; y < n; ++y) {
      const float py = static_cast<float>(y) * ratio;
      const float fy = py - std::floor(py);
      const int y0 = static_cast<int>(std::floor(py)) % n, y1 = (y0 + 1) % n;
      for (int x = 0; x < n; ++x) {
        const float px = static_cast<float>(x) * ratio;
        const float fx = px - std::floor(px);
        const int x0 = static_cast<int>(std::floor(px)) % n, x1 = (x0 + 1) % n;
        const float a = at(x0, y0) + (at(x1, y0) - at(x0, y0)) * fx;
        const float b = at(x0, y1) + (at(x1, y1) - at(x0, y1)) * fx;
        out[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)] += a + (b - a) * fy - 1.0f;
      }
    }
  }
}

void integrate_foam(std::span<float> foam, std::span<const float> jacobian_sum, const FoamDesc& foam_desc,
                    const FoamStep& step) {
  assert(foam.size() == jacobian_sum.size() && "integrate_foam: foam and jacobian_sum differ in size");
  // Coverage ramps 0 -> 1 as J_sum falls `softness` below the threshold (float, as foam.comp).
  const float threshold = static_cast<float>(foam_desc.jacobian_threshold);
  const float inv_soft = static_cast<float>(1.0 / foam_desc.softness);
  for (size_t i = 0; i < foam.size(); ++i) {
    const float coverage = std::clamp((threshold - jacobian_sum[i]) * inv_soft, 0.0f, 1.0f);
    foam[i] = std::min(1.0f, foam[i] * step.decay + step.gain * coverage);
  }
}

int foam_state_cascade(std::span<const double> patch_sizes_m, int resolution) {
  // Largest first: the first whose texel is fine enough.
  for (size_t c = 0; c < patch_sizes_m.size(); ++c)
    if (patch_sizes_m[c] / std::max(resolution, 1) <= kFoamStateMaxTexelM) return static_cast<int>(c);
  return patch_sizes_m.empty() ? 0 : static_cast<int>(patch_sizes_m.size()) - 1;
}

double whitecap_coverage(std::span<const float> foam) {
  if (foam.empty()) return 0.0;
  double sum = 0;
  for (float f : foam) sum += static_cast<double>(f);
  return sum / static_cast<double>(foam.size());
}

}  // namespace marea
