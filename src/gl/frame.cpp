// Names of the frame options (marea/gl/frame.hpp).
#include "marea/gl/frame.hpp"

namespace marea::gl {

const char* to_string(ClearMode m) {
  switch (m) {
    case ClearMode::none: return "none";
    case ClearMode::depth: return "depth";
    case ClearMode::all: return "all";
  }
  return "?";
}

const char* to_string(OutputEncoding e) { return e == OutputEncoding::linear_hdr ? "linear_hdr" : "display_srgb"; }

}  // namespace marea::gl
