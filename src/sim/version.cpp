#include "marea/version.hpp"

namespace marea {
const char* version_string() { return "0.1.0"; }
}  // namespace marea
