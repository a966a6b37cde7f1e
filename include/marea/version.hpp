// marea/version.hpp -- the library version, for logs and bake sidecars.
#pragma once

namespace marea {
// "MAJOR.MINOR.PATCH" of the linked library.
const char* version_string();
}  // namespace marea
