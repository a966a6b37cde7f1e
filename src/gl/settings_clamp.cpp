// Clamping of LakeSettings and OceanRenderSettings (settings_clamp.hpp). GL-free.
#include "settings_clamp.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace marea::gl::detail {
namespace {

// The ranges written in the headers' comments; settings_clamp_test reads
// the headers and checks each one against these.
constexpr std::array<SettingRange<LakeSettings, float>, 7> kLakeFloats{{
    {"sun_elevation_deg", &LakeSettings::sun_elevation_deg, -10.0f, 90.0f},
    {"sun_azimuth_deg", &LakeSettings::sun_azimuth_deg, -720.0f, 720.0f},
    {"turbidity", &LakeSettings::turbidity, 1.7f, 10.0f},
    {"exposure", &LakeSettings::exposure, 0.01f, 100.0f},
    {"ior", &LakeSettings::ior, 1.0f, 3.0f},
    {"ripple_strength", &LakeSettings::ripple_strength, 0.0f, 4.0f},
    {"water_turbidity", &LakeSettings::water_turbidity, 0.0f, 10.0f},
}};
constexpr std::array<SettingRange<LakeSettings, int>, 1> kLakeInts{{
    {"reflection_update_every", &LakeSettings::reflection_update_every, 1.0f, 1000.0f},
}};
constexpr std::array<SettingRange<OceanRenderSettings, float>, 15> kOceanFloats{{
    {"sun_elevation_deg", &OceanRenderSettings::sun_elevation_deg, -10.0f, 90.0f},
    {"sun_azimuth_deg", &OceanRenderSettings::sun_azimuth_deg, -720.0f, 720.0f},
    {"turbidity", &OceanRenderSettings::turbidity, 1.7f, 10.0f},
    {"overcast", &OceanRenderSettings::overcast, 0.0f, 1.0f},
    {"exposure", &OceanRenderSettings::exposure, 0.01f, 100.0f},
    {"visibility_m", &OceanRenderSettings::visibility_m, 100.0f, 1e6f},  // or exactly 0: from turbidity
    {"ior", &OceanRenderSettings::ior, 1.0f, 3.0f},
    {"water_turbidity", &OceanRenderSettings::water_turbidity, 0.0f, 10.0f},
    {"subsurface", &OceanRenderSettings::subsurface, 0.0f, 4.0f},
    {"bed_depth_m", &OceanRenderSettings::bed_depth_m, 0.0f, 30.0f},
    {"bed_albedo", &OceanRenderSettings::bed_albedo, 0.0f, 1.0f},
    {"foam_intensity", &OceanRenderSettings::foam_intensity, 0.0f, 4.0f},
    {"foam_albedo", &OceanRenderSettings::foam_albedo, 0.0f, 1.0f},
    {"foam_jacobian_threshold", &OceanRenderSettings::foam_jacobian_threshold, -1.0f, 1.0f},
    {"foam_softness", &OceanRenderSettings::foam_softness, 0.01f, 2.0f},
}};
// No vec3 settings today (the water's colour comes from water_turbidity);
// the table stays for the next one.
constexpr std::array<SettingRange<OceanRenderSettings, glm::vec3>, 0> kOceanVec3s{};

// Clamps one value (NaN and infinities -> def), logging once per field.
class Clamper {
 public:
  Clamper(const Logger& log, const char* id, const char* type, ClampLogged& logged)
      : log_(log), id_(id), type_(type), logged_(logged) {}

  float operator()(const char* field, float v, float lo, float hi, float def) const {
    const float c = std::isfinite(v) ? std::clamp(v, lo, hi) : def;
    if (c != v && logged_.insert(field).second)
      log_.warning(id_, std::string(type_) + "::" + field + " = " + std::to_string(v) + " is outside " +
                            std::to_string(lo) + ".." + std::to_string(hi) + "; using " + std::to_string(c));
    return c;
  }

 private:
  const Logger& log_;
  const char* id_;
  const char* type_;
  ClampLogged& logged_;
};

}  // namespace

std::span<const SettingRange<LakeSettings, float>> lake_float_ranges() { return kLakeFloats; }
std::span<const SettingRange<LakeSettings, int>> lake_int_ranges() { return kLakeInts; }
std::span<const SettingRange<OceanRenderSettings, float>> ocean_float_ranges() { return kOceanFloats; }
std::span<const SettingRange<OceanRenderSettings, glm::vec3>> ocean_vec3_ranges() { return kOceanVec3s; }

LakeSettings clamp_settings(const LakeSettings& in, const Logger& log, ClampLogged& logged) {
  const LakeSettings def;  // the one source of the defaults
  const Clamper clamp(log, "lake.setting_clamped", "LakeSettings", logged);
  LakeSettings out = in;
  for (const auto& r : kLakeFloats) out.*r.member = clamp(r.field, in.*r.member, r.lo, r.hi, def.*r.member);
  for (const auto& r : kLakeInts)
    out.*r.member = static_cast<int>(
        clamp(r.field, static_cast<float>(in.*r.member), r.lo, r.hi, static_cast<float>(def.*r.member)));
  return out;
}

OceanRenderSettings clamp_settings(const OceanRenderSettings& in, const Logger& log, ClampLogged& logged) {
  const OceanRenderSettings def;
  const Clamper clamp(log, "ocean.setting_clamped", "OceanRenderSettings", logged);
  OceanRenderSettings out = in;
  for (const auto& r : kOceanFloats) {
    // visibility 0 means "from turbidity"; a NaN falls back to that default.
    if (r.member == &OceanRenderSettings::visibility_m && in.visibility_m == 0.0f) continue;
    out.*r.member = clamp(r.field, in.*r.member, r.lo, r.hi, def.*r.member);
  }
  for (const auto& r : kOceanVec3s)
    for (int i = 0; i < 3; ++i) (out.*r.member)[i] = clamp(r.field, (in.*r.member)[i], r.lo, r.hi, (def.*r.member)[i]);
  return out;
}

}  // namespace marea::gl::detail
