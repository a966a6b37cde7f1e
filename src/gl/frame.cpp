// Names of the frame options (marea/gl/frame.hpp).
#include "marea/gl/frame.hpp"
#include "marea/gl/scene_hook.hpp"

namespace marea::gl {

const char* to_string(ClearMode m) {
  switch (m) {
    case ClearMode::none: return "none";
    case ClearMode::depth: return "depth";
    case ClearMode::all: return "all";
  }
  return "?";
}

const char* to_string(ScenePassKind k) {
  switch (k) {
    case ScenePassKind::main: return "main";
    case ScenePassKind::reflection: return "reflection";
    case ScenePassKind::refraction: return "refraction";
  }
  return "?";
}

const char* to_string(OutputEncoding e) { return e == OutputEncoding::linear_hdr ? "linear_hdr" : "display_srgb"; }

}  // namespace marea::gl
