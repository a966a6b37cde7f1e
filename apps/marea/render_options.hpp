// Parsing helpers of `marea render` (the size "WxH" and vectors "x,y,z"),
// kept apart from CLI11 so they are easy to read and to test.
#pragma once

#include <glm/vec3.hpp>

#include <optional>
#include <string>

namespace marea::app {

struct Size {
  int width = 0, height = 0;
};
// "960x540" -> {960, 540}; nullopt unless both are integers in 16..8192.
std::optional<Size> parse_size(const std::string& text);
// "1,2.5,-3" -> vec3; nullopt unless three finite numbers.
std::optional<glm::vec3> parse_vec3(const std::string& text);

}  // namespace marea::app
