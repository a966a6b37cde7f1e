// The renderers' per-frame settings clamped to the ranges their headers
// document (marea/gl/renderer.hpp, marea/gl/ocean_renderer.hpp); internal
// to marea::gl and GL-free (no GL header, no GL call: unit-tested without a
// context, tests/gl/settings_clamp_test.cpp).
//
// One rule for every field: a finite value outside [lo, hi] becomes the
// nearest end; NaN or an infinity becomes the field's default, and the
// default is the one a default-constructed struct holds (the headers'
// initializers are the single source of the defaults). Each field that is
// changed is logged once per `logged` set ("lake.setting_clamped",
// "ocean.setting_clamped"), naming the field, the value and the range.
#pragma once

#include <glm/vec3.hpp>

#include <set>
#include <span>
#include <string>

#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/log.hpp"

namespace marea::gl::detail {

// A float (or, for vec3 fields, each component's) documented range.
template <class Settings, class T>
struct SettingRange {
  const char* field;
  T Settings::*member;
  float lo, hi;
};

// The tables clamp_settings() applies, in the headers' order. An int field
// (LakeSettings::reflection_update_every) is clamped as its float value.
std::span<const SettingRange<LakeSettings, float>> lake_float_ranges();
std::span<const SettingRange<LakeSettings, int>> lake_int_ranges();
std::span<const SettingRange<OceanRenderSettings, float>> ocean_float_ranges();
std::span<const SettingRange<OceanRenderSettings, glm::vec3>> ocean_vec3_ranges();

// The fields already reported (one warning per field for a renderer's life).
using ClampLogged = std::set<std::string>;

// `in` with every field in its range. OceanRenderSettings::visibility_m = 0
// ("from turbidity") is in range.
LakeSettings clamp_settings(const LakeSettings& in, const Logger& log, ClampLogged& logged);
OceanRenderSettings clamp_settings(const OceanRenderSettings& in, const Logger& log, ClampLogged& logged);

}  // namespace marea::gl::detail
