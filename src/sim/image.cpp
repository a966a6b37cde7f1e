// Image decoding, GL-free: the file checks, the format signature, a header
// probe that finds zero-sized, absurd and truncated files before stb_image
// sees them, then stb_image for the pixels (BMP, PNG, JPEG, TGA, HDR).
//
// Why probe the headers ourselves: stb_image reads zeros past the end of a
// buffer, so a truncated JPEG or RLE TGA "decodes" into a half-black image,
// and its error strings do not say which file or what is wrong. The probe
// also lets the extension be a hint only: the content decides the format.
#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include "image_internal.hpp"
#include "marea/image.hpp"

namespace marea {
namespace {

using Bytes = std::span<const unsigned char>;

constexpr const char* kSupported = "supported formats are BMP, PNG, JPEG, TGA and HDR (Radiance)";

Error make_error(const char* id, const std::filesystem::path& path, const std::string& reason) {
  return detail::image_error(id, path, reason);
}

bool starts_with(Bytes b, const char* sig, size_t n) { return b.size() >= n && std::memcmp(b.data(), sig, n) == 0; }

uint32_t be32(Bytes b, size_t at) {
  return (uint32_t{b[at]} << 24) | (uint32_t{b[at + 1]} << 16) | (uint32_t{b[at + 2]} << 8) | uint32_t{b[at + 3]};
}
uint32_t be16(Bytes b, size_t at) { return (uint32_t{b[at]} << 8) | uint32_t{b[at + 1]}; }
uint32_t le16(Bytes b, size_t at) { return uint32_t{b[at]} | (uint32_t{b[at + 1]} << 8); }
uint32_t le32(Bytes b, size_t at) { return le16(b, at) | (le16(b, at + 2) << 16); }

bool plausible_tga(Bytes b) {
  // TGA has no magic number: accept only a header whose every field is one
  // of the values the format defines (Truevision TGA 2.0 spec, "Header").
  if (b.size() < 18) return false;
  const unsigned cmap_type = b[1], type = b[2], cmap_entry = b[7], bpp = b[16], desc = b[17];
  if (cmap_type > 1) return false;
  if (type != 1 && type != 2 && type != 3 && type != 9 && type != 10 && type != 11) return false;
  if ((type == 1 || type == 9) && cmap_type != 1) return false;
  if (cmap_type == 1 && cmap_entry != 15 && cmap_entry != 16 && cmap_entry != 24 && cmap_entry != 32) return false;
  if (bpp != 8 && bpp != 15 && bpp != 16 && bpp != 24 && bpp != 32) return false;
  if ((desc & 0xC0) != 0) return false;  // interleaving: obsolete, never written
  return true;
}

// A name for formats we recognise but do not decode; nullptr when unknown.
const char* unsupported_signature(Bytes b) {
  if (starts_with(b, "GIF87a", 6) || starts_with(b, "GIF89a", 6)) return "a GIF image";
  if (starts_with(b, "II*\0", 4) || starts_with(b, "MM\0*", 4)) return "a TIFF image";
  if (b.size() >= 12 && starts_with(b, "RIFF", 4) && std::memcmp(b.data() + 8, "WEBP", 4) == 0) return "a WebP image";
  if (starts_with(b, "8BPS", 4)) return "a Photoshop (PSD) image";
  if (starts_with(b, "\x76\x2f\x31\x01", 4)) return "an OpenEXR image";
  if (starts_with(b, "\xabKTX", 4)) return "a KTX texture";
  if (starts_with(b, "DDS ", 4)) return "a DDS texture";
  if (starts_with(b, "qoif", 4)) return "a QOI image";
  if (starts_with(b, "\0\0\0\x0cjP  ", 8)) return "a JPEG 2000 image";
  if (b.size() >= 12 && std::memcmp(b.data() + 4, "ftyp", 4) == 0) return "an ISO media file (HEIF/AVIF/MP4)";
  if (starts_with(b, "\0\0\1\0", 4)) return "a Windows icon (ICO)";
  if (starts_with(b, "PK\3\4", 4)) return "a ZIP archive";
  if (starts_with(b, "%PDF", 4)) return "a PDF document";
  if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7' && (b[2] == '\n' || b[2] == ' ' || b[2] == '\r'))
    return "a PNM/PAM image";
  return nullptr;
}

// The format whose signature or fixed header a too-short file begins, if
// any: "\x89PN" is a cut PNG, not text. TGA has no signature, so a short
// file counts as a cut TGA only under a TGA name.
const char* signature_prefix(Bytes b, ImageFormat named) {
  auto prefix_of = [&](const char* sig, size_t n) { return b.size() < n && std::memcmp(b.data(), sig, b.size()) == 0; };
  if (prefix_of("\x89PNG\r\n\x1a\n", 8)) return "PNG";
  if (prefix_of("\xFF\xD8\xFF", 3)) return "JPEG";
  if ((b.size() >= 2 || named == ImageFormat::hdr) && (prefix_of("#?RADIANCE", 10) || prefix_of("#?RGBE", 6)))
    return "Radiance HDR";
  if (b.size() < 18 && (starts_with(b, "BM", 2) || (b.size() == 1 && b[0] == 'B' && named == ImageFormat::bmp)))
    return "BMP";
  if (b.size() < 18 && named == ImageFormat::tga) return "TGA";
  return nullptr;
}

bool looks_like_text(Bytes b) {
  const size_t n = std::min<size_t>(b.size(), 512);
  for (size_t i = 0; i < n; ++i) {
    const unsigned c = b[i];
    const bool control = c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v';
    if (control || c == 0x7f) return false;
  }
  return n > 0;
}

std::string hex_prefix(Bytes b) {
  std::string s;
  char buf[4];
  for (size_t i = 0; i < std::min<size_t>(b.size(), 8); ++i) {
    std::snprintf(buf, sizeof buf, "%s%02X", i ? " " : "", b[i]);
    s += buf;
  }
  return s;
}

std::string dims(uint64_t w, uint64_t h) { return std::to_string(w) + "x" + std::to_string(h); }

using Probe = detail::ImageExtent;

// Header probes: the size the header claims, or the reason the file is
// truncated ("texture.truncated") or malformed ("texture.corrupt").
Result<Probe> probe_png(Bytes b, const std::filesystem::path& path) {
  // PNG spec 5.3: 8-byte signature, then chunks (length, type, data, CRC);
  // IHDR first, IEND last.
  if (b.size() < 33)
    return make_error("texture.truncated", path, "PNG ends inside its header (" + std::to_string(b.size()) + " bytes)");
  if (be32(b, 8) != 13 || std::memcmp(b.data() + 12, "IHDR", 4) != 0)
    return make_error("texture.corrupt", path, "PNG does not start with an IHDR chunk");
  Probe p{be32(b, 16), be32(b, 20)};
  size_t at = 8;
  while (true) {
    if (at + 8 > b.size())
      return make_error("texture.truncated", path,
                        "PNG ends at byte " + std::to_string(b.size()) + " before its IEND chunk");
    const uint64_t length = be32(b, at);
    const std::string type(reinterpret_cast<const char*>(b.data() + at + 4), 4);
    if (length > 0x7fffffffu) return make_error("texture.corrupt", path, "PNG chunk '" + type + "' has a bad length");
    if (at + 12 + length > b.size())
      return make_error("texture.truncated", path,
                        "PNG chunk '" + type + "' at byte " + std::to_string(at) + " needs " +
                            std::to_string(12 + length) + " bytes, the file ends " + std::to_string(b.size() - at) +
                            " bytes after it starts");
    if (type == "IEND") break;
    at += 12 + length;
  }
  return p;
}

// 8x8 blocks in a JPEG frame: per component, ceil(ceil(X * H / Hmax) / 8) x
// ceil(ceil(Y * V / Vmax) / 8) (T.81 A.1.1). 0 when a sampling factor is
// outside 1..4 (stb_image rejects those itself).
uint64_t jpeg_blocks(const Probe& frame, const std::vector<unsigned>& sampling) {
  unsigned hmax = 1, vmax = 1;
  for (unsigned hv : sampling) {
    if ((hv >> 4) < 1 || (hv >> 4) > 4 || (hv & 15) < 1 || (hv & 15) > 4) return 0;
    hmax = std::max(hmax, hv >> 4);
    vmax = std::max(vmax, hv & 15);
  }
  uint64_t blocks = 0;
  for (unsigned hv : sampling) {
    const uint64_t w = (frame.width * (hv >> 4) + hmax - 1) / hmax, h = (frame.height * (hv & 15) + vmax - 1) / vmax;
    blocks += ((w + 7) / 8) * ((h + 7) / 8);
  }
  return blocks;
}

Result<Probe> probe_jpeg(Bytes b, const std::filesystem::path& path) {
  // JPEG (ITU T.81, B.1): markers FF xx; segments carry a 16-bit length;
  // the frame header SOFn holds height then width; the file ends with EOI
  // (FF D9). Inside entropy-coded data FF is stuffed as FF 00 and restart
  // markers are FF D0..D7, so any other FF xx after a scan is the next
  // marker. Every segment up to EOI is checked, not only those before the
  // first scan: stb_image also reads the tables between the scans of a
  // progressive file, and a DHT there with more than 256 codes made it
  // index past its Huffman arrays (found by fuzz/fuzz_image).
  size_t at = 2;
  bool scanned = false;  // past the first scan's header
  std::optional<Probe> frame;
  bool progressive = false;
  bool huffman[2][4] = {}, quant[4] = {};  // tables defined so far: [DC/AC][id], [id]
  std::vector<unsigned> frame_quant;       // each frame component's quantisation table
  std::vector<unsigned> frame_sampling;    // each frame component's H << 4 | V
  uint64_t entropy_bytes = 0;              // entropy-coded data of all scans
  while (true) {
    while (at < b.size() && b[at] != 0xFF) ++at;  // tolerate junk between segments
    while (at < b.size() && b[at] == 0xFF) ++at;  // fill bytes
    if (at >= b.size()) {
      if (scanned)
        return make_error("texture.truncated", path,
                          "JPEG has no end-of-image marker (FF D9): the file stops after its image data at byte " +
                              std::to_string(b.size()));
      return make_error("texture.truncated", path,
                        "JPEG ends at byte " + std::to_string(b.size()) +
                            (frame ? " before its first scan" : " before its frame header"));
    }
    const unsigned marker = b[at++];
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;  // no length
    if (marker == 0xD9) {
      if (scanned) {
        // Every 8x8 block costs at least one bit of Huffman code (the DC
        // difference category; T.81 F.1.2.1, G.1.2.1), so the scans must
        // hold at least blocks / 8 bytes. stb_image decodes missing data as
        // zeros: a 710-byte file claiming 8968x4100 "decoded" into 147 MB of
        // pixels in seconds (found by fuzz/fuzz_image as a timeout).
        const uint64_t blocks = jpeg_blocks(*frame, frame_sampling);
        if (entropy_bytes * 8 < blocks)
          return make_error("texture.truncated", path,
                            "JPEG of " + dims(frame->width, frame->height) + " holds " + std::to_string(entropy_bytes) +
                                " bytes of image data, under the " + std::to_string((blocks + 7) / 8) + " its " +
                                std::to_string(blocks) +
                                " blocks need at least one bit each (the file is cut, or its header lies)");
        return *frame;
      }
      return make_error("texture.corrupt", path, "JPEG ends (EOI) before any scan");
    }
    if (at + 2 > b.size()) return make_error("texture.truncated", path, "JPEG ends inside a segment header");
    const size_t length = be16(b, at);
    if (length < 2) return make_error("texture.corrupt", path, "JPEG segment with a bad length");
    if (at + length > b.size())
      return make_error("texture.truncated", path,
                        "JPEG segment at byte " + std::to_string(at - 2) + " needs " + std::to_string(length) +
                            " bytes, the file ends " + std::to_string(b.size() - at) + " bytes later");
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    const size_t end = at + length;
    if (sof) {
      if (length < 8) return make_error("texture.corrupt", path, "JPEG frame header too short");
      frame = Probe{be16(b, at + 5), be16(b, at + 3)};
      progressive = marker == 0xC2 || marker == 0xC6 || marker == 0xCA || marker == 0xCE;
      frame_quant.clear();
      frame_sampling.clear();
      for (size_t c = at + 8; c + 3 <= end && frame_quant.size() < b[at + 7]; c += 3) {
        frame_sampling.push_back(b[c + 1]);
        frame_quant.push_back(b[c + 2]);
      }
    } else if (marker == 0xC4) {
      // DHT (B.2.4.2): Tc/Th, 16 code counts, then the values.
      for (size_t t = at + 2; t < end;) {
        if (t + 17 > end) return make_error("texture.corrupt", path, "JPEG Huffman table cut short");
        const unsigned cls = b[t] >> 4, id = b[t] & 15;
        size_t n = 0;
        for (size_t k = 1; k <= 16; ++k) n += b[t + k];
        if (cls > 1 || id > 3 || n > 256 || t + 17 + n > end)
          return make_error("texture.corrupt", path, "JPEG Huffman table is malformed");
        huffman[cls][id] = true;
        t += 17 + n;
      }
    } else if (marker == 0xDB) {
      // DQT (B.2.4.1): Pq/Tq, then 64 entries of 8 or 16 bits.
      for (size_t t = at + 2; t < end;) {
        const unsigned precision = b[t] >> 4, id = b[t] & 15;
        const size_t n = precision == 0 ? 64 : 128;
        if (precision > 1 || id > 3 || t + 1 + n > end)
          return make_error("texture.corrupt", path, "JPEG quantisation table is malformed");
        quant[id] = true;
        t += 1 + n;
      }
    } else if (marker == 0xDA && frame) {
      // SOS (B.2.3): every table the first scan and the frame use must be
      // defined. stb_image decodes with whatever an undefined table's
      // memory holds, which makes a damaged file decode differently from
      // run to run.
      const size_t count = length >= 3 ? b[at + 2] : 0;
      if (length < 6 + 2 * count) return make_error("texture.corrupt", path, "JPEG scan header too short");
      const unsigned spectral_start = b[at + 3 + 2 * count];
      for (size_t c = 0; c < count; ++c) {
        const unsigned dc = b[at + 4 + 2 * c] >> 4, ac = b[at + 4 + 2 * c] & 15;
        const bool needs_dc = !progressive || spectral_start == 0, needs_ac = !progressive || spectral_start != 0;
        if ((needs_dc && (dc > 3 || !huffman[0][dc])) || (needs_ac && (ac > 3 || !huffman[1][ac])))
          return make_error("texture.corrupt", path, "JPEG scan uses a Huffman table that is never defined");
      }
      for (unsigned q : frame_quant)
        if (q > 3 || !quant[q])
          return make_error("texture.corrupt", path,
                            "JPEG frame uses quantisation table " + std::to_string(q) + ", which is never defined");
    }
    at = end;
    if (marker != 0xDA) continue;
    // Start of scan: skip its entropy-coded data to the next marker.
    if (!frame) return make_error("texture.corrupt", path, "JPEG has a scan but no frame header");
    scanned = true;
    const size_t scan_start = at;
    while (true) {
      while (at < b.size() && b[at] != 0xFF) ++at;
      if (at + 1 >= b.size())
        return make_error("texture.truncated", path,
                          "JPEG has no end-of-image marker (FF D9): the file stops inside its image data at byte " +
                              std::to_string(b.size()));
      const unsigned next = b[at + 1];
      if (next == 0x00 || (next >= 0xD0 && next <= 0xD7)) {
        at += 2;  // stuffed FF, or a restart marker inside the scan
        continue;
      }
      if (next == 0xFF) {
        ++at;  // fill byte before a marker
        continue;
      }
      break;  // a marker: the outer loop reads it
    }
    entropy_bytes += at - scan_start;
  }
}

Result<Probe> probe_bmp(Bytes b, const std::filesystem::path& path) {
  // BMP: 14-byte file header (pixel offset at 10), then a DIB header whose
  // size tells its kind: 12 = OS/2 core (16-bit sizes), >= 40 = Windows.
  if (b.size() < 26)
    return make_error("texture.truncated", path, "BMP ends inside its header (" + std::to_string(b.size()) + " bytes)");
  const uint32_t offset = le32(b, 10), dib = le32(b, 14);
  Probe p;
  uint32_t bpp = 0, compression = 0;
  if (dib == 12) {
    p = Probe{le16(b, 18), le16(b, 20)};
    bpp = le16(b, 24);
  } else {
    if (b.size() < 34) return make_error("texture.truncated", path, "BMP ends inside its header");
    const auto w = static_cast<int32_t>(le32(b, 18)), h = static_cast<int32_t>(le32(b, 22));
    if (w < 0) return make_error("texture.corrupt", path, "BMP header gives a negative width " + std::to_string(w));
    p = Probe{static_cast<uint64_t>(w), h < 0 ? uint64_t(-int64_t{h}) : uint64_t(h)};  // h < 0: top-down rows
    bpp = le16(b, 28);
    compression = le32(b, 30);
  }
  if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24 && bpp != 32)
    return make_error("texture.corrupt", path, "BMP header gives " + std::to_string(bpp) + " bits per pixel");
  if (compression == 1 || compression == 2)
    return make_error("texture.unsupported_format", path,
                      "is a run-length compressed BMP (BI_RLE8/BI_RLE4), which is not supported; save it uncompressed");
  if (compression != 0 && compression != 3)
    return make_error("texture.unsupported_format", path,
                      "is a BMP with compression type " + std::to_string(compression) +
                          " (only uncompressed and bit-field BMPs are supported)");
  {  // BI_RGB, BI_BITFIELDS: rows padded to 4 bytes
    const uint64_t row = (uint64_t{bpp} * p.width + 31) / 32 * 4;
    const uint64_t need = uint64_t{offset} + row * p.height;
    if (p.width != 0 && p.height != 0 && p.width <= kMaxImageSize && p.height <= kMaxImageSize && need > b.size())
      return make_error("texture.truncated", path,
                        "BMP of " + dims(p.width, p.height) + " needs " + std::to_string(need) +
                            " bytes, the file has " + std::to_string(b.size()));
  }
  return p;
}

Result<Probe> probe_tga(Bytes b, const std::filesystem::path& path) {
  const Probe p{le16(b, 12), le16(b, 14)};
  const unsigned type = b[2], bpp = b[16];
  const uint64_t pixel_bytes = (bpp + 7) / 8;
  uint64_t at = 18 + uint64_t{b[0]} + (b[1] ? uint64_t{le16(b, 5)} * ((b[7] + 7u) / 8u) : 0);
  const uint64_t count = p.width * p.height;
  if (count == 0) return p;
  if (type < 9) {  // uncompressed
    const uint64_t need = at + count * pixel_bytes;
    if (need > b.size())
      return make_error("texture.truncated", path,
                        "TGA of " + dims(p.width, p.height) + " needs " + std::to_string(need) +
                            " bytes, the file has " + std::to_string(b.size()));
    return p;
  }
  // Run-length packets (TGA 2.0 spec): header byte, then one pixel (run) or
  // n pixels (raw); walk them to see the data covers width*height pixels.
  uint64_t pixels = 0;
  while (pixels < count) {
    if (at >= b.size()) break;
    const unsigned h = b[at++];
    const uint64_t n = (h & 0x7Fu) + 1u;
    at += (h & 0x80u) ? pixel_bytes : n * pixel_bytes;
    pixels += n;
  }
  if (pixels < count || at > b.size())
    return make_error("texture.truncated", path,
                      "run-length TGA of " + dims(p.width, p.height) + " ends after " +
                          std::to_string(std::min(pixels, count)) + " of its " + std::to_string(count) + " pixels");
  return p;
}

// Walks the RGBE pixel data the way stb_image decodes it and checks it is
// all there and well formed. Necessary, not cosmetic: stb_image 2.27 loops
// forever on a run length of 0, which is what it reads past the end of a
// cut file (CVE-2021-42715).
std::optional<Error> check_hdr_pixels(Bytes b, size_t at, const Probe& p, const std::filesystem::path& path) {
  const uint64_t w = p.width, h = p.height;
  auto truncated = [&](uint64_t row) {
    return make_error(
        "texture.truncated", path,
        "Radiance HDR of " + dims(w, h) + " ends in scanline " + std::to_string(row) + " of " + std::to_string(h));
  };
  auto flat_from = [&](uint64_t pos) -> std::optional<Error> {  // uncompressed RGBE, the whole image
    if (pos + w * h * 4 > b.size()) return truncated((b.size() - std::min<uint64_t>(pos, b.size())) / 4 / w);
    return std::nullopt;
  };
  if (w < 8 || w >= 32768) return flat_from(at);  // too narrow or wide for RLE scanlines
  uint64_t pos = at;
  for (uint64_t row = 0; row < h; ++row) {
    if (pos + 4 > b.size()) return truncated(row);
    if (b[pos] != 2 || b[pos + 1] != 2 || (b[pos + 2] & 0x80)) return flat_from(pos);  // not RLE: flat pixels
    if ((uint64_t{b[pos + 2]} << 8 | b[pos + 3]) != w)
      return make_error("texture.corrupt", path,
                        "Radiance HDR scanline " + std::to_string(row) + " has the wrong length");
    pos += 4;
    for (int channel = 0; channel < 4; ++channel) {
      // Each channel of the scanline: runs (count > 128: one value repeated
      // count - 128 times) and dumps (count literal values).
      for (uint64_t i = 0; i < w;) {
        if (pos >= b.size()) return truncated(row);
        uint64_t count = b[pos++];
        const bool run = count > 128;
        if (run) count -= 128;
        if (count == 0 || count > w - i)
          return make_error("texture.corrupt", path,
                            "Radiance HDR scanline " + std::to_string(row) + " has a bad run length");
        pos += run ? 1 : count;
        if (pos > b.size()) return truncated(row);
        i += count;
      }
    }
  }
  return std::nullopt;
}

// A Radiance header line [at, end) as stb_image 2.27 reads it
// (stbi__hdr_gettoken): at most 1023 bytes, and C-string compared, so a NUL
// ends it. Read otherwise, "#?RADIANCE\n\0x\n-Y 5 +X 900000\n..." had
// no blank line here but one for stb_image, which decoded a size the probe
// never saw (found by fuzz/fuzz_image as a timeout).
std::string hdr_line(Bytes b, size_t at, size_t end) {
  std::string line(reinterpret_cast<const char*>(b.data() + at), std::min<size_t>(end - at, 1023));
  return line.substr(0, line.find('\0'));
}

Result<Probe> probe_hdr(Bytes b, const std::filesystem::path& path) {
  // Radiance RGBE (Ward, Graphics Gems II): text header lines, an empty
  // line, then the resolution string "-Y <height> +X <width>".
  size_t at = 0;
  bool blank = false;
  while (at < b.size() && at < 65536) {
    size_t end = at;
    while (end < b.size() && b[end] != '\n') ++end;
    if (end >= b.size()) break;
    const std::string line = hdr_line(b, at, end);
    at = end + 1;
    if (!blank) {
      if (line.empty())
        blank = true;
      else if (line.rfind("FORMAT=", 0) == 0 && line != "FORMAT=32-bit_rle_rgbe")
        return make_error("texture.unsupported_format", path, "Radiance HDR with " + line + " (only 32-bit_rle_rgbe)");
      continue;
    }
    long long h = -1, w = -1;
    char ys = 0, xs = 0;
    if (std::sscanf(line.c_str(), "%cY %lld %cX %lld", &ys, &h, &xs, &w) != 4 || ys != '-' || xs != '+')
      return make_error("texture.corrupt", path, "Radiance HDR resolution line '" + line + "' is not '-Y <h> +X <w>'");
    if (w < 0 || h < 0) return make_error("texture.corrupt", path, "Radiance HDR has a negative size");
    const Probe p{static_cast<uint64_t>(w), static_cast<uint64_t>(h)};
    if (w == 0 || h == 0 || w > kMaxImageSize || h > kMaxImageSize) return p;  // reported by the caller
    if (auto e = check_hdr_pixels(b, at, p, path)) return *e;
    return p;
  }
  return make_error("texture.truncated", path, "Radiance HDR ends inside its header");
}

}  // namespace

namespace detail {

Error image_error(const char* id, const std::filesystem::path& path, const std::string& reason) {
  return Error{id, "image '" + path.string() + "': " + reason};
}

std::optional<Error> check_extent(ImageExtent e, ImageFormat format, const std::filesystem::path& path) {
  const std::string kind = to_string(format);
  if (e.width == 0 || e.height == 0)
    return image_error("texture.zero_size", path, kind + " header claims a size of " + dims(e.width, e.height));
  if (e.width > kMaxImageSize || e.height > kMaxImageSize)
    return image_error("texture.too_large", path,
                       kind + " header claims " + dims(e.width, e.height) + ", over the limit of " +
                           std::to_string(kMaxImageSize) + " per side");
  return std::nullopt;
}

std::optional<ImageExtent> claimed_extent(std::span<const unsigned char> b, ImageFormat format) {
  switch (format) {
    case ImageFormat::png:  // signature, then IHDR: length 13, "IHDR", width, height (big-endian)
      if (b.size() < 24 || be32(b, 8) != 13 || std::memcmp(b.data() + 12, "IHDR", 4) != 0) return std::nullopt;
      return ImageExtent{be32(b, 16), be32(b, 20)};
    case ImageFormat::bmp: {  // as probe_bmp: OS/2 core 16-bit sizes, else signed 32-bit
      if (b.size() < 26) return std::nullopt;
      if (le32(b, 14) == 12) return ImageExtent{le16(b, 18), le16(b, 20)};
      const auto w = static_cast<int32_t>(le32(b, 18)), h = static_cast<int32_t>(le32(b, 22));
      if (w < 0) return std::nullopt;
      return ImageExtent{static_cast<uint64_t>(w), h < 0 ? uint64_t(-int64_t{h}) : uint64_t(h)};
    }
    case ImageFormat::tga:
      if (b.size() < 18) return std::nullopt;
      return ImageExtent{le16(b, 12), le16(b, 14)};
    case ImageFormat::hdr: {  // header lines, a blank line, "-Y <h> +X <w>"
      size_t at = 0;
      bool blank = false;
      while (at < b.size()) {
        const auto* nl = static_cast<const unsigned char*>(std::memchr(b.data() + at, '\n', b.size() - at));
        if (!nl) return std::nullopt;
        const size_t end = static_cast<size_t>(nl - b.data());
        const std::string line = hdr_line(b, at, end);
        at = end + 1;
        if (!blank) {
          blank = line.empty();
          continue;
        }
        long long h = -1, w = -1;
        char ys = 0, xs = 0;
        if (std::sscanf(line.c_str(), "%cY %lld %cX %lld", &ys, &h, &xs, &w) != 4 || ys != '-' || xs != '+' || w < 0 ||
            h < 0)
          return std::nullopt;
        return ImageExtent{static_cast<uint64_t>(w), static_cast<uint64_t>(h)};
      }
      return std::nullopt;
    }
    case ImageFormat::jpeg: {  // segments up to the frame header (SOFn: height, then width)
      size_t at = 2;
      while (at + 4 <= b.size()) {
        if (b[at] != 0xFF) return std::nullopt;
        while (at < b.size() && b[at] == 0xFF) ++at;
        if (at + 3 > b.size()) return std::nullopt;
        const unsigned marker = b[at++];
        if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;
        if (marker == 0xD9 || marker == 0xDA) return std::nullopt;
        const size_t length = be16(b, at);
        const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (sof) {
          if (length < 8 || at + 7 > b.size()) return std::nullopt;
          return ImageExtent{be16(b, at + 5), be16(b, at + 3)};
        }
        if (length < 2) return std::nullopt;
        at += length;
      }
      return std::nullopt;
    }
    case ImageFormat::unknown:
      break;
  }
  return std::nullopt;
}

}  // namespace detail

const char* to_string(ImageFormat format) {
  switch (format) {
    case ImageFormat::bmp:
      return "BMP";
    case ImageFormat::png:
      return "PNG";
    case ImageFormat::jpeg:
      return "JPEG";
    case ImageFormat::tga:
      return "TGA";
    case ImageFormat::hdr:
      return "HDR";
    case ImageFormat::unknown:
      break;
  }
  return "unknown";
}

ImageFormat detect_image_format(std::span<const unsigned char> b) {
  if (starts_with(b, "\x89PNG\r\n\x1a\n", 8)) return ImageFormat::png;
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return ImageFormat::jpeg;
  if (starts_with(b, "#?RADIANCE", 10) || starts_with(b, "#?RGBE", 6)) return ImageFormat::hdr;
  if (starts_with(b, "BM", 2) && b.size() >= 18) {
    // "BM" alone is weak: require a known DIB header size (12, 40, 52, 56, 64, 108, 124).
    const uint32_t dib = le32(b, 14);
    if (dib == 12 || dib == 40 || dib == 52 || dib == 56 || dib == 64 || dib == 108 || dib == 124)
      return ImageFormat::bmp;
  }
  if (plausible_tga(b)) return ImageFormat::tga;
  return ImageFormat::unknown;
}

ImageFormat format_from_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".bmp" || ext == ".dib") return ImageFormat::bmp;
  if (ext == ".png") return ImageFormat::png;
  if (ext == ".jpg" || ext == ".jpeg" || ext == ".jpe" || ext == ".jfif") return ImageFormat::jpeg;
  if (ext == ".tga" || ext == ".targa") return ImageFormat::tga;
  if (ext == ".hdr" || ext == ".rgbe" || ext == ".pic") return ImageFormat::hdr;
  return ImageFormat::unknown;
}

Result<Image> decode_image(std::span<const unsigned char> bytes, const std::filesystem::path& path) {
  const uint64_t size = bytes.size();
  if (size == 0) return make_error("texture.zero_size", path, "file is empty (0 bytes)");
  if (size > static_cast<uint64_t>(INT_MAX))
    return make_error("texture.too_large", path, "file of " + std::to_string(size) + " bytes is over the 2 GiB limit");

  // Identify the format by content; the extension only words the error.
  const ImageFormat format = detect_image_format(bytes);
  const ImageFormat named = format_from_extension(path);
  if (format == ImageFormat::unknown) {
    if (const char* what = signature_prefix(bytes, named))
      return make_error("texture.truncated", path,
                        "file of " + std::to_string(size) + " bytes ends inside the " + what + " header");
    if (const char* what = unsupported_signature(bytes))
      return make_error("texture.unsupported_format", path, std::string("is ") + what + "; " + kSupported);
    if (looks_like_text(bytes))
      return make_error("texture.unsupported_format", path, std::string("is a text file, not an image; ") + kSupported);
    if (named != ImageFormat::unknown)
      return make_error("texture.corrupt", path,
                        std::string("named as ") + to_string(named) +
                            " but its content is no known image (first bytes " + hex_prefix(bytes) + ")");
    return make_error("texture.unsupported_format", path,
                      "unknown binary content (first bytes " + hex_prefix(bytes) + "); " + kSupported);
  }

  // Probe the header: size claims and truncation, before decoding.
  Result<Probe> probe = [&]() -> Result<Probe> {
    switch (format) {
      case ImageFormat::png:
        return probe_png(bytes, path);
      case ImageFormat::jpeg:
        return probe_jpeg(bytes, path);
      case ImageFormat::bmp:
        return probe_bmp(bytes, path);
      case ImageFormat::tga:
        return probe_tga(bytes, path);
      case ImageFormat::hdr:
        return probe_hdr(bytes, path);
      case ImageFormat::unknown:
        break;
    }
    return make_error("texture.corrupt", path, "unknown format");
  }();
  if (!probe) return probe.error();
  const std::string kind = to_string(format);
  if (auto bad = detail::check_extent(*probe, format, path)) return *bad;

  // stb_image's own reading of the header must agree with the probe before
  // it decodes: where the two parsers differ, it would decode (and allocate
  // for) a size nothing has checked.
  {
    int info_w = 0, info_h = 0, info_channels = 0;
    if (!detail::stb_info_from_memory(bytes.data(), static_cast<int>(bytes.size()), &info_w, &info_h, &info_channels))
      return make_error("texture.corrupt", path, kind + " does not decode: " + detail::stb_failure_reason());
    if (uint64_t(info_w) != probe->width || uint64_t(info_h) != probe->height)
      return make_error("texture.corrupt", path,
                        kind + " header reads as " + dims(probe->width, probe->height) + " to marea's probe but " +
                            dims(info_w, info_h) + " to the decoder");
  }

  // Decode to RGBA (stb_image: float for Radiance, 8-bit for the rest; 16-bit PNGs are reduced to 8).
  Image image;
  image.format = format;
  int w = 0, h = 0, channels = 0;
  const int length = static_cast<int>(bytes.size());
  if (format == ImageFormat::hdr) {
    float* pixels = detail::stb_loadf_from_memory(bytes.data(), length, &w, &h, &channels, 4);
    if (!pixels) return make_error("texture.corrupt", path, kind + " does not decode: " + detail::stb_failure_reason());
    image.is_float = true;
    image.rgba32f.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    detail::stb_image_free(pixels);
  } else {
    unsigned char* pixels = detail::stb_load_from_memory(bytes.data(), length, &w, &h, &channels, 4);
    if (!pixels) return make_error("texture.corrupt", path, kind + " does not decode: " + detail::stb_failure_reason());
    image.rgba8.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    detail::stb_image_free(pixels);
  }
  if (uint64_t(w) != probe->width || uint64_t(h) != probe->height)
    return make_error("texture.corrupt", path,
                      kind + " header says " + dims(probe->width, probe->height) + " but decodes to " + dims(w, h));
  image.width = w;
  image.height = h;
  return image;
}

}  // namespace marea
