// surface_flow_advect.cpp -- what the surface flow carries: its own velocity
// (semi-Lagrangian, Stam 1999), the foam (conservative flux form) and the
// debris points (midpoint RK2). The window is periodic in all three, as the
// spectral step is.
#include <algorithm>
#include <cmath>

#include "surface_flow_impl.hpp"

namespace marea {

namespace {

// Catmull-Rom weights at fraction t in [0, 1) for taps -1, 0, 1, 2.
inline void catmull_rom(float t, float w[4]) {
  const float t2 = t * t, t3 = t2 * t;
  w[0] = 0.5f * (-t3 + 2 * t2 - t);
  w[1] = 0.5f * (3 * t3 - 5 * t2 + 2);
  w[2] = 0.5f * (-3 * t3 + 4 * t2 + t);
  w[3] = 0.5f * (t3 - t2);
}

// Bilinear sample of two fields at texel coordinates (x, y), periodic.
inline void bilinear2(const float* a, const float* b, int n, float x, float y, float& va, float& vb) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int mask = n - 1;
  const int i0 = static_cast<int>(fx) & mask, j0 = static_cast<int>(fy) & mask;
  const int i1 = (i0 + 1) & mask, j1 = (j0 + 1) & mask;
  const float tx = x - fx, ty = y - fy;
  const size_t r0 = static_cast<size_t>(j0) * static_cast<size_t>(n), r1 = static_cast<size_t>(j1) * static_cast<size_t>(n);
  const auto mix = [&](const float* f) {
    const float top = f[r0 + static_cast<size_t>(i0)] * (1 - tx) + f[r0 + static_cast<size_t>(i1)] * tx;
    const float bot = f[r1 + static_cast<size_t>(i0)] * (1 - tx) + f[r1 + static_cast<size_t>(i1)] * tx;
    return top * (1 - ty) + bot * ty;
  };
  va = mix(a);
  vb = mix(b);
}

// van Leer's limited slope from the upwind difference a and the local b:
// phi(a / b) b with phi(theta) = (theta + |theta|) / (1 + |theta|).
inline float van_leer(float a, float b) { return a * b > 0 ? 2 * a * b / (a + b) : 0.0f; }

// The high-resolution flux through a face, in Courant units (flux dt / h):
// F = c q_up + |c| (1 - |c|) / 2 * limited(dq) (LeVeque 2002, Eq. 6.39 and
// 9.49: Lax-Wendroff's correction limited so the scheme is TVD).
// qm1, q0 | q1, q2 straddle the face between q0 and q1.
inline float face_flux(float c, float qm1, float q0, float q1, float q2) {
  const float d = q1 - q0;
  if (c >= 0) return c * q0 + 0.5f * c * (1 - c) * van_leer(q0 - qm1, d);
  return c * q1 - 0.5f * c * (1 + c) * van_leer(q2 - q1, d);
}

}  // namespace

// Header step 2: u(x) <- u0(x - dt u0(x - dt/2 u0(x))) (midpoint
// backtrace, bilinear for the midpoint velocity, Catmull-Rom for the value
// at the departure point). Unconditionally stable: each new value is an
// interpolation of old ones (Stam 1999, sec. 3); the cubic overshoots by a
// bounded amount near sharp gradients but diffuses far less.
void detail::SurfaceFlowState::advect_velocity() {
  u0 = fields.velocity_x;
  w0 = fields.velocity_z;
  const float c = static_cast<float>(desc.time_step_s / texel);  // texels per (m/s)
  const int mask = n - 1;
  parallel_for(pool.get(), static_cast<size_t>(n), [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      float* ur = fields.velocity_x.data() + j * static_cast<size_t>(n);
      float* wr = fields.velocity_z.data() + j * static_cast<size_t>(n);
      for (int i = 0; i < n; ++i) {
        const size_t p = j * static_cast<size_t>(n) + static_cast<size_t>(i);
        const float xi = static_cast<float>(i), yj = static_cast<float>(j);
        float um, wm;
        bilinear2(u0.data(), w0.data(), n, xi - 0.5f * c * u0[p], yj - 0.5f * c * w0[p], um, wm);
        const float x = xi - c * um, y = yj - c * wm;
        const float fx = std::floor(x), fy = std::floor(y);
        float wx[4], wy[4];
        catmull_rom(x - fx, wx);
        catmull_rom(y - fy, wy);
        const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
        float su = 0, sw = 0;
        for (int b = 0; b < 4; ++b) {
          const size_t row = static_cast<size_t>((iy - 1 + b) & mask) * static_cast<size_t>(n);
          float ru = 0, rw = 0;
          for (int a = 0; a < 4; ++a) {
            const size_t q = row + static_cast<size_t>((ix - 1 + a) & mask);
            ru += wx[a] * u0[q];
            rw += wx[a] * w0[q];
          }
          su += wy[b] * ru;
          sw += wy[b] * rw;
        }
        ur[i] = su;
        wr[i] = sw;
      }
    }
  });
}

// Header step 4: finite volumes, each texel a cell of foam q. Face
// velocities are the mean of the two cells' (so the face fluxes of one
// sweep cancel in pairs: the window's sum of q changes only by rounding).
// Dimension split, x then z on even steps and z then x on odd ones, each
// sub-step at Courant number <= 0.8 (the flux of face_flux is TVD for
// |c| <= 1). Then decay exp(-dt / foam_decay_s) and the margin's
// exp(-sigma dt) (what leaves the window is gone).
void detail::SurfaceFlowState::advect_foam() {
  const size_t sn = static_cast<size_t>(n);
  const float* uu = fields.velocity_x.data();
  const float* ww = fields.velocity_z.data();
  float* q = fields.foam.data();
  const double dt = desc.time_step_s;
  // The largest face Courant number decides the sub-steps.
  std::vector<float> row_max(sn, 0.0f);
  parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      float m = 0;
      for (size_t p = j * sn; p < (j + 1) * sn; ++p) m = std::max(m, std::max(std::abs(uu[p]), std::abs(ww[p])));
      row_max[j] = m;
    }
  });
  const double vmax = *std::max_element(row_max.begin(), row_max.end());
  const int subs = std::max(1, static_cast<int>(std::ceil(vmax * dt / texel / 0.8)));
  const float c = static_cast<float>(dt / subs / texel);
  std::vector<float>& flux = foam_tmp;  // flux through the face after each cell (+x or +z)
  const auto sweep_x = [&] {
    parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
      for (size_t j = jb; j < je; ++j) {
        const float* r = q + j * sn;
        const float* ur = uu + j * sn;
        float* fr = flux.data() + j * sn;
        for (int i = 0; i < n; ++i) {
          const int im = (i - 1) & (n - 1), i1 = (i + 1) & (n - 1), i2 = (i + 2) & (n - 1);
          fr[i] = face_flux(c * 0.5f * (ur[i] + ur[i1]), r[im], r[i], r[i1], r[i2]);
        }
      }
    });
    parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
      for (size_t j = jb; j < je; ++j) {
        float* r = q + j * sn;
        const float* fr = flux.data() + j * sn;
        for (int i = 0; i < n; ++i) r[i] -= fr[i] - fr[(i - 1) & (n - 1)];
      }
    });
  };
  const auto sweep_z = [&] {
    parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
      for (size_t j = jb; j < je; ++j) {
        const size_t jm = (j + sn - 1) % sn, j1 = (j + 1) % sn, j2 = (j + 2) % sn;
        const float* rm = q + jm * sn;
        const float* r0 = q + j * sn;
        const float* r1 = q + j1 * sn;
        const float* r2 = q + j2 * sn;
        const float* w0r = ww + j * sn;
        const float* w1r = ww + j1 * sn;
        float* fr = flux.data() + j * sn;
        for (int i = 0; i < n; ++i) fr[i] = face_flux(c * 0.5f * (w0r[i] + w1r[i]), rm[i], r0[i], r1[i], r2[i]);
      }
    });
    parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
      for (size_t j = jb; j < je; ++j) {
        float* r = q + j * sn;
        const float* fr = flux.data() + j * sn;
        const float* fm = flux.data() + ((j + sn - 1) % sn) * sn;
        for (int i = 0; i < n; ++i) r[i] -= fr[i] - fm[i];
      }
    });
  };
  for (int s = 0; s < subs; ++s) {
    if (((steps + s) & 1) == 0) {
      sweep_x();
      sweep_z();
    } else {
      sweep_z();
      sweep_x();
    }
  }
  // Decay and the margin.
  const bool decay = desc.foam_decay_s > 0;
  const bool margin = desc.margin_texels > 0;
  if (!decay && !margin) return;
  const float kdecay = decay ? static_cast<float>(std::exp(-dt / desc.foam_decay_s)) : 1.0f;
  parallel_for(pool.get(), sn, [&](size_t jb, size_t je) {
    for (size_t j = jb; j < je; ++j) {
      float* r = q + j * sn;
      for (int i = 0; i < n; ++i) {
        r[i] *= kdecay * sponge[j] * sponge[static_cast<size_t>(i)];
      }
    }
  });
}

// Bilinear velocity at world (x, z): periodic inside the window, the
// background current outside it (the margin relaxes the flow to it).
void detail::SurfaceFlowState::velocity_at(double x_m, double z_m, double& ux, double& uz) const {
  const double ox = static_cast<double>(origin_ix) * texel, oz = static_cast<double>(origin_iz) * texel;
  const double u = (x_m - ox) / texel, v = (z_m - oz) / texel;
  if (!(u >= 0 && v >= 0 && u < n && v < n)) {
    ux = bg_x;
    uz = bg_z;
    return;
  }
  const int i0 = static_cast<int>(u), j0 = static_cast<int>(v);
  const int i1 = (i0 + 1) & (n - 1), j1 = (j0 + 1) & (n - 1);
  const double fu = u - i0, fv = v - j0;
  const auto bil = [&](const std::vector<float>& f) {
    const auto at = [&](int i, int j) { return static_cast<double>(f[static_cast<size_t>(j) * static_cast<size_t>(n) + static_cast<size_t>(i)]); };
    return (at(i0, j0) * (1 - fu) + at(i1, j0) * fu) * (1 - fv) + (at(i0, j1) * (1 - fu) + at(i1, j1) * fu) * fv;
  };
  ux = bil(fields.velocity_x);
  uz = bil(fields.velocity_z);
}

// Header step 5: x' = x + dt u(x + dt/2 u(x)) with the new velocity.
void detail::SurfaceFlowState::move_debris() {
  const double dt = desc.time_step_s;
  for (FlowParticle& p : debris) {
    double ux, uz, mx, mz;
    velocity_at(p.x_m, p.z_m, ux, uz);
    velocity_at(p.x_m + 0.5 * dt * ux, p.z_m + 0.5 * dt * uz, mx, mz);
    p.x_m += dt * mx;
    p.z_m += dt * mz;
  }
}

}  // namespace marea
