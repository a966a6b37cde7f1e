// query.cpp -- height, normal and velocity of the displaced ocean surface
// at a world position, independent of any camera.
//
// The rendered surface is the image of the rest grid under
//   P(x0) = (x0 + sum_c lambda Dx_c(x0), sum_c h_c(x0), z0 + sum_c lambda Dz_c(x0)),
// so the surface above world (x, z) is P(x0) for the x0 that solves
// x0 + D(x0) = x (surface_inversion.hpp: Newton with the Jacobian the
// cascades already synthesise, I + grad D; Broyden for heights only). Every
// field is sampled with Catmull-Rom bicubic interpolation of the periodic
// texel grid, which passes through the texel values and is C1.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include "marea/ocean.hpp"
#include "ocean_impl.hpp"
#include "ocean_sampler.hpp"

namespace marea {

namespace {

// Catmull-Rom weights for fractional position t in [0, 1) between taps 1, 2
// of taps 0..3 (Catmull & Rom 1974; the cubic convolution of Keys 1981, a = -1/2).
inline void catmull_rom(double t, double w[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2.0 * t2 - t);
  w[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
  w[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
}

inline double at(const std::vector<float>& v, size_t i) { return static_cast<double>(v[i]); }

using detail::SurfaceSum;
using namespace detail;  // SampleSet

// Adds cascade `c`'s fields at rest position (x0, z0) to `s`.
void accumulate(const detail::Cascade& c, double x0, double z0, int set, SurfaceSum& s) {
  const int n = c.size();
  const double texel_per_m = n / c.patch_m();
  const double u = x0 * texel_per_m, v = z0 * texel_per_m;
  const double fu = std::floor(u), fv = std::floor(v);
  double wu[4], wv[4];
  catmull_rom(u - fu, wu);
  catmull_rom(v - fv, wv);
  // Periodic wrap of the 4x4 taps: n is a power of two, so a mask (two's
  // complement makes it right for negative indices too) instead of a
  // 64-bit division, which cost most of a height query.
  const long long mask = n - 1;
  auto wrap = [mask](double i) { return static_cast<size_t>(static_cast<long long>(i) & mask); };
  size_t cols[4], rows[4];
  for (int t = 0; t < 4; ++t) {
    cols[t] = wrap(fu - 1 + t);
    rows[t] = wrap(fv - 1 + t) * static_cast<size_t>(n);
  }
  const CascadeFields& f = c.fields();
  const bool vel = (set & kVelocity) && !f.velocity_x.empty();
  for (int b = 0; b < 4; ++b) {
    for (int a = 0; a < 4; ++a) {
      const size_t i = rows[b] + cols[a];
      const double w = wu[a] * wv[b];
      if (set & kOffset) {
        s.dx += w * at(f.displacement_x, i);
        s.dz += w * at(f.displacement_z, i);
      }
      if (set & kGradient) {
        s.dxx += w * at(f.ddx_dx, i);
        s.dzz += w * at(f.ddz_dz, i);
        s.dxz += w * at(f.ddx_dz, i);
      }
      if (set & kHeight) s.h += w * at(f.height, i);
      if (set & kSlope) {
        s.sx += w * at(f.slope_x, i);
        s.sz += w * at(f.slope_z, i);
      }
      if (vel) {
        s.vx += w * at(f.velocity_x, i);
        s.vy += w * at(f.velocity_y, i);
        s.vz += w * at(f.velocity_z, i);
      }
    }
  }
}

SurfaceSample query_one(const detail::OceanState& o, double x, double z, const QueryOptions& q) {
  SurfaceSample out = detail::invert_surface(detail::ocean_sampler(o, q), x, z, detail::query_tolerance(q),
                                             o.desc.velocity);
  if (!o.desc.velocity && !o.no_velocity_logged.exchange(true))
    // No velocity fields were synthesised: say so rather than answer 0.
    o.log.warning("ocean.no_velocity",
                  "Ocean::query: this Ocean was made with OceanDesc::velocity = false; velocities are NaN");
  return out;
}

double height_one(const detail::OceanState& o, double x, double z, const QueryOptions& q) {
  return detail::invert_height(detail::ocean_sampler(o, q), x, z, detail::query_tolerance(q));
}

Result<void> bad_span(const Logger& log, const char* what, size_t points, size_t out) {
  Error e{"ocean.bad_span", std::string("Ocean::") + what + ": " + std::to_string(out) + " outputs for " +
                                std::to_string(points) + " points; the spans must have the same size"};
  log.error(e.id, e.message);
  return e;
}

}  // namespace

namespace detail {

OceanSampler ocean_sampler(const OceanState& o, const QueryOptions& q) {
  const size_t n = o.cascades.size();
  const size_t want = q.max_cascades < 1 ? 1 : static_cast<size_t>(q.max_cascades);
  return {o.cascades.data(), std::min(n, want)};
}

void OceanSampler::operator()(double x0, double z0, int set, SurfaceSum& s) const {
  for (size_t c = 0; c < count; ++c) accumulate(first[c], x0, z0, set, s);
}

double query_tolerance(const QueryOptions& q) {
  return std::isfinite(q.tolerance_m) ? std::clamp(q.tolerance_m, 1e-9, 1.0) : 1e-6;
}

}  // namespace detail

SurfaceSample Ocean::query(double x_m, double z_m, const QueryOptions& options) const {
  return query_one(*impl_, x_m, z_m, options);
}

Result<void> Ocean::query(std::span<const QueryPoint> points, std::span<SurfaceSample> out,
                          const QueryOptions& options) const {
  if (points.size() != out.size()) return bad_span(impl_->log, "query", points.size(), out.size());
  parallel_for(impl_->pool.get(), points.size(), [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) out[i] = query_one(*impl_, points[i].x_m, points[i].z_m, options);
  });
  return {};
}

double Ocean::query_height(double x_m, double z_m, const QueryOptions& options) const {
  return height_one(*impl_, x_m, z_m, options);
}

Result<void> Ocean::query_heights(std::span<const QueryPoint> points, std::span<double> heights_m,
                                  const QueryOptions& options) const {
  if (points.size() != heights_m.size())
    return bad_span(impl_->log, "query_heights", points.size(), heights_m.size());
  parallel_for(impl_->pool.get(), points.size(), [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) heights_m[i] = height_one(*impl_, points[i].x_m, points[i].z_m, options);
  });
  return {};
}

}  // namespace marea
