// The renderers' settings clamping without a GL context (issue 7): every
// out-of-range value goes to the nearest end of its range, every NaN or
// infinity to exactly the default-constructed struct's value, each field is
// logged once, and the ranges applied are the ones the public headers'
// comments state (read from the headers themselves), for every numeric
// field the structs have.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "gl/settings_clamp.hpp"

namespace marea::test {
namespace {

struct Captured {
  std::vector<std::pair<std::string, std::string>> warnings;  // id, text
  Logger logger() {
    return Logger([this](const LogMessage& m) { warnings.emplace_back(std::string(m.id), std::string(m.text)); });
  }
  int count(const std::string& field) const {
    int n = 0;
    for (const auto& [id, text] : warnings)
      if (text.find("::" + field + " = ") != std::string::npos) ++n;
    return n;
  }
};

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// Values outside [lo, hi] on each side (and far outside).
std::vector<std::pair<float, float>> outside(float lo, float hi) {
  const float span = hi - lo;
  return {{lo - 0.5f * span, lo}, {lo - 1e30f, lo}, {hi + 0.5f * span, hi}, {hi + 1e30f, hi}};
}

TEST(SettingsClamp, LakeFloatsGoToTheirRangeOrToTheStructDefault) {
  const gl::LakeSettings def;
  for (const auto& r : gl::detail::lake_float_ranges()) {
    SCOPED_TRACE(r.field);
    for (float bad : {kNaN, kInf, -kInf}) {
      Captured cap;
      gl::detail::ClampLogged logged;
      gl::LakeSettings s;
      s.*r.member = bad;
      const gl::LakeSettings c = gl::detail::clamp_settings(s, cap.logger(), logged);
      EXPECT_EQ(c.*r.member, def.*r.member) << bad;
      EXPECT_EQ(cap.count(r.field), 1);
      EXPECT_EQ(cap.warnings.size(), 1u);
      EXPECT_EQ(cap.warnings.at(0).first, "lake.setting_clamped");
    }
    for (const auto& [bad, want] : outside(r.lo, r.hi)) {
      Captured cap;
      gl::detail::ClampLogged logged;
      gl::LakeSettings s;
      s.*r.member = bad;
      EXPECT_EQ(gl::detail::clamp_settings(s, cap.logger(), logged).*r.member, want) << bad;
      // Logged once per field, however often it is out of range.
      s.*r.member = -bad;
      (void)gl::detail::clamp_settings(s, cap.logger(), logged);
      EXPECT_EQ(cap.count(r.field), 1);
    }
    // The ends and the default are in range: unchanged, nothing logged.
    for (float ok : {r.lo, r.hi, def.*r.member}) {
      Captured cap;
      gl::detail::ClampLogged logged;
      gl::LakeSettings s;
      s.*r.member = ok;
      EXPECT_EQ(gl::detail::clamp_settings(s, cap.logger(), logged).*r.member, ok);
      EXPECT_TRUE(cap.warnings.empty());
    }
  }
}

TEST(SettingsClamp, LakeReflectionRateIsClampedAsAnInteger) {
  Captured cap;
  gl::detail::ClampLogged logged;
  gl::LakeSettings s;
  s.reflection_update_every = 0;
  EXPECT_EQ(gl::detail::clamp_settings(s, cap.logger(), logged).reflection_update_every, 1);
  s.reflection_update_every = 5000;
  EXPECT_EQ(gl::detail::clamp_settings(s, cap.logger(), logged).reflection_update_every, 1000);
  s.reflection_update_every = 37;
  EXPECT_EQ(gl::detail::clamp_settings(s, cap.logger(), logged).reflection_update_every, 37);
  EXPECT_EQ(cap.count("reflection_update_every"), 1);
}

TEST(SettingsClamp, OceanFloatsGoToTheirRangeOrToTheStructDefault) {
  const gl::OceanRenderSettings def;
  for (const auto& r : gl::detail::ocean_float_ranges()) {
    SCOPED_TRACE(r.field);
    for (float bad : {kNaN, kInf, -kInf}) {
      Captured cap;
      gl::detail::ClampLogged logged;
      gl::OceanRenderSettings s;
      s.*r.member = bad;
      EXPECT_EQ(gl::detail::clamp_settings(s, cap.logger(), logged).*r.member, def.*r.member) << bad;
      EXPECT_EQ(cap.count(r.field), 1);
      EXPECT_EQ(cap.warnings.at(0).first, "ocean.setting_clamped");
    }
    for (const auto& [bad, want] : outside(r.lo, r.hi)) {
      Captured cap;
      gl::detail::ClampLogged logged;
      gl::OceanRenderSettings s;
      s.*r.member = bad;
      EXPECT_EQ(gl::detail::clamp_settings(s, cap.logger(), logged).*r.member, want) << bad;
      EXPECT_EQ(cap.count(r.field), 1);
    }
  }
  // visibility_m = 0 is "from turbidity" (the default), not out of range.
  Captured cap;
  gl::detail::ClampLogged logged;
  gl::OceanRenderSettings s;
  s.visibility_m = 0;
  EXPECT_EQ(gl::detail::clamp_settings(s, cap.logger(), logged).visibility_m, 0.0f);
  EXPECT_TRUE(cap.warnings.empty());
}

TEST(SettingsClamp, OceanVectorsAreClampedPerComponent) {
  const gl::OceanRenderSettings def;
  for (const auto& r : gl::detail::ocean_vec3_ranges()) {
    SCOPED_TRACE(r.field);
    for (int i = 0; i < 3; ++i) {
      Captured cap;
      gl::detail::ClampLogged logged;
      gl::OceanRenderSettings s;
      (s.*r.member)[i] = kNaN;
      (s.*r.member)[(i + 1) % 3] = r.hi * 2 + 1;
      const gl::OceanRenderSettings c = gl::detail::clamp_settings(s, cap.logger(), logged);
      EXPECT_EQ((c.*r.member)[i], (def.*r.member)[i]);
      EXPECT_EQ((c.*r.member)[(i + 1) % 3], r.hi);
      EXPECT_EQ((c.*r.member)[(i + 2) % 3], (def.*r.member)[(i + 2) % 3]);
      EXPECT_EQ(cap.count(r.field), 1) << "one warning per field, not per component";
    }
  }
}

TEST(SettingsClamp, DefaultsAreInRangeAndPassUnlogged) {
  Captured cap;
  gl::detail::ClampLogged logged;
  (void)gl::detail::clamp_settings(gl::LakeSettings{}, cap.logger(), logged);
  (void)gl::detail::clamp_settings(gl::OceanRenderSettings{}, cap.logger(), logged);
  EXPECT_TRUE(cap.warnings.empty());
}

// The header's text of `struct Name { ... };`.
std::string struct_body(const std::string& header, const std::string& name) {
  std::ifstream in(std::string(MAREA_SOURCE_DIR) + "/include/marea/gl/" + header);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const size_t a = text.find("struct " + name + " {");
  const size_t b = text.find("\n};", a);
  EXPECT_NE(a, std::string::npos) << header << ": no struct " << name;
  return a == std::string::npos ? std::string() : text.substr(a, b - a);
}

// Every numeric field declared in the struct, with the first "lo..hi" of
// its line's comment (empty when it has none).
std::map<std::string, std::pair<double, double>> documented_ranges(const std::string& body,
                                                                   std::vector<std::string>& without) {
  static const std::regex decl(R"(^\s*(?:float|int|glm::vec3)\s+(\w+)\s*(?:=|\{)[^;]*;\s*(?://(.*))?$)");
  static const std::regex range(R"((-?\d+(?:\.\d+)?(?:e[+-]?\d+)?)\.\.(-?\d+(?:\.\d+)?(?:e[+-]?\d+)?))");
  std::map<std::string, std::pair<double, double>> out;
  std::istringstream lines(body);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m, r;
    if (!std::regex_match(line, m, decl)) continue;
    const std::string comment = m[2].str();
    if (std::regex_search(comment, r, range))
      out[m[1].str()] = {std::stod(r[1].str()), std::stod(r[2].str())};
    else
      without.push_back(m[1].str());
  }
  return out;
}

template <class Table>
void expect_documented(const Table& table, std::map<std::string, std::pair<double, double>>& doc) {
  for (const auto& r : table) {
    SCOPED_TRACE(r.field);
    const auto it = doc.find(r.field);
    ASSERT_NE(it, doc.end()) << "the header documents no range for it";
    EXPECT_EQ(static_cast<float>(it->second.first), r.lo);
    EXPECT_EQ(static_cast<float>(it->second.second), r.hi);
    doc.erase(it);
  }
}

TEST(SettingsClamp, RangesAreTheOnesTheHeadersDocumentForEveryField) {
  {
    std::vector<std::string> without;
    auto doc = documented_ranges(struct_body("renderer.hpp", "LakeSettings"), without);
    EXPECT_TRUE(without.empty()) << "LakeSettings field without a documented range: " << without.front();
    expect_documented(gl::detail::lake_float_ranges(), doc);
    expect_documented(gl::detail::lake_int_ranges(), doc);
    for (const auto& [field, r] : doc) ADD_FAILURE() << "LakeSettings::" << field << " is documented but not clamped";
  }
  {
    std::vector<std::string> without;
    auto doc = documented_ranges(struct_body("ocean_renderer.hpp", "OceanRenderSettings"), without);
    EXPECT_TRUE(without.empty()) << "OceanRenderSettings field without a documented range: " << without.front();
    expect_documented(gl::detail::ocean_float_ranges(), doc);
    expect_documented(gl::detail::ocean_vec3_ranges(), doc);
    for (const auto& [field, r] : doc)
      ADD_FAILURE() << "OceanRenderSettings::" << field << " is documented but not clamped";
  }
}

}  // namespace
}  // namespace marea::test
