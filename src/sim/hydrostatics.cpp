// hydrostatics.cpp -- the water's forces on a triangle mesh: pressure over
// each triangle's submerged part, cut at the surface, and drag
// (marea/bodies.hpp has the model and its sources).
#include <algorithm>
#include <cmath>
#include <vector>

#include "body_math.hpp"
#include "hull_clip.hpp"
#include "marea/bodies.hpp"

namespace marea {

using detail::add;
using detail::cross;
using detail::dot;
using detail::norm;
using detail::scale;
using detail::sub;
using detail::Wet;

Vec3d rotate(const Quatd& q, const Vec3d& v) {
  // v' = v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z).
  const Vec3d u{q[1], q[2], q[3]};
  const Vec3d t = scale(cross(u, v), 2.0);
  return add(add(v, scale(t, q[0])), cross(u, t));
}

Quatd quaternion_from_euler_deg(const Vec3d& r) {
  const double k = 3.14159265358979323846 / 360.0;  // half angle, radians
  const Quatd qx{std::cos(r[0] * k), std::sin(r[0] * k), 0, 0};
  const Quatd qy{std::cos(r[1] * k), 0, std::sin(r[1] * k), 0};
  const Quatd qz{std::cos(r[2] * k), 0, 0, std::sin(r[2] * k)};
  return detail::normalized(detail::qmul(qz, detail::qmul(qy, qx)));
}

namespace {

// Adds the pressure and drag of one submerged triangle (a, b, c), depths
// >= 0 at its corners, to `out`.
struct Integrator {
  const BodyState& s;
  double rho, g, length_m;
  const HydroCoefficients& k;
  Vec3d water_velocity;
  WaterForces& out;

  void triangle(const Wet& a, const Wet& b, const Wet& c) const {
    const Vec3d area_vec = scale(cross(sub(b.p, a.p), sub(c.p, a.p)), 0.5);  // A n, outward
    const double area = norm(area_vec);
    if (!(area > 0)) return;
    const double pa = rho * g * a.d, pb = rho * g * b.d, pc = rho * g * c.d, psum = pa + pb + pc;
    // Pressure: F = -A n (pa + pb + pc) / 3, at the centre of pressure.
    const Vec3d f = scale(area_vec, -psum / 3.0);
    Vec3d cp = scale(add(add(a.p, b.p), c.p), 1.0 / 3.0);
    if (psum > 0) {
      const Vec3d sum_x = add(add(a.p, b.p), c.p);
      const Vec3d px = add(add(scale(a.p, pa), scale(b.p, pb)), scale(c.p, pc));
      cp = scale(add(scale(sum_x, psum), px), 1.0 / (4.0 * psum));
    }
    out.buoyancy_N = add(out.buoyancy_N, f);
    out.torque_Nm = add(out.torque_Nm, cross(sub(cp, s.position_m), f));
    out.wetted_area_m2 += area;
    out.footprint_m2 += std::max(0.0, -area_vec[1]);
    // Drag at the centroid, against the water's velocity.
    const Vec3d centroid = scale(add(add(a.p, b.p), c.p), 1.0 / 3.0);
    const Vec3d r = sub(centroid, s.position_m);
    const Vec3d v = sub(add(s.velocity_mps, cross(s.angular_velocity_radps, r)), water_velocity);
    const Vec3d n = scale(area_vec, 1.0 / area);
    const double vn = dot(v, n);
    const Vec3d vt = sub(v, scale(n, vn));
    Vec3d drag = scale(n, -(0.5 * rho * k.pressure_drag * std::abs(vn) * vn + k.linear_drag_kgm2s * vn) * area);
    if (k.skin_friction) {
      const double speed = norm(v);
      const double re = speed * length_m / k.water_viscosity_m2ps;
      if (re > 1e3) {
        const double lg = std::log10(re) - 2.0;
        const double cf = 0.075 / (lg * lg);  // ITTC 1957 model-ship correlation line
        drag = add(drag, scale(vt, -0.5 * rho * cf * norm(vt) * area));
      }
    }
    out.drag_N = add(out.drag_N, drag);
    out.torque_Nm = add(out.torque_Nm, cross(r, drag));
  }
};

// Wind on one emerged part: the pressure drag of the water's model in air,
// -1/2 rho_air C_p A |v_n| v_n n, v the part's velocity less the wind's
// (no linear term, no skin friction: air's are small beside it).
void wind_on(const Wet& a, const Wet& b, const Wet& c, const BodyState& s, const Vec3d& wind, double cp,
             WaterForces& out) {
  const Vec3d area_vec = scale(cross(sub(b.p, a.p), sub(c.p, a.p)), 0.5);
  const double area = norm(area_vec);
  if (!(area > 0)) return;
  const Vec3d n = scale(area_vec, 1.0 / area);
  const Vec3d r = sub(scale(add(add(a.p, b.p), c.p), 1.0 / 3.0), s.position_m);
  const Vec3d v = sub(add(s.velocity_mps, cross(s.angular_velocity_radps, r)), wind);
  const double vn = dot(v, n);
  const Vec3d f = scale(n, -0.5 * kAirDensity_kgm3 * cp * std::abs(vn) * vn * area);
  out.wind_N = add(out.wind_N, f);
  out.torque_Nm = add(out.torque_Nm, cross(r, f));
  out.emerged_area_m2 += area;
}

}  // namespace

WaterForces water_forces(const TriangleMesh& mesh, const BodyState& s, const WaterSurface& water, double rho,
                         double length_m, const HydroCoefficients& k, const Vec3d& wind_mps) {
  const double g = 9.81;
  WaterForces out;
  const detail::WetHull hull = detail::wet_hull(mesh, s, water);
  out.waterline_height_m = hull.mean_surface_m;
  // The water's own velocity at the body (orbital + dynamic waves).
  const SurfaceSample at = water.query(s.position_m[0], s.position_m[2]);
  Vec3d u{at.velocity_mps[0], at.velocity_mps[1], at.velocity_mps[2]};
  for (double& c : u)
    if (!std::isfinite(c)) c = 0.0;
  out.water_velocity_mps = u;
  out.draft_m = water.query_height(s.position_m[0], s.position_m[2]) - hull.lowest_y_m;

  const Integrator in{s, rho, g, length_m, k, u, out};
  detail::for_each_submerged(mesh, hull, [&](const Wet& a, const Wet& b, const Wet& c) { in.triangle(a, b, c); });
  if (wind_mps[0] != 0 || wind_mps[1] != 0 || wind_mps[2] != 0)
    detail::for_each_emerged(mesh, hull, [&](const Wet& a, const Wet& b, const Wet& c) {
      wind_on(a, b, c, s, wind_mps, k.pressure_drag, out);
    });
  out.force_N = add(add(out.buoyancy_N, out.drag_N), out.wind_N);
  out.submerged_volume_m3 = out.buoyancy_N[1] / (rho * g);
  return out;
}

}  // namespace marea
