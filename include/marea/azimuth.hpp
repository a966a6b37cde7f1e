// marea/azimuth.hpp -- the one azimuth convention of marea, for every flag,
// setting and file: a compass bearing in degrees, clockwise from north as
// seen from above, where north is -Z and east is +X (y is up; the world is
// right-handed). So 0 = north (-Z), 90 = east (+X), 180 = south (+Z),
// 270 = west (-X). Any finite value is allowed (taken modulo 360).
//   wind and swell: the direction they travel toward (oceanographic
//                   "toward"; a wind from the west has azimuth 90)
//   sun:            the direction toward the sun
//   camera yaw:     the direction the camera looks
//
// Usage:
//   glm::dvec2 d = marea::azimuth_direction(90.0);   // (1, 0): toward +X
//   double a = marea::azimuth_deg(0.0, 1.0);         // 180: toward +Z
//
// Thread safety: pure functions.
#pragma once

#include <glm/vec2.hpp>

namespace marea {

// Unit horizontal direction (x, z) of a compass azimuth: (sin A, -cos A).
glm::dvec2 azimuth_direction(double azimuth_deg);
// The compass azimuth of a horizontal direction (x, z), in [0, 360); 0
// for the zero vector.
double azimuth_deg(double x, double z);
// The angle of the same direction measured from +X toward +Z (the
// mathematical angle atan2(z, x) of the (x, z) plane), radians: what the
// spectrum's directional spreading compares wave-vector angles with.
double azimuth_to_xz_angle_rad(double azimuth_deg);

}  // namespace marea
