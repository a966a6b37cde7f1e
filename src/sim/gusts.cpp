// Wind gusts (marea/gusts.hpp): a Poisson process of smooth blobs in the
// plane that drifts with the wind, each living a finite time, summed into
// the patch field P; the local wind factor F = 1 + strength P and the Cox &
// Munk roughness inside it.
#include "marea/gusts.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "logged_error.hpp"
#include "marea/azimuth.hpp"
#include "marea/spectrum.hpp"
#include "random.hpp"

namespace marea {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The blob reaches 3 R; e^-9 is its value there (subtracted so g is
// continuous at the cut: no edge shows in the roughness).
constexpr double kReach = 3.0;
const double kE9 = std::exp(-9.0);
// fill_texture's limit on the cells (1.5 patch diameters square) a rectangle spans.
constexpr double kMaxCells = 16777216.0;

// The blob's profile g(r^2 / R^2), 1 at the centre, 0 from 3 R on.
double blob(double r2_over_R2) {
  if (r2_over_R2 >= kReach * kReach) return 0.0;
  return (std::exp(-r2_over_R2) - kE9) / (1.0 - kE9);
}

// Integrals of g and g^2 over the plane, in units of pi R^2 (closed form
// of integral_0^3R (..) 2 pi r dr).
double blob_integral() { return (1.0 - kE9 - 9.0 * kE9) / (1.0 - kE9); }
double blob_square_integral() {
  const double e18 = std::exp(-18.0);
  return (0.5 * (1.0 - e18) - 2.0 * kE9 * (1.0 - kE9) + 9.0 * kE9 * kE9) / ((1.0 - kE9) * (1.0 - kE9));
}

// Poisson-distributed count of mean mu from one uniform u in (0, 1]
// (inversion of the cumulative distribution; mu is at most ~30 here).
int poisson_count(double mu, double u) {
  double p = std::exp(-mu), cdf = p;
  int k = 0;
  while (u > cdf && k < 256) {
    ++k;
    p *= mu / k;
    cdf += p;
  }
  return k;
}

uint64_t cell_key(uint64_t base, int64_t ix, int64_t iz, int64_t it) {
  uint64_t h = detail::splitmix64(base ^ static_cast<uint64_t>(ix));
  h = detail::splitmix64(h ^ static_cast<uint64_t>(iz));
  return detail::splitmix64(h ^ static_cast<uint64_t>(it));
}

struct Blob {
  double x = 0, z = 0;  // centre in the drifting frame, m
  double birth_s = 0;   // t0
};

// Every blob born in the cell (ix, iz) of side `cell` during the time cell
// [it T, (it + 1) T): a Poisson count of mean `per_cell`, uniform positions
// and birth times. Calls f(blob) for each.
template <class F>
void cell_blobs(uint64_t base, double cell, double life, double per_cell, int64_t ix, int64_t iz, int64_t it, F&& f) {
  const uint64_t key = cell_key(base, ix, iz, it);
  const int count = poisson_count(per_cell, detail::uniform_open0(detail::splitmix64(key)));
  for (int b = 0; b < count; ++b) {
    const uint64_t k = key + 0x632be59bd9b4e019ull * static_cast<uint64_t>(b + 1);
    const double ux = detail::uniform_open0(detail::splitmix64(k ^ 1)) - 0.5;  // (-0.5, 0.5]
    const double uz = detail::uniform_open0(detail::splitmix64(k ^ 2)) - 0.5;
    const double ut = detail::uniform_open0(detail::splitmix64(k ^ 3)) - 0.5;
    f(Blob{(static_cast<double>(ix) + 0.5 + ux) * cell, (static_cast<double>(iz) + 0.5 + uz) * cell,
           (static_cast<double>(it) + 0.5 + ut) * life});
  }
}

// Life envelope sin^2(pi a / T) of a blob of age a; 0 outside [0, T).
double envelope(double age_s, double life_s) {
  if (age_s < 0.0 || age_s >= life_s) return 0.0;
  const double s = std::sin(kPi * age_s / life_s);
  return s * s;
}

bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

Result<GustField> GustField::create(const GustDesc& d, const Logger& log) {
  auto bad = [&](const char* field, double v, const char* range) -> Result<GustField> {
    return detail::logged_error(log, "gusts.bad_desc",
                                std::string("GustDesc.") + field + ": must be " + range + ", got " + std::to_string(v));
  };
  if (!in(d.wind_speed_mps, 0, 75)) return bad("wind_speed_mps", d.wind_speed_mps, "in [0, 75] m/s");
  if (!std::isfinite(d.wind_direction_deg)) return bad("wind_direction_deg", d.wind_direction_deg, "finite");
  if (!in(d.strength, 0, 3)) return bad("strength", d.strength, "in [0, 3]");
  if (!in(d.size_m, 0.1, 1e5)) return bad("size_m", d.size_m, "in [0.1, 1e5] m");
  if (!in(d.coverage, 0, 10)) return bad("coverage", d.coverage, "in [0, 10]");
  if (!in(d.drift_ratio, 0, 3)) return bad("drift_ratio", d.drift_ratio, "in [0, 3]");
  if (!(d.lifetime_s == 0.0 || in(d.lifetime_s, 0.1, 1e6)))
    return bad("lifetime_s", d.lifetime_s, "0 (auto) or in [0.1, 1e6] s");

  GustField g;
  g.desc_ = d;
  g.log_ = log;
  g.radius_m_ = 0.5 * d.size_m;
  g.cell_m_ = kReach * g.radius_m_;
  g.active_ = d.strength > 0 && d.coverage > 0 && d.wind_speed_mps > 0;
  // Patch drift: Taylor's frozen turbulence, at drift_ratio U along the wind.
  const glm::dvec2 dir = azimuth_direction(d.wind_direction_deg);
  g.drift_x_ = d.drift_ratio * d.wind_speed_mps * dir.x;
  g.drift_z_ = d.drift_ratio * d.wind_speed_mps * dir.y;
  if (g.active_) {
    // Lifetime: an eddy of size L and velocity excess strength U turns
    // over in L / (strength U); kept within the documented range.
    g.life_s_ = d.lifetime_s > 0 ? d.lifetime_s : std::clamp(d.size_m / (d.strength * d.wind_speed_mps), 0.1, 1e6);
    // coverage = lambda pi R^2 patches alive over a point on average; a
    // cell holds lambda cell^2 of them, born within one lifetime.
    const double lambda = d.coverage / (kPi * g.radius_m_ * g.radius_m_);
    g.per_cell_ = lambda * g.cell_m_ * g.cell_m_;
  }
  return g;
}

double GustField::mean_patch() const {
  if (!active_) return 0.0;
  // Campbell: <P> = lambda integral(g) <sin^2> = coverage I1' / 2.
  return desc_.coverage * blob_integral() * 0.5;
}

double GustField::patch_variance() const {
  if (!active_) return 0.0;
  // Campbell: Var P = lambda integral(g^2) <sin^4>, <sin^4> = 3/8.
  return desc_.coverage * blob_square_integral() * 0.375;
}

double GustField::patch(double x_m, double z_m, double t_s) const {
  if (!active_ || !std::isfinite(x_m) || !std::isfinite(z_m) || !std::isfinite(t_s)) return 0.0;
  // The drifting frame: the blobs are fixed in xi = x - c t.
  const double xi = x_m - drift_x_ * t_s, zi = z_m - drift_z_ * t_s;
  const auto cx = static_cast<int64_t>(std::floor(xi / cell_m_));
  const auto cz = static_cast<int64_t>(std::floor(zi / cell_m_));
  const auto ct = static_cast<int64_t>(std::floor(t_s / life_s_));
  const uint64_t base = detail::stream_key(desc_.seed, 0x67757374ull);  // "gust"
  const double inv_r2 = 1.0 / (radius_m_ * radius_m_);
  double p = 0.0;
  // A blob reaches 3 R = one cell: the 3 x 3 cells around, born in this
  // lifetime or the one before (older ones are dead).
  for (int64_t it = ct - 1; it <= ct; ++it)
    for (int64_t iz = cz - 1; iz <= cz + 1; ++iz)
      for (int64_t ix = cx - 1; ix <= cx + 1; ++ix)
        cell_blobs(base, cell_m_, life_s_, per_cell_, ix, iz, it, [&](const Blob& b) {
          const double a = envelope(t_s - b.birth_s, life_s_);
          if (a <= 0.0) return;
          const double dx = xi - b.x, dz = zi - b.z;
          p += a * blob((dx * dx + dz * dz) * inv_r2);
        });
  return p;
}

double GustField::factor(double x_m, double z_m, double t_s) const {
  return 1.0 + desc_.strength * patch(x_m, z_m, t_s);
}

GustSample GustField::sample(double x_m, double z_m, double t_s) const {
  GustSample s;
  s.patch = patch(x_m, z_m, t_s);
  s.factor = 1.0 + desc_.strength * s.patch;
  s.wind_mps = desc_.wind_speed_mps * s.factor;
  // Cox & Munk (1954): the unresolved roughness at the local wind.
  const double mss0 = cox_munk_mean_square_slope(desc_.wind_speed_mps);
  const double mss1 = cox_munk_mean_square_slope(s.wind_mps);
  s.mss_ratio = mss1 / mss0;
  s.mss_excess = mss1 - mss0;
  return s;
}

Result<void> GustField::fill_texture(const GustGrid& grid, double t_s, std::vector<float>& rgba) const {
  const bool rect_ok = std::isfinite(grid.origin_m[0]) && std::isfinite(grid.origin_m[1]) &&
                       std::isfinite(grid.size_m[0]) && std::isfinite(grid.size_m[1]) && grid.size_m[0] > 0 &&
                       grid.size_m[1] > 0;
  if (!rect_ok)
    return detail::logged_error(log_, "gusts.bad_grid",
                                "GustGrid: origin_m and size_m must be finite with size_m > 0, got size " +
                                    std::to_string(grid.size_m[0]) + " x " + std::to_string(grid.size_m[1]) + " m");
  if (grid.resolution < 1 || grid.resolution > 4096)
    return detail::logged_error(log_, "gusts.bad_grid",
                                "GustGrid.resolution: must be in [1, 4096], got " + std::to_string(grid.resolution));
  if (!std::isfinite(t_s))
    return detail::logged_error(log_, "gusts.bad_grid", "fill_texture: t_s must be finite, got " + std::to_string(t_s));

  const int n = grid.resolution;
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  std::vector<double> p(nn, 0.0);
  const double hx = grid.size_m[0] / n, hz = grid.size_m[1] / n;
  if (active_) {
    // Splat the live blobs over the texels they reach (the same sum as
    // patch(), gathered per blob: each cell is hashed once, not per texel).
    const double ox = grid.origin_m[0] - drift_x_ * t_s, oz = grid.origin_m[1] - drift_z_ * t_s;  // drifting frame
    const auto cx0 = static_cast<int64_t>(std::floor(ox / cell_m_)) - 1;
    const auto cz0 = static_cast<int64_t>(std::floor(oz / cell_m_)) - 1;
    const auto cx1 = static_cast<int64_t>(std::floor((ox + grid.size_m[0]) / cell_m_)) + 1;
    const auto cz1 = static_cast<int64_t>(std::floor((oz + grid.size_m[1]) / cell_m_)) + 1;
    // Every cell is hashed once: a rectangle of far more cells than texels
    // (tiny patches over a huge area) would take minutes, so it is refused.
    const double cells = static_cast<double>(cx1 - cx0 + 1) * static_cast<double>(cz1 - cz0 + 1);
    if (cells > kMaxCells)
      return detail::logged_error(log_, "gusts.bad_grid",
                                  "GustGrid: " + std::to_string(grid.size_m[0]) + " x " +
                                      std::to_string(grid.size_m[1]) + " m holds " + std::to_string(cells) +
                                      " cells of patches of " + std::to_string(desc_.size_m) + " m (at most " +
                                      std::to_string(kMaxCells) + ")");
    const auto ct = static_cast<int64_t>(std::floor(t_s / life_s_));
    const uint64_t base = detail::stream_key(desc_.seed, 0x67757374ull);
    const double inv_r2 = 1.0 / (radius_m_ * radius_m_);
    const double reach = kReach * radius_m_;
    // The blob's Gaussian is separable, exp(-(dx^2 + dz^2) / R^2) =
    // exp(-dx^2 / R^2) exp(-dz^2 / R^2): one exp per column and per row of
    // its square instead of one per texel (the cut at 3 R stays a test of
    // r^2 per texel). `ex` is reused by every blob.
    std::vector<double> ex(static_cast<size_t>(n));
    const double inv_cut = 1.0 / (1.0 - kE9);
    for (int64_t it = ct - 1; it <= ct; ++it)
      for (int64_t iz = cz0; iz <= cz1; ++iz)
        for (int64_t ix = cx0; ix <= cx1; ++ix)
          cell_blobs(base, cell_m_, life_s_, per_cell_, ix, iz, it, [&](const Blob& b) {
            const double a = envelope(t_s - b.birth_s, life_s_);
            if (a <= 0.0) return;
            // Texel centres (i + 0.5) h within reach of the centre.
            const double bx = b.x - ox, bz = b.z - oz;  // in the rectangle's frame, m
            // (Clamped in double first: a blob far off a tiny rectangle is
            // more texels away than an int holds.)
            auto texel = [n](double v) { return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(n))); };
            const int i0 = std::max(0, texel(std::ceil((bx - reach) / hx - 0.5)));
            const int i1 = std::min(n - 1, texel(std::floor((bx + reach) / hx - 0.5)));
            const int j0 = std::max(0, texel(std::ceil((bz - reach) / hz - 0.5)));
            const int j1 = std::min(n - 1, texel(std::floor((bz + reach) / hz - 0.5)));
            for (int i = i0; i <= i1; ++i) {
              const double dx = (i + 0.5) * hx - bx;
              ex[static_cast<size_t>(i)] = std::exp(-dx * dx * inv_r2);
            }
            const double an = a * inv_cut;
            for (int j = j0; j <= j1; ++j) {
              const double dz = (j + 0.5) * hz - bz;
              const double dz2 = dz * dz * inv_r2, ez = std::exp(-dz2);
              double* row = p.data() + static_cast<size_t>(j) * static_cast<size_t>(n);
              for (int i = i0; i <= i1; ++i) {
                const double dx = (i + 0.5) * hx - bx;
                // blob(r^2 / R^2): (e^(-r^2/R^2) - e^-9) / (1 - e^-9) inside 3 R.
                if (dx * dx * inv_r2 + dz2 < kReach * kReach) row[i] += an * (ex[static_cast<size_t>(i)] * ez - kE9);
              }
            }
          });
  }
  // Channels: F, mss ratio, mss excess, P. Cox & Munk's mss is affine in
  // U10 (0.003 + 5.12e-3 U12.5, U12.5 proportional to U10 by the log
  // profile), so mss(U F) - mss(U) = (d mss / dU) U (F - 1): no logarithm
  // per texel.
  rgba.resize(4 * nn);
  const double u = desc_.wind_speed_mps;
  const double mss0 = cox_munk_mean_square_slope(u);
  const double mss_per_mps = cox_munk_mean_square_slope(1.0) - cox_munk_mean_square_slope(0.0);
  for (size_t k = 0; k < nn; ++k) {
    const double f = 1.0 + desc_.strength * p[k];
    const double excess = mss_per_mps * u * (desc_.strength * p[k]);
    rgba[4 * k + 0] = static_cast<float>(f);
    rgba[4 * k + 1] = static_cast<float>((mss0 + excess) / mss0);
    rgba[4 * k + 2] = static_cast<float>(excess);
    rgba[4 * k + 3] = static_cast<float>(p[k]);
  }
  return {};
}

}  // namespace marea
