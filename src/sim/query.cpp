// query.cpp -- height, normal and velocity of the displaced ocean surface
// at a world position, independent of any camera.
//
// The rendered surface is the image of the rest grid under
//   P(x0) = (x0 + sum_c lambda Dx_c(x0), sum_c h_c(x0), z0 + sum_c lambda Dz_c(x0)),
// so the surface above world (x, z) is P(x0) for the x0 that solves
// x0 + D(x0) = x. We solve it by Newton's method with the Jacobian the
// cascades already synthesise (I + grad D), falling back to the damped
// fixed-point step x0 <- x - D(x0) where the surface folds (J <= 0). Every
// field is sampled with Catmull-Rom bicubic interpolation of the periodic
// texel grid, which passes through the texel values and is C1.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include "marea/ocean.hpp"
#include "ocean_impl.hpp"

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

// Which fields a sample needs.
enum SampleSet {
  kOffset = 1,       // lambda (Dx, Dz)
  kGradient = 2,     // its gradient
  kHeight = 4,       // h
  kSlope = 8,        // (dh/dx0, dh/dz0)
  kVelocity = 16,    // dP/dt
  kDisplacement = kOffset | kGradient,
  kSurface = kHeight | kSlope,
};

inline double at(const std::vector<float>& v, size_t i) { return static_cast<double>(v[i]); }

struct Sum {
  double dx = 0, dz = 0, dxx = 0, dzz = 0, dxz = 0;  // displacement and its gradient
  double h = 0, sx = 0, sz = 0;                      // height and slopes
  double vx = 0, vy = 0, vz = 0;                     // particle velocity
};

// Adds cascade `c`'s fields at rest position (x0, z0) to `s`.
void accumulate(const detail::Cascade& c, double x0, double z0, int set, Sum& s) {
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

// The cascades a query sums: the first `count` (longest waves first).
struct Cascades {
  const detail::Cascade* first;
  size_t count;
};

Cascades cascades_of(const detail::OceanState& o, const QueryOptions& q) {
  const size_t n = o.cascades.size();
  const size_t want = q.max_cascades < 1 ? 1 : static_cast<size_t>(q.max_cascades);
  return {o.cascades.data(), std::min(n, want)};
}

double tolerance_of(const QueryOptions& q) {
  return std::isfinite(q.tolerance_m) ? std::clamp(q.tolerance_m, 1e-9, 1.0) : 1e-6;
}

Sum sample_all(Cascades cs, double x0, double z0, int set) {
  Sum s;
  for (size_t c = 0; c < cs.count; ++c) accumulate(cs.first[c], x0, z0, set, s);
  return s;
}

// Newton's step budget.
constexpr int kMaxIterations = 32;

SurfaceSample query_one(const detail::OceanState& o, double x, double z, const QueryOptions& q) {
  SurfaceSample out;
  const Cascades cs = cascades_of(o, q);
  const double tolerance = tolerance_of(q);
  double x0 = x, z0 = z;
  Sum s = sample_all(cs, x0, z0, kDisplacement);
  double rx = x0 + s.dx - x, rz = z0 + s.dz - z;
  double r = std::hypot(rx, rz);
  int it = 0;
  while (r > tolerance && it < kMaxIterations) {
    ++it;
    // Newton: solve (I + grad D) delta = residual.
    const double a = 1.0 + s.dxx, d = 1.0 + s.dzz, b = s.dxz;
    const double det = a * d - b * b;
    double ddx, ddz;
    if (det > 0.05) {
      ddx = (d * rx - b * rz) / det;
      ddz = (a * rz - b * rx) / det;
    } else {
      // Folded or nearly so: the damped fixed-point step x0 <- x - D(x0).
      ddx = 0.5 * rx;
      ddz = 0.5 * rz;
    }
    // Backtrack so the residual never grows (bicubic D and its sampled
    // gradient differ slightly; near folds Newton may overshoot).
    double step = 1.0;
    for (int tries = 0; tries < 8; ++tries, step *= 0.5) {
      const double nx0 = x0 - step * ddx, nz0 = z0 - step * ddz;
      const Sum ns = sample_all(cs, nx0, nz0, kDisplacement);
      const double nrx = nx0 + ns.dx - x, nrz = nz0 + ns.dz - z;
      const double nr = std::hypot(nrx, nrz);
      if (nr < r || tries == 7) {
        x0 = nx0;
        z0 = nz0;
        s = ns;
        rx = nrx;
        rz = nrz;
        r = nr;
        break;
      }
    }
  }
  const Sum f = sample_all(cs, x0, z0, kSurface | kVelocity);
  out.rest_x_m = x0;
  out.rest_z_m = z0;
  out.residual_m = r;
  out.iterations = it;
  out.height_m = f.h;
  // Tangents of P along x0 and z0, and their cross product (y up):
  //   Tx = (1 + dDx/dx0, dh/dx0, dDz/dx0), Tz = (dDx/dz0, dh/dz0, 1 + dDz/dz0)
  //   N = Tz x Tx = (sz dxz - (1 + dzz) sx, J, dxz sx - (1 + dxx) sz)
  const double J = (1.0 + s.dxx) * (1.0 + s.dzz) - s.dxz * s.dxz;
  out.jacobian = J;
  double nx = f.sz * s.dxz - (1.0 + s.dzz) * f.sx;
  double ny = J;
  double nz = s.dxz * f.sx - (1.0 + s.dxx) * f.sz;
  const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (len > 0) {
    nx /= len;
    ny /= len;
    nz /= len;
  }
  out.normal = {nx, ny, nz};
  if (o.desc.velocity) {
    out.velocity_mps = {f.vx, f.vy, f.vz};
    // d(height)/dt at fixed world (x, z): the particle moves horizontally
    // under the point, so dy/dt|x = v_y - grad y . v_h, grad y = -(nx, nz)/ny.
    if (std::abs(ny) > 1e-9) out.height_rate_mps = f.vy + (nx * f.vx + nz * f.vz) / ny;
  } else {
    // No velocity fields were synthesised: say so rather than answer 0.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.velocity_mps = {nan, nan, nan};
    out.height_rate_mps = nan;
    if (!o.no_velocity_logged.exchange(true))
      o.log.warning("ocean.no_velocity",
                    "Ocean::query: this Ocean was made with OceanDesc::velocity = false; velocities are NaN");
  }
  return out;
}

// Height only. Broyden's method (Broyden 1965, the "good" rank-one update
// of the 2x2 Jacobian from the last step and the change of the residual),
// started from the identity -- so the first step is the fixed-point step
// x0 = x - D(x) -- converges superlinearly while every iteration samples
// only the displacement, two fields instead of Newton's five (measured:
// faster than starting from the synthesised gradient, bench/query_bench).
// Where a step does not reduce the residual (near folds), the full query
// takes over.
double height_one(const detail::OceanState& o, double x, double z, const QueryOptions& q) {
  const Cascades cs = cascades_of(o, q);
  const double tolerance = tolerance_of(q);
  const Sum s = sample_all(cs, x, z, kOffset);
  // J = [[a, b], [c, d]]: d(residual)/d(x0, z0), first the identity.
  double a = 1.0, b = 0.0, c = 0.0, d = 1.0;
  double x0 = x, z0 = z, rx = s.dx, rz = s.dz;
  double r = std::hypot(rx, rz);
  for (int it = 0; r > tolerance; ++it) {
    const double det = a * d - b * c;
    if (it == 12 || !(det > 0.05)) return query_one(o, x, z, q).height_m;
    const double sx = -(d * rx - b * rz) / det, sz = -(a * rz - c * rx) / det;
    x0 += sx;
    z0 += sz;
    const Sum ns = sample_all(cs, x0, z0, kOffset);
    const double nrx = x0 + ns.dx - x, nrz = z0 + ns.dz - z;
    const double nr = std::hypot(nrx, nrz);
    if (!(nr < r)) return query_one(o, x, z, q).height_m;
    // Broyden: J += (dr - J s) s^T / (s^T s).
    const double ss = sx * sx + sz * sz;
    const double ux = (nrx - rx) - (a * sx + b * sz), uz = (nrz - rz) - (c * sx + d * sz);
    a += ux * sx / ss;
    b += ux * sz / ss;
    c += uz * sx / ss;
    d += uz * sz / ss;
    rx = nrx;
    rz = nrz;
    r = nr;
  }
  return sample_all(cs, x0, z0, kHeight).h;
}

Result<void> bad_span(const Logger& log, const char* what, size_t points, size_t out) {
  Error e{"ocean.bad_span", std::string("Ocean::") + what + ": " + std::to_string(out) + " outputs for " +
                                std::to_string(points) + " points; the spans must have the same size"};
  log.error(e.id, e.message);
  return e;
}

}  // namespace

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
