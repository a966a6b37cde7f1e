// npy.cpp -- NumPy .npy writer, format version 1.0 (numpy's
// "A Simple File Format for NumPy Arrays", NEP 1): magic "\x93NUMPY", version
// 1.0, a little-endian uint16 header length, then an ASCII dict padded with
// spaces and ending in '\n' so that the data start on a 64-byte boundary.
#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "logged_error.hpp"
#include "marea/bake.hpp"

namespace marea {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

Result<void> write_npy(const std::string& path, const float* data, std::span<const size_t> shape, const Logger& log) {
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

  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "wb"));
  if (!f)
    return detail::logged_error(log, "bake.write_failed",
                                "cannot open " + path + " for writing: " + std::strerror(errno));
  const unsigned char head[10] = {0x93,
                                  'N',
                                  'U',
                                  'M',
                                  'P',
                                  'Y',
                                  1,
                                  0,
                                  static_cast<unsigned char>(header_len & 0xff),
                                  static_cast<unsigned char>(header_len >> 8)};
  bool ok = std::fwrite(head, 1, sizeof head, f.get()) == sizeof head;
  ok = ok && std::fwrite(dict.data(), 1, dict.size(), f.get()) == dict.size();
  if constexpr (std::endian::native == std::endian::little) {
    ok = ok && std::fwrite(data, sizeof(float), count, f.get()) == count;
  } else {
    for (size_t i = 0; ok && i < count; ++i) {
      const uint32_t u = std::bit_cast<uint32_t>(data[i]);
      const uint32_t v = (u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24);
      ok = std::fwrite(&v, 4, 1, f.get()) == 1;
    }
  }
  if (std::fclose(f.release()) != 0) ok = false;
  if (!ok)
    return detail::logged_error(log, "bake.write_failed", "writing " + path + " failed: " + std::strerror(errno));
  return {};
}

}  // namespace marea
