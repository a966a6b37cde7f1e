// The display transform (see marea/display.hpp; shaders/common/tonemap.glsl).
#include "marea/display.hpp"

#include <glm/glm.hpp>

#include <cmath>

namespace marea {

glm::vec3 aces_narkowicz(const glm::vec3& x) {
  constexpr float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
  return glm::clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0f, 1.0f);
}

glm::vec3 linear_to_srgb(const glm::vec3& c) {
  glm::vec3 out;
  for (int i = 0; i < 3; ++i)
    out[i] = c[i] <= 0.0031308f ? 12.92f * c[i] : 1.055f * std::pow(c[i], 1.0f / 2.4f) - 0.055f;
  return out;
}

glm::vec3 display_encode(const glm::vec3& hdr) { return linear_to_srgb(aces_narkowicz(glm::max(hdr, glm::vec3(0.0f)))); }

}  // namespace marea
