// marea/body_shapes.hpp -- closed triangle meshes of floating bodies and
// their mass properties: box, sphere, cylinder, capsule, a procedural boat
// hull, or any closed mesh (an OBJ's triangles), in the body's own frame
// (x right, y up, z back; the boat's bow toward -z).
//
// What it does NOT do: no forces (marea/bodies.hpp), no file reading of
// its own beyond load_obj_mesh, no convex decomposition, no repair of open
// or self-intersecting meshes (validate_mesh reports them).
//
// Mass properties of a closed mesh by the divergence theorem: the mesh is a
// sum of signed tetrahedra (origin, a, b, c), volume det[a b c] / 6, each
// with the second moment (V/20)(a a^T + b b^T + c c^T + s s^T), s = a + b + c
// (Tonon 2004, "Explicit exact formulas for the 3-D tetrahedron inertia
// tensor in terms of its vertex coordinates", J. Math. Stat. 1(1); the same
// result as Mirtich 1996 / Eberly 2002 for polyhedra).
//
// Usage:
//   auto hull = marea::make_body_mesh({.shape = marea::BodyShape::box, .size_m = {2, 1, 2}});
//   marea::MassProperties mp = marea::mass_properties(*hull, 500.0);   // kg/m^3
//
// Errors: Result<> with "body.bad_shape" (a size out of range, an open or
// degenerate mesh) naming the field and the reason. Thread safety: pure
// functions, any thread.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "marea/log.hpp"
#include "marea/result.hpp"

namespace marea {

using Vec3d = std::array<double, 3>;
using Mat3d = std::array<std::array<double, 3>, 3>;  // row-major: m[row][col]

// A closed surface, triangles counter-clockwise seen from outside (their
// normals, (b - a) x (c - a), point out of the body).
struct TriangleMesh {
  std::vector<Vec3d> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
};

enum class BodyShape { box, sphere, cylinder, capsule, boat, mesh };
// "box", "sphere", "cylinder", "capsule", "boat", "mesh".
const char* to_string(BodyShape shape);

// A shape's size (each used only by its shape; all in metres):
//   box       size_m = full extents (x, y, z)
//   sphere    radius_m
//   cylinder  radius_m, height_m (axis y)
//   capsule   radius_m, height_m of the straight part (axis y)
//   boat      length_m (beam 0.38 L, depth 0.2 L; a round-bilge planing
//             hull with a pointed bow toward -z, a transom at +z)
struct BodyShapeDesc {
  BodyShape shape = BodyShape::box;
  Vec3d size_m = {1.0, 1.0, 1.0};
  double radius_m = 0.5;
  double height_m = 1.0;
  double length_m = 6.0;
  int detail = 2;  // tessellation: sphere subdivisions, segments = 8 * 2^detail around; [0, 5]
};

// The mesh of an analytic shape, centred on its own centroid's
// neighbourhood (box, sphere, cylinder, capsule: centred on the origin;
// boat: keel at y = 0, centred in x and z). @errors "body.bad_shape".
Result<TriangleMesh> make_body_mesh(const BodyShapeDesc& desc, const Logger& log = {});

// Checks a mesh is usable: at least 4 triangles, finite vertices, indices
// in range, every edge shared by exactly two triangles with opposite
// directions (closed and consistently oriented), positive volume.
// @errors "body.bad_shape" with the first problem found.
Result<void> validate_mesh(const TriangleMesh& mesh, const std::string& name, const Logger& log = {});

// Reads the vertices ("v x y z") and faces ("f a b c ...", polygons fanned
// into triangles, "a/b/c" index forms and negative indices accepted) of a
// Wavefront OBJ file. @errors "body.bad_file" (missing, unreadable, a bad
// line: named with its line number), then validate_mesh's.
Result<TriangleMesh> load_obj_mesh(const std::string& path, const Logger& log = {});

struct MassProperties {
  double volume_m3 = 0;
  double mass_kg = 0;
  Vec3d centroid_m = {0, 0, 0};  // centre of mass (uniform density), body frame
  Mat3d inertia_kgm2 = {};       // about the centre of mass, body axes
};

// Uniform density (kg/m^3) over the closed mesh's volume.
MassProperties mass_properties(const TriangleMesh& mesh, double density_kgm3);

}  // namespace marea
