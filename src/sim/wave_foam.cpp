// The dynamic waves' own foam (marea/wave_foam.hpp): the local steepness of
// a WaveField, from the Jacobian of its horizontal displacement or from its
// slopes, against one breaking threshold (Stokes' limiting steepness).
#include "marea/wave_foam.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "logged_error.hpp"

namespace marea {

namespace {

using detail::logged_error;

using detail::num;

Error bad_desc(const char* field, double v, const char* why) {
  return Error{"wave_foam.bad_desc", std::string("WaveFoamDesc: ") + field + " = " + num(v) + ": " + why};
}

Result<void> check_span(const Logger& log, const char* fn, size_t got, int n) {
  const size_t want = n > 0 ? static_cast<size_t>(n) * static_cast<size_t>(n) : 0;
  if (n <= 0 || got != want)
    return logged_error(log, "wave_foam.bad_span",
                        std::string(fn) + ": " + std::to_string(got) + " values for a window of resolution " +
                            std::to_string(n) + " (" + std::to_string(want) + " expected)");
  return {};
}

// d f / d i at (i, j) over one texel: central inside, one-sided at the edges
// (the window is not periodic: its margin absorbs).
float diff_i(const std::vector<float>& f, int n, int i, int j) {
  const size_t row = static_cast<size_t>(j) * static_cast<size_t>(n);
  const int a = std::max(i - 1, 0), b = std::min(i + 1, n - 1);
  return (f[row + static_cast<size_t>(b)] - f[row + static_cast<size_t>(a)]) / static_cast<float>(b - a);
}
float diff_j(const std::vector<float>& f, int n, int i, int j) {
  const int a = std::max(j - 1, 0), b = std::min(j + 1, n - 1);
  return (f[static_cast<size_t>(b) * static_cast<size_t>(n) + static_cast<size_t>(i)] -
          f[static_cast<size_t>(a) * static_cast<size_t>(n) + static_cast<size_t>(i)]) /
         static_cast<float>(b - a);
}

}  // namespace

Result<void> validate(const WaveFoamDesc& d) {
  const auto in = [](double v, double lo, double hi) { return std::isfinite(v) && v > lo && v <= hi; };
  if (!in(d.breaking_steepness, 0, 10)) return bad_desc("breaking_steepness", d.breaking_steepness, "must be in (0, 10]");
  if (!in(d.softness, 0, 10)) return bad_desc("softness", d.softness, "must be in (0, 10]");
  if (!(std::isfinite(d.rate_per_s) && d.rate_per_s >= 0 && d.rate_per_s <= 1e3))
    return bad_desc("rate_per_s", d.rate_per_s, "must be in [0, 1e3] 1/s");
  return {};
}

namespace {
// `field`'s fields less `excluded`'s (the same window and desc), texel by
// texel: the waves without those of `excluded` (all the steepness rules
// below are linear in the fields but for the Jacobian's cross term).
WaveFields fields_without(const WaveField& field, const WaveField* excluded) {
  WaveFields f = field.fields();
  if (!excluded) return f;
  const WaveFields& x = excluded->fields();
  const auto less = [](std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return;
    for (size_t i = 0; i < a.size(); ++i) a[i] -= b[i];
  };
  less(f.height, x.height);
  less(f.slope_x, x.slope_x);
  less(f.slope_z, x.slope_z);
  less(f.displacement_x, x.displacement_x);
  less(f.displacement_z, x.displacement_z);
  return f;
}
}  // namespace

Result<void> wave_steepness(const WaveField& field, std::span<float> out, const Logger& log,
                            const WaveField* excluded) {
  const WaveWindow w = field.window();
  const int n = w.resolution;
  if (auto ok = check_span(log, "wave_steepness", out.size(), n); !ok) return ok;
  if (excluded && !(excluded->window().resolution == n && excluded->window().origin_x_m == w.origin_x_m &&
                    excluded->window().origin_z_m == w.origin_z_m && excluded->window().texel_m == w.texel_m))
    return logged_error(log, "wave_foam.bad_span",
                        "wave_steepness: the excluded field's window differs from the field's");
  WaveFields without;  // only with `excluded` (no copy otherwise)
  if (excluded) without = fields_without(field, excluded);
  const WaveFields& f = excluded ? without : field.fields();
  const double lambda = field.desc().choppiness;
  const auto at = [n](int i, int j) { return static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i); };
  if (lambda > 0 && !f.displacement_x.empty()) {
    // The fields hold lambda D (m); their derivatives over a texel of h m.
    const float inv_h = static_cast<float>(1.0 / w.texel_m), inv_l = static_cast<float>(1.0 / lambda);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const float dxx = diff_i(f.displacement_x, n, i, j) * inv_h, dxz = diff_j(f.displacement_x, n, i, j) * inv_h;
        const float dzx = diff_i(f.displacement_z, n, i, j) * inv_h, dzz = diff_j(f.displacement_z, n, i, j) * inv_h;
        const float jac = (1 + dxx) * (1 + dzz) - dxz * dzx;
        out[at(i, j)] = (1 - jac) * inv_l;
      }
    return {};
  }
  if (!f.slope_x.empty()) {
    // sqrt, not hypot: slopes neither overflow nor underflow here, and
    // hypot is several times slower.
    for (size_t p = 0; p < out.size(); ++p) out[p] = std::sqrt(f.slope_x[p] * f.slope_x[p] + f.slope_z[p] * f.slope_z[p]);
    return {};
  }
  const float inv_h = static_cast<float>(1.0 / w.texel_m);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      out[at(i, j)] = std::hypot(diff_i(f.height, n, i, j) * inv_h, diff_j(f.height, n, i, j) * inv_h);
  return {};
}

Result<void> wave_foam_rate(const WaveField& field, const WaveFoamDesc& desc, std::span<float> out, const Logger& log,
                            const WaveField* excluded) {
  if (auto ok = validate(desc); !ok) return logged_error(log, ok.error().id.c_str(), ok.error().message);
  if (auto ok = wave_steepness(field, out, log, excluded); !ok) return ok;
  const std::vector<float>& mask = field.fields().mask;
  const float s0 = static_cast<float>(desc.breaking_steepness), inv_soft = static_cast<float>(1.0 / desc.softness);
  const float rate = static_cast<float>(desc.rate_per_s);
  for (size_t p = 0; p < out.size(); ++p) {
    const float ramp = std::clamp((out[p] - s0) * inv_soft, 0.0f, 1.0f);
    out[p] = rate * ramp * (mask.empty() ? 1.0f : std::clamp(mask[p], 0.0f, 1.0f));
  }
  return {};
}

Result<void> wave_foam_rate_on(const WaveField& field, const WaveWindow& target, const WaveFoamDesc& desc,
                               std::span<float> out, const Logger& log, const WaveField* excluded) {
  if (auto ok = check_span(log, "wave_foam_rate_on", out.size(), target.resolution); !ok) return ok;
  if (!(std::isfinite(target.texel_m) && target.texel_m > 0))
    return logged_error(log, "wave_foam.bad_span", "wave_foam_rate_on: target texel_m = " + num(target.texel_m) +
                                                       ": must be finite and > 0");
  const WaveWindow w = field.window();
  const int n = w.resolution;
  std::vector<float> rate(static_cast<size_t>(n) * static_cast<size_t>(n));
  if (auto ok = wave_foam_rate(field, desc, rate, log, excluded); !ok) return ok;
  // Each target texel: the mean of m x m bilinear samples of the rate (in
  // the field's texels, 0 beyond its last texel centre). A bilinear sample
  // is a product of a weight along x and one along z, and so is the box of
  // them: per target column the field columns it reads with their summed
  // weights (at most 2m, found once), the same per target row, and each
  // target texel is the double sum of weight x weight x rate.
  const int tn = target.resolution;
  const int m = std::max(1, static_cast<int>(std::ceil(target.texel_m / w.texel_m - 1e-9)));
  struct Taps {
    int first = 0, count = 0;  // field indices first .. first + count - 1
    std::vector<double> weight;
  };
  std::vector<std::pair<int, double>> pts;  // (field index, weight) of the samples
  const auto taps = [&](double centre, double origin) {
    Taps t;
    t.weight.assign(static_cast<size_t>(2 * m + 1), 0.0);
    pts.clear();
    for (int a = 0; a < m; ++a) {
      const double u = (centre + ((a + 0.5) / m - 0.5) * target.texel_m - origin) / w.texel_m;
      if (!(u >= 0 && u <= n - 1)) continue;
      const int i0 = std::min(static_cast<int>(u), n - 2);
      const double fu = u - i0;
      pts.emplace_back(i0, (1 - fu) / m);
      pts.emplace_back(i0 + 1, fu / m);
    }
    if (pts.empty()) return t;
    // The samples lie within one target texel, m field texels at most: the
    // indices span at most m + 1.
    t.first = pts.front().first;
    t.count = pts.back().first - t.first + 1;
    for (const auto& [i, wt] : pts) t.weight[static_cast<size_t>(i - t.first)] += wt;
    return t;
  };
  std::vector<Taps> cols(static_cast<size_t>(tn));
  for (int i = 0; i < tn; ++i) cols[static_cast<size_t>(i)] = taps(target.origin_x_m + i * target.texel_m, w.origin_x_m);
  for (int j = 0; j < tn; ++j) {
    const Taps r = taps(target.origin_z_m + j * target.texel_m, w.origin_z_m);
    float* orow = out.data() + static_cast<size_t>(j) * static_cast<size_t>(tn);
    for (int i = 0; i < tn; ++i) {
      const Taps& c = cols[static_cast<size_t>(i)];
      double sum = 0;
      for (int b = 0; b < r.count; ++b) {
        const float* rrow = rate.data() + static_cast<size_t>(r.first + b) * static_cast<size_t>(n) + c.first;
        double sx = 0;
        for (int a = 0; a < c.count; ++a) sx += c.weight[static_cast<size_t>(a)] * static_cast<double>(rrow[a]);
        sum += r.weight[static_cast<size_t>(b)] * sx;
      }
      orow[i] = static_cast<float>(sum);
    }
  }
  return {};
}

}  // namespace marea
