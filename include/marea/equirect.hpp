// marea/equirect.hpp -- cube-face and panorama geometry, and an
// equirectangular panorama resampled into six cube faces on the CPU:
// GL-free, deterministic (one thread, double precision, fixed rounding).
// marea/gl/texture.hpp uploads the faces (Texture::load_equirect_cubemap).
//
// What it does NOT do: no GL, no filtering beyond bilinear (no mipmaps, no
// prefiltered irradiance), no other projections (cross layouts, octahedral).
//
// Conventions:
//   * Cube faces in GL order +X, -X, +Y, -Y, +Z, -Z (kCubeFaceNames), face
//     images top row first, as the GL cube map convention (GL 4.5 spec,
//     table 8.19) and every "px nx py ny pz nz" face set expect.
//   * Panorama: u right, v down, both in [0,1]; the centre (u = 0.5) looks
//     along -Z, u = 0.75 along +X, v = 0 is +Y. Sampling the cubemap made
//     from it with a world direction d returns the panorama's colour in d.
//
// Usage:
//   marea::Result<marea::Image> pano = marea::load_image("sky.hdr");
//   std::array<marea::Image, 6> faces = marea::equirect_to_cube_faces(*pano, 512);
//
// Errors: programmer errors (an empty panorama, face_size out of range, a
// face index outside 0..5, a zero direction) assert.
// Thread safety: pure functions.
#pragma once

#include <array>

#include "marea/image.hpp"

namespace marea {

// Cube faces in GL order: +X, -X, +Y, -Y, +Z, -Z (file names px nx py ny pz nz).
inline constexpr std::array<const char*, 6> kCubeFaceNames = {"px", "nx", "py", "ny", "pz", "nz"};
// Human names for messages: "+X", "-X", ...
inline constexpr std::array<const char*, 6> kCubeFaceAxes = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

struct Direction {
  double x = 0, y = 0, z = 0;
};
// Unit direction through face coordinates (s, t) in [0,1]^2 of cube face
// `face` (0..5, kCubeFaceNames order), t = 0 at the face image's first
// (top) row, per the GL cube map convention (GL 4.5 spec, table 8.19).
Direction cube_face_direction(int face, double s, double t);
// The inverse: which face a direction selects (largest |component|, ties
// resolved in +X.. order) and its (s, t). `d` need not be normalised, must be nonzero.
struct CubeFaceCoord {
  int face = 0;
  double s = 0, t = 0;
};
CubeFaceCoord cube_face_coord(const Direction& d);
// Equirectangular coordinates (u right, v down, both in [0,1]) of a direction
// and back: u = 0.5 looks along -Z, u = 0.75 along +X, v = 0 is +Y.
void direction_to_equirect(const Direction& d, double& u, double& v);
Direction equirect_to_direction(double u, double v);
// Resamples a panorama (any size; 2:1 expected) into six face_size^2 faces,
// kCubeFaceNames order, bilinear with horizontal wrap. Keeps is_float.
// Precondition (asserted): panorama non-empty, 1 <= face_size <= kMaxImageSize.
std::array<Image, 6> equirect_to_cube_faces(const Image& panorama, int face_size);

}  // namespace marea
