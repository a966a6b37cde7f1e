// marea/ocean_mesh.hpp -- the camera-centred level-of-detail grid of the
// ocean surface, GL-free: nested square rings (geometry clipmaps, Losasso &
// Hoppe 2004) whose cells double from ring to ring, snapped to the camera in
// steps of twice their cell size, with distance-based geomorphing between
// levels (as in Strugar's CDLOD, 2010), reaching the horizon through a far
// skirt. The GL side (marea/gl/ocean_mesh.hpp) uploads this geometry once
// and the vertex shader shaders/ocean/ocean.vert mirrors morph_vertex().
//
// What it does NOT do: no displacement, no GL, no culling (the rings are a
// few draw calls; the GPU clips what is off screen).
//
// Layout. Every level uses one shared lattice of (4M + 1)^2 vertices with
// integer coordinates (i, j), 0..4M, M = ring_half_cells:
//   world rest position = centre_l + ((i, j) - 2M) * cell_l,
//   cell_l = base_cell * 2^l, centre_l = floor(camera / (2 cell_l)) * 2 cell_l.
// The finest level drawn is the whole square; each coarser level draws the
// square minus a 2M x 2M-cell hole that is exactly the next finer level's
// square. Because centres snap to 2 cell_l, the hole sits at lattice offset
// M + delta, delta in {0, 1} per axis: four index ranges (one per parity)
// cover every case, so the geometry is uploaded once and never rebuilt.
// Cells are split along the (i, j) -> (i + 1, j + 1) diagonal everywhere.
//
// Morph (no popping, no cracks). With d the Chebyshev (max-norm)
// horizontal distance from the camera to the vertex's rest position,
//   m = saturate((d - morph_start_l) / (morph_end_l - morph_start_l)),
//   morph_end_l = (2M - 2.5) cell_l  (< the nearest the outer edge can be),
//   morph_start_l = max(morph_start * morph_end_l, (M + 1.5) cell_l)
//                                    (> the farthest the inner edge can be),
// odd lattice coordinates slide toward the even neighbour below:
//   (i, j) -> (i, j) - 2 m fract((i, j) / 2).
// At m = 1 the level's triangles are exactly the next level's (the fine
// diagonal cells map onto the coarse cells, the others collapse), so its
// outer edge coincides with the coarser ring's inner edge, where that ring
// has m = 0: no T-junctions. The finest level also morphs with altitude h,
// m >= saturate((h - morph_start_f) / (morph_end_f - morph_start_f)), and is
// dropped (the next level becomes the finest) once h >= morph_end_f, where
// it has become the coarser level everywhere: the vertex and triangle
// counts are the same at any altitude and any position.
//
// Usage:
//   marea::OceanMeshDesc desc;                                   // defaults below
//   marea::OceanMeshGeometry g = marea::build_ocean_mesh(desc);   // upload once
//   marea::OceanMeshLayout lay = marea::ocean_mesh_layout(desc, cam_x, cam_y, cam_z);
//   for (auto& level : lay.levels) draw(g.range(level), level);   // + g.skirt
//
// Thread safety: pure functions of their arguments.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "marea/result.hpp"

namespace marea {

struct OceanMeshDesc {
  int ring_half_cells = 32;    // M: each level is 4M x 4M cells; even, 8..128
  int levels = 11;             // levels drawn each frame, 2..24
  double base_cell_m = 0.25;   // cell of level 0, (0, 100] m; coarser levels double it
  double morph_start = 0.7;    // start of the morph as a fraction of its end, [0.3, 0.95]
  double skirt_scale = 200.0;  // the far skirt's outer edge, in outer half-extents, >= 2
};

// Ok, or "ocean_mesh.bad_parameter" naming the field, the value and the range.
Result<void> validate(const OceanMeshDesc& desc);

// The shared geometry. Vertex k is (vertices[3k], vertices[3k+1],
// vertices[3k+2]) = (i, j, far): lattice coordinates and 1 for the skirt's
// far ring (whose rest position is centre + ((i, j) - 2M) cell skirt_scale).
struct OceanMeshGeometry {
  struct Range {
    uint32_t first = 0;  // first index
    uint32_t count = 0;  // indices (3 per triangle)
  };
  int ring_half_cells = 0;
  std::vector<float> vertices;
  std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from +y
  Range full;                     // the whole square (finest level)
  std::array<Range, 4> ring;      // square minus hole at offset (M + dx, M + dz), index dx + 2 dz
  Range skirt;                    // from the outer edge of the lattice to the far ring
  uint32_t lattice_vertices = 0;  // (4M + 1)^2, the first vertices
  // Distinct vertices each range references (the count a GPU transforms).
  uint32_t full_vertices = 0, ring_vertices = 0, skirt_vertices = 0;
};
// Requires validate(desc).
OceanMeshGeometry build_ocean_mesh(const OceanMeshDesc& desc);

struct OceanMeshLevel {
  int level = 0;  // l: cell = base_cell 2^l
  double cell_m = 0;
  double centre_x_m = 0, centre_z_m = 0;  // snapped to 2 cell
  bool full = false;                      // the finest level drawn (no hole)
  int parity = 0;                         // ring index (dx + 2 dz) when !full
  double morph_start_m = 0, morph_end_m = 0;
  double altitude_morph = 0;  // the finest level's floor on m (0 for the others)
};

struct OceanMeshLayout {
  std::vector<OceanMeshLevel> levels;  // finest first
  double outer_half_extent_m = 0;      // Chebyshev half-size of the outermost ring
  double skirt_half_extent_m = 0;      // of the far skirt
  uint64_t vertices = 0;               // distinct vertices drawn (levels + skirt)
  uint64_t triangles = 0;
};
// The levels to draw for a camera at (x, y, z) (y = height above the mean
// sea level, its absolute value is used). Requires validate(desc).
OceanMeshLayout ocean_mesh_layout(const OceanMeshDesc& desc, double camera_x_m, double camera_y_m, double camera_z_m);

// The vertex shader's rest-position logic on the CPU (tests, docs): lattice
// coordinates (i, j) of a level, morphed for the camera at (x, z).
struct MorphedVertex {
  double x_m = 0, z_m = 0;  // rest position after the morph
  double morph = 0;         // m in [0, 1]
  double cell_m = 0;        // effective local cell, cell (1 + m): continuous across levels
};
MorphedVertex morph_vertex(const OceanMeshDesc& desc, const OceanMeshLevel& level, double i, double j,
                           double camera_x_m, double camera_z_m);

}  // namespace marea
