// surface_inversion.hpp -- the surface above a world point, for any sum of
// displaced layers (the ocean's cascades, the dynamic waves).
//
// A displaced surface is the image of the rest plane under
//   P(x0) = (x0 + Dx(x0), h(x0), z0 + Dz(x0)),
// so the surface above world (x, z) is P(x0) for the x0 that solves
// x0 + D(x0) = x. invert_surface() solves it by Newton's method with the
// Jacobian I + grad D the layers provide, falling back to the damped
// fixed-point step x0 <- x - D(x0) where the surface folds (J <= 0);
// invert_height() does it with Broyden's method from displacements only.
// A `Sampler` is any callable `void(double x0, double z0, int set, SurfaceSum&)`
// that adds its layers' fields at rest position (x0, z0) to the sum.
#pragma once

#include <cmath>
#include <limits>

#include "marea/ocean.hpp"

namespace marea::detail {

// Which fields a sample needs.
enum SampleSet {
  kOffset = 1,       // (Dx, Dz)
  kGradient = 2,     // its gradient
  kHeight = 4,       // h
  kSlope = 8,        // (dh/dx0, dh/dz0)
  kVelocity = 16,    // dP/dt
  kDisplacement = kOffset | kGradient,
  kSurface = kHeight | kSlope,
};

struct SurfaceSum {
  double dx = 0, dz = 0, dxx = 0, dzz = 0, dxz = 0;  // displacement and its gradient
  double h = 0, sx = 0, sz = 0;                      // height and slopes
  double vx = 0, vy = 0, vz = 0;                     // particle velocity
};

template <class Sampler>
SurfaceSum sample_sum(const Sampler& sample, double x0, double z0, int set) {
  SurfaceSum s;
  sample(x0, z0, set, s);
  return s;
}

// Newton's step budget.
inline constexpr int kMaxInversionIterations = 32;

// The full answer: rest position, height, normal, Jacobian, and (when
// `velocity`) the particle velocity and d height/dt at fixed (x, z);
// without velocity those read NaN (the caller logs why).
template <class Sampler>
SurfaceSample invert_surface(const Sampler& sample, double x, double z, double tolerance, bool velocity) {
  SurfaceSample out;
  double x0 = x, z0 = z;
  SurfaceSum s = sample_sum(sample, x0, z0, kDisplacement);
  double rx = x0 + s.dx - x, rz = z0 + s.dz - z;
  double r = std::hypot(rx, rz);
  int it = 0;
  while (r > tolerance && it < kMaxInversionIterations) {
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
      const SurfaceSum ns = sample_sum(sample, nx0, nz0, kDisplacement);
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
  const SurfaceSum f = sample_sum(sample, x0, z0, kSurface | (velocity ? kVelocity : 0));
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
  if (velocity) {
    out.velocity_mps = {f.vx, f.vy, f.vz};
    // d(height)/dt at fixed world (x, z): the particle moves horizontally
    // under the point, so dy/dt|x = v_y - grad y . v_h, grad y = -(nx, nz)/ny.
    if (std::abs(ny) > 1e-9) out.height_rate_mps = f.vy + (nx * f.vx + nz * f.vz) / ny;
  } else {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.velocity_mps = {nan, nan, nan};
    out.height_rate_mps = nan;
  }
  return out;
}

// Height only. Broyden's method (Broyden 1965, the "good" rank-one update
// of the 2x2 Jacobian from the last step and the change of the residual),
// started from the identity -- so the first step is the fixed-point step
// x0 = x - D(x) -- converges superlinearly while every iteration samples
// only the displacement, two fields instead of Newton's five (measured:
// faster than starting from the synthesised gradient, bench/query_bench).
// Where a step does not reduce the residual (near folds), the full
// inversion takes over.
template <class Sampler>
double invert_height(const Sampler& sample, double x, double z, double tolerance) {
  const SurfaceSum s = sample_sum(sample, x, z, kOffset);
  // J = [[a, b], [c, d]]: d(residual)/d(x0, z0), first the identity.
  double a = 1.0, b = 0.0, c = 0.0, d = 1.0;
  double x0 = x, z0 = z, rx = s.dx, rz = s.dz;
  double r = std::hypot(rx, rz);
  for (int it = 0; r > tolerance; ++it) {
    const double det = a * d - b * c;
    if (it == 12 || !(det > 0.05)) return invert_surface(sample, x, z, tolerance, false).height_m;
    const double sx = -(d * rx - b * rz) / det, sz = -(a * rz - c * rx) / det;
    x0 += sx;
    z0 += sz;
    const SurfaceSum ns = sample_sum(sample, x0, z0, kOffset);
    const double nrx = x0 + ns.dx - x, nrz = z0 + ns.dz - z;
    const double nr = std::hypot(nrx, nrz);
    if (!(nr < r)) return invert_surface(sample, x, z, tolerance, false).height_m;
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
  return sample_sum(sample, x0, z0, kHeight).h;
}

}  // namespace marea::detail
