// bake_formats.hpp (internal) -- NPY and EXR encoded in memory, so that
// bake() can checksum exactly the bytes it writes (write_npy/write_exr are
// these plus marea::write_file_atomic).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "marea/bake.hpp"
#include "marea/result.hpp"

namespace marea::detail {

// `what` names the file in messages. @errors "bake.bad_shape".
Result<std::vector<unsigned char>> encode_npy(const std::string& what, const float* data,
                                              std::span<const size_t> shape, const Logger& log);
// @errors "bake.bad_shape", "bake.write_failed" (tinyexr could not encode).
Result<std::vector<unsigned char>> encode_exr(const std::string& what, int width, int height,
                                              std::span<const ExrChannel> channels, const Logger& log);

}  // namespace marea::detail
