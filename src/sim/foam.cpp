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

FoamWindow foam_window_around(double x_m, double z_m, double texel_m, int n) {
  assert(texel_m > 0 && n > 0 && "foam_window_around: texel_m and n must be > 0");
  return {static_cast<long long>(std::floor(x_m / texel_m)) - n / 2,
          static_cast<long long>(std::floor(z_m / texel_m)) - n / 2};
}

long long foam_window_index(long long i0, int i, int n) {
  const long long m = ((static_cast<long long>(i) - i0) % n + n) % n;
  return i0 + m;
}

void summed_jacobian(const Ocean& ocean, int cascade, std::vector<float>& out, FoamWindow window) {
  const int n = ocean.resolution();
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  out.assign(nn, 1.0f);
  const double patch = ocean.band(cascade).patch_size_m;
  // Offsets m = (i - i0) mod n of each state column / row from the window's corner.
  std::vector<int> mx(static_cast<size_t>(n)), my(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    mx[static_cast<size_t>(i)] = static_cast<int>(foam_window_index(window.i0, i, n) - window.i0);
    my[static_cast<size_t>(i)] = static_cast<int>(foam_window_index(window.j0, i, n) - window.j0);
  }
  for (int c2 = 0; c2 < ocean.cascade_count(); ++c2) {
    const std::vector<float>& J = ocean.fields(c2).jacobian;
    if (c2 == cascade) {
      // Its own texels: the tile repeats, so the texel itself.
      for (size_t i = 0; i < nn; ++i) out[i] += J[i] - 1.0f;
      continue;
    }
    // Another cascade: bilinear and periodic at texel coordinates
    // (i0 + m) h n / L_c' = base + m ratio, base = frac(i0 h / L_c') n in double.
    const double patch2 = ocean.band(c2).patch_size_m;
    const float ratio = static_cast<float>(patch) / static_cast<float>(patch2);
    auto base_of = [&](long long i0) {
      const double cycles = static_cast<double>(i0) * (patch / n) / patch2;
      return static_cast<float>((cycles - std::floor(cycles)) * n);
    };
    const float bx = base_of(window.i0), by = base_of(window.j0);
    auto at = [&](int x, int y) { return J[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)]; };
    for (int y = 0; y < n; ++y) {
      const float py = by + static_cast<float>(my[static_cast<size_t>(y)]) * ratio;
      const float fy = py - std::floor(py);
      const int y0 = static_cast<int>(std::floor(py)) % n, y1 = (y0 + 1) % n;
      for (int x = 0; x < n; ++x) {
        const float px = bx + static_cast<float>(mx[static_cast<size_t>(x)]) * ratio;
        const float fx = px - std::floor(px);
        const int x0 = static_cast<int>(std::floor(px)) % n, x1 = (x0 + 1) % n;
        const float a = at(x0, y0) + (at(x1, y0) - at(x0, y0)) * fx;
        const float b = at(x0, y1) + (at(x1, y1) - at(x0, y1)) * fx;
        out[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)] += a + (b - a) * fy - 1.0f;
      }
    }
  }
}

void scroll_foam(std::span<float> foam, int n, FoamWindow from, FoamWindow to) {
  assert(foam.size() == static_cast<size_t>(n) * static_cast<size_t>(n) && "scroll_foam: foam is not n*n");
  if (from == to) return;
  for (int y = 0; y < n; ++y) {
    const bool row_moved = foam_window_index(from.j0, y, n) != foam_window_index(to.j0, y, n);
    for (int x = 0; x < n; ++x)
      if (row_moved || foam_window_index(from.i0, x, n) != foam_window_index(to.i0, x, n))
        foam[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)] = 0.0f;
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
