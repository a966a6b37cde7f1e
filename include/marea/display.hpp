// marea/display.hpp -- the display transform the renderers apply to scene
// radiance when they write display-referred output, as plain functions: an
// engine that takes marea's linear HDR output (OutputEncoding::linear_hdr,
// marea/gl/frame.hpp) can apply the same curve, and tests compare the GPU's
// encoding with it. Mirrors shaders/common/tonemap.glsl.
//
// What it does NOT do: no auto exposure, no colour grading, no other curves;
// the engine that wants its own tone mapping takes the linear output.
//
// Usage:
//   glm::vec3 srgb = marea::display_encode(hdr_pixel);   // hdr = radiance * exposure
//
// Thread safety: pure functions.
#pragma once

#include <glm/vec3.hpp>

namespace marea {

// ACES filmic tone curve, Narkowicz (2015) fit of the RRT+ODT, clamped to 0..1.
glm::vec3 aces_narkowicz(const glm::vec3& exposed);
// sRGB transfer function (IEC 61966-2-1), linear 0..1 -> encoded 0..1.
glm::vec3 linear_to_srgb(const glm::vec3& linear);
// What display-referred output writes for an exposed radiance value (the
// linear_hdr output): linear_to_srgb(aces_narkowicz(max(hdr, 0))).
glm::vec3 display_encode(const glm::vec3& hdr);

}  // namespace marea
