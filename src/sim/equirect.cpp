// Equirectangular panorama -> six cube faces on the CPU, GL-free and
// deterministic (one thread, double precision, fixed rounding).
//
// The cube face convention is GL's (OpenGL 4.5 core spec, section 8.13,
// table 8.19): for a direction r the face is the major axis, and
//   face  sc   tc   ma         s = (sc/|ma| + 1)/2,  t = (tc/|ma| + 1)/2
//   +X   -rz  -ry   rx         t = 0 is the face image's first row, which
//   -X   +rz  -ry   rx         is the row glTextureSubImage3D reads first:
//   +Y   +rx  +rz   ry         face images are stored top row first.
//   -Y   +rx  -rz   ry
//   +Z   +rx  -ry   rz
//   -Z   -rx  -ry   rz
// The panorama convention (ours, documented in marea/equirect.hpp): longitude
// phi = 2*pi*(u - 0.5) with phi = 0 along -Z and phi = +pi/2 along +X;
// latitude theta = pi*(0.5 - v), +Y up.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "marea/equirect.hpp"

namespace marea {

namespace {

// Table 8.19 as a frame per face: the major axis, and the world axes that
// sc and tc measure (sc = dot(r, s_axis), tc = dot(r, t_axis)).
struct FaceFrame {
  double major[3], s_axis[3], t_axis[3];
};
constexpr FaceFrame kFrames[6] = {
    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},   // +X: sc = -rz, tc = -ry
    {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},   // -X: sc = +rz, tc = -ry
    {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},     // +Y: sc = +rx, tc = +rz
    {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},   // -Y: sc = +rx, tc = -rz
    {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},    // +Z: sc = +rx, tc = -ry
    {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},  // -Z: sc = -rx, tc = -ry
};

double dot(const Direction& d, const double a[3]) { return d.x * a[0] + d.y * a[1] + d.z * a[2]; }

}  // namespace

Direction cube_face_direction(int face, double s, double t) {
  assert(face >= 0 && face < 6 && "cube face index out of 0..5");
  // Invert table 8.19 at |ma| = 1: r = major + sc * s_axis + tc * t_axis.
  const FaceFrame& f = kFrames[face];
  const double sc = 2 * s - 1, tc = 2 * t - 1;
  const Direction d{f.major[0] + sc * f.s_axis[0] + tc * f.t_axis[0], f.major[1] + sc * f.s_axis[1] + tc * f.t_axis[1],
                    f.major[2] + sc * f.s_axis[2] + tc * f.t_axis[2]};
  const double n = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return {d.x / n, d.y / n, d.z / n};
}

CubeFaceCoord cube_face_coord(const Direction& d) {
  const double ax = std::fabs(d.x), ay = std::fabs(d.y), az = std::fabs(d.z);
  assert(ax + ay + az > 0 && "cube_face_coord of a zero direction");
  // Select the major axis (ties go to X, then Y), then project onto that face.
  int face;
  double ma;
  if (ax >= ay && ax >= az) {
    face = d.x >= 0 ? 0 : 1;
    ma = ax;
  } else if (ay >= az) {
    face = d.y >= 0 ? 2 : 3;
    ma = ay;
  } else {
    face = d.z >= 0 ? 4 : 5;
    ma = az;
  }
  const FaceFrame& f = kFrames[face];
  return {face, (dot(d, f.s_axis) / ma + 1) / 2, (dot(d, f.t_axis) / ma + 1) / 2};
}

void direction_to_equirect(const Direction& d, double& u, double& v) {
  const double n = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  const double phi = std::atan2(d.x, -d.z);                        // 0 along -Z, +pi/2 along +X
  const double theta = std::asin(std::clamp(d.y / n, -1.0, 1.0));  // +pi/2 at +Y
  u = phi / (2 * std::numbers::pi) + 0.5;
  v = 0.5 - theta / std::numbers::pi;
}

Direction equirect_to_direction(double u, double v) {
  const double phi = 2 * std::numbers::pi * (u - 0.5), theta = std::numbers::pi * (0.5 - v);
  return {std::sin(phi) * std::cos(theta), std::sin(theta), -std::cos(phi) * std::cos(theta)};
}

namespace {

// Bilinear sample of channel data at panorama coordinates (u, v), texel
// centres at (i + 0.5)/W; u wraps (longitude is periodic), v clamps.
template <class T>
void sample_bilinear(const T* px, int w, int h, double u, double v, double out[4]) {
  const double x = u * w - 0.5, y = v * h - 0.5;
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const double ax = x - fx0, ay = y - fy0;
  auto wrap = [w](long long i) { return static_cast<int>(((i % w) + w) % w); };
  auto clampy = [h](long long j) { return static_cast<int>(std::clamp<long long>(j, 0, h - 1)); };
  const int x0 = wrap(static_cast<long long>(fx0)), x1 = wrap(static_cast<long long>(fx0) + 1);
  const int y0 = clampy(static_cast<long long>(fy0)), y1 = clampy(static_cast<long long>(fy0) + 1);
  const T* p00 = px + (size_t(y0) * size_t(w) + size_t(x0)) * 4;
  const T* p10 = px + (size_t(y0) * size_t(w) + size_t(x1)) * 4;
  const T* p01 = px + (size_t(y1) * size_t(w) + size_t(x0)) * 4;
  const T* p11 = px + (size_t(y1) * size_t(w) + size_t(x1)) * 4;
  for (int c = 0; c < 4; ++c) {
    const double top = double(p00[c]) * (1 - ax) + double(p10[c]) * ax;
    const double bottom = double(p01[c]) * (1 - ax) + double(p11[c]) * ax;
    out[c] = top * (1 - ay) + bottom * ay;
  }
}

}  // namespace

std::array<Image, 6> equirect_to_cube_faces(const Image& panorama, int face_size) {
  assert(panorama.width > 0 && panorama.height > 0 && "equirect_to_cube_faces of an empty panorama");
  assert(face_size >= 1 && face_size <= kMaxImageSize && "equirect_to_cube_faces: face_size out of range");
  const size_t n = static_cast<size_t>(face_size);
  std::array<Image, 6> faces;
  for (int f = 0; f < 6; ++f) {
    Image& face = faces[size_t(f)];
    face.width = face.height = face_size;
    face.is_float = panorama.is_float;
    face.format = panorama.format;
    if (face.is_float)
      face.rgba32f.resize(n * n * 4);
    else
      face.rgba8.resize(n * n * 4);
    for (size_t j = 0; j < n; ++j) {
      for (size_t i = 0; i < n; ++i) {
        // Texel centre -> direction (table 8.19) -> panorama (u, v) -> bilinear sample.
        const Direction d = cube_face_direction(f, (double(i) + 0.5) / double(n), (double(j) + 0.5) / double(n));
        double u, v, c[4];
        direction_to_equirect(d, u, v);
        const size_t at = (j * n + i) * 4;
        if (face.is_float) {
          sample_bilinear(panorama.rgba32f.data(), panorama.width, panorama.height, u, v, c);
          for (int k = 0; k < 4; ++k) face.rgba32f[at + size_t(k)] = static_cast<float>(c[k]);
        } else {
          sample_bilinear(panorama.rgba8.data(), panorama.width, panorama.height, u, v, c);
          for (int k = 0; k < 4; ++k)
            face.rgba8[at + size_t(k)] = static_cast<unsigned char>(std::clamp(std::lround(c[k]), 0L, 255L));
        }
      }
    }
  }
  return faces;
}

}  // namespace marea
