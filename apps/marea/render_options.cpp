#include "render_options.hpp"

#include <cmath>
#include <cstdlib>
#include <regex>

namespace marea::app {

std::optional<Size> parse_size(const std::string& text) {
  static const std::regex re(R"(^\s*(\d{1,5})\s*[xX]\s*(\d{1,5})\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, re)) return std::nullopt;
  const int w = std::stoi(m[1].str()), h = std::stoi(m[2].str());
  if (w < 16 || h < 16 || w > 8192 || h > 8192) return std::nullopt;
  return Size{w, h};
}

std::optional<glm::vec3> parse_vec3(const std::string& text) {
  glm::vec3 v(0.0f);
  const char* p = text.c_str();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    const float f = std::strtof(p, &end);
    if (end == p || !std::isfinite(f)) return std::nullopt;
    v[i] = f;
    p = end;
    while (*p == ' ') ++p;
    if (i < 2) {
      if (*p != ',') return std::nullopt;
      ++p;
    }
  }
  while (*p == ' ') ++p;
  if (*p != '\0') return std::nullopt;
  return v;
}

}  // namespace marea::app
