// npy.cpp -- NumPy .npy writer, format version 1.0 (numpy's
// "A Simple File Format for NumPy Arrays", NEP 1): magic "\x93NUMPY", version
// 1.0, a little-endian uint16 header length, then an ASCII dict padded with
// spaces and ending in '\n' so that the data start on a 64-byte boundary.
// Encoded in memory, written by marea::write_file_atomic.
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "logged_error.hpp"
#include "bake_formats.hpp"
#include "marea/bake.hpp"
#include "marea/output_file.hpp"

namespace marea {

namespace detail {

Result<std::vector<unsigned char>> encode_npy(const std::string& path, const float* data,
                                              std::span<const size_t> shape, const Logger& log) {
  if (shape.empty() || shape.size() > 4 || data == nullptr)
    return detail::logged_error(log, "bake.bad_shape", "write_npy " + path + ": need 1..4 dimensions and data");
  // Header dict, e.g. {'descr': '<f4', 'fortran_order': False, 'shape': (64, 64, 3), }
  std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (";
  size_t count = 1;
  for (size_t d : shape) {
    if (d == 0) return detail::logged_error(log, "bake.bad_shape", "write_npy " + path + ": zero-length dimension");
    dict += std::to_string(d) + ", ";
    count *= d;
  }
  dict.erase(dict.size() - (shape.size() > 1 ? 2 : 1));  // "(64, 64)" but "(64,)"
  dict += "), }";
  // Pad: 6 magic + 2 version + 2 length + dict + '\n' = multiple of 64.
  const size_t preamble = 10;
  size_t total = preamble + dict.size() + 1;
  const size_t padded = (total + 63) / 64 * 64;
  dict.append(padded - total, ' ');
  dict += '\n';
  const auto header_len = static_cast<uint16_t>(dict.size());

  // The whole file in memory, then one atomic write (marea/output_file.hpp).
  std::vector<unsigned char> bytes;
  bytes.reserve(10 + dict.size() + count * sizeof(float));
  const unsigned char head[10] = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, static_cast<unsigned char>(header_len & 0xff),
                                  static_cast<unsigned char>(header_len >> 8)};
  bytes.insert(bytes.end(), head, head + sizeof head);
  bytes.insert(bytes.end(), dict.begin(), dict.end());
  const size_t at = bytes.size();
  bytes.resize(at + count * sizeof(float));
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(bytes.data() + at, data, count * sizeof(float));
  } else {
    for (size_t i = 0; i < count; ++i) {  // stored little-endian whatever the host
      const uint32_t u = std::bit_cast<uint32_t>(data[i]);
      for (size_t b = 0; b < 4; ++b) bytes[at + 4 * i + b] = static_cast<unsigned char>(u >> (8 * b));
    }
  }
  return bytes;
}

}  // namespace detail

Result<void> write_npy(const std::string& path, const float* data, std::span<const size_t> shape, const Logger& log) {
  auto bytes = detail::encode_npy(path, data, shape, log);
  if (!bytes) return bytes.error();
  return write_file_atomic(path, *bytes, {}, log);
}

}  // namespace marea
