// body_math.hpp (internal) -- small vector, quaternion and 3x3 helpers of
// the body simulation (marea/bodies.hpp), in double precision.
#pragma once

#include <cmath>

#include "marea/bodies.hpp"

namespace marea::detail {

inline Vec3d add(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3d scale(const Vec3d& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3d& a) { return std::sqrt(dot(a, a)); }

inline Vec3d mul(const Mat3d& m, const Vec3d& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// Inverse of a symmetric positive definite 3x3 (an inertia tensor).
inline Mat3d inverse(const Mat3d& m) {
  const double a = m[0][0], b = m[0][1], c = m[0][2], d = m[1][0], e = m[1][1], f = m[1][2], g = m[2][0],
               h = m[2][1], i = m[2][2];
  const double A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const double det = a * A + b * B + c * C;
  if (!(std::abs(det) > 0)) return {};
  const double s = 1.0 / det;
  return {{{A * s, -(b * i - c * h) * s, (b * f - c * e) * s},
           {B * s, (a * i - c * g) * s, -(a * f - c * d) * s},
           {C * s, -(a * h - b * g) * s, (a * e - b * d) * s}}};
}

inline Quatd qmul(const Quatd& p, const Quatd& q) {
  return {p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3], p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
          p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1], p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0]};
}
inline Quatd conj(const Quatd& q) { return {q[0], -q[1], -q[2], -q[3]}; }
inline Quatd normalized(const Quatd& q) {
  const double l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return l > 0 ? Quatd{q[0] / l, q[1] / l, q[2] / l, q[3] / l} : Quatd{1, 0, 0, 0};
}

}  // namespace marea::detail
