// PNG files of the CLI and the viewer, written through the library's one
// output writer (marea/output_file.hpp): encoded in memory, then replaced
// atomically, so a failed or interrupted write never leaves a torn PNG or
// destroys the previous one.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "marea/log.hpp"
#include "marea/output_file.hpp"

namespace marea::app {

// Writes width x height RGBA8 pixels (top row first, or bottom row first
// with `bottom_up`, as glReadPixels gives them) to `path`. On failure logs
// the writer's error ("cannot write 'x.png': No space left on device") and
// returns false.
bool write_png_file(const std::string& path, int width, int height, std::span<const uint8_t> rgba, bool bottom_up,
                    const OutputOptions& options, const Logger& log);

}  // namespace marea::app
