// The ocean's LOD grid: shared lattice, ring index ranges, per-camera
// layout and the CPU twin of the vertex shader's morph (see
// marea/ocean_mesh.hpp for the scheme and why it has no cracks).
#include "marea/ocean_mesh.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

namespace marea {
namespace {

Error bad(const std::string& field, double value, const std::string& range) {
  std::ostringstream s;
  s << "OceanMeshDesc::" << field << " = " << value << ": valid range " << range;
  return Error{"ocean_mesh.bad_parameter", s.str()};
}

double saturate(double x) { return std::clamp(x, 0.0, 1.0); }

// Morph distances of a level of cell c (header: "Morph").
void morph_range(const OceanMeshDesc& d, double cell, double& start, double& end) {
  const double m = d.ring_half_cells;
  end = (2.0 * m - 2.5) * cell;
  start = std::max(d.morph_start * end, (m + 1.5) * cell);
}

// Appends the two triangles of lattice cell (i, j), split along the
// (i, j) -> (i + 1, j + 1) diagonal, counter-clockwise seen from +y (x = i, z = j).
void add_cell(std::vector<uint32_t>& out, uint32_t side, uint32_t i, uint32_t j) {
  const uint32_t a = j * side + i, b = a + 1, c = a + side, e = c + 1;
  // (e - a) x (b - a) and (c - a) x (e - a) both point along +y.
  out.insert(out.end(), {a, e, b, a, c, e});
}

}  // namespace

Result<void> validate(const OceanMeshDesc& d) {
  if (d.ring_half_cells < 8 || d.ring_half_cells > 128 || d.ring_half_cells % 2 != 0)
    return bad("ring_half_cells", d.ring_half_cells, "even integers 8..128");
  if (d.levels < 2 || d.levels > 24) return bad("levels", d.levels, "2..24");
  if (!(d.base_cell_m > 0) || !(d.base_cell_m <= 100) || !std::isfinite(d.base_cell_m))
    return bad("base_cell_m", d.base_cell_m, "(0, 100] m");
  if (!(d.morph_start >= 0.3 && d.morph_start <= 0.95)) return bad("morph_start", d.morph_start, "[0.3, 0.95]");
  if (!(d.skirt_scale >= 2) || !std::isfinite(d.skirt_scale)) return bad("skirt_scale", d.skirt_scale, ">= 2, finite");
  return {};
}

OceanMeshGeometry build_ocean_mesh(const OceanMeshDesc& d) {
  assert(validate(d).ok());
  const auto m = static_cast<uint32_t>(d.ring_half_cells);
  const uint32_t cells = 4 * m, side = cells + 1;
  OceanMeshGeometry g;
  g.ring_half_cells = d.ring_half_cells;
  // Lattice vertices (i, j, 0), row-major in j.
  g.lattice_vertices = side * side;
  g.vertices.reserve(3u * (g.lattice_vertices + 4 * cells));
  for (uint32_t j = 0; j < side; ++j)
    for (uint32_t i = 0; i < side; ++i) g.vertices.insert(g.vertices.end(), {float(i), float(j), 0.0f});

  // The full square.
  g.full.first = 0;
  for (uint32_t j = 0; j < cells; ++j)
    for (uint32_t i = 0; i < cells; ++i) add_cell(g.indices, side, i, j);
  g.full.count = static_cast<uint32_t>(g.indices.size());
  g.full_vertices = g.lattice_vertices;

  // Rings: the square minus the 2M x 2M hole at (M + dx, M + dz).
  for (uint32_t p = 0; p < 4; ++p) {
    const uint32_t hx = m + (p & 1u), hz = m + (p >> 1);
    g.ring[p].first = static_cast<uint32_t>(g.indices.size());
    for (uint32_t j = 0; j < cells; ++j)
      for (uint32_t i = 0; i < cells; ++i) {
        const bool hole = i >= hx && i < hx + 2 * m && j >= hz && j < hz + 2 * m;
        if (!hole) add_cell(g.indices, side, i, j);
      }
    g.ring[p].count = static_cast<uint32_t>(g.indices.size()) - g.ring[p].first;
  }
  // Vertices strictly inside the hole are not referenced: (2M - 1)^2 of them.
  g.ring_vertices = g.lattice_vertices - (2 * m - 1) * (2 * m - 1);

  // Skirt: walk the lattice border counter-clockwise; each border vertex
  // gets a far twin (same (i, j), far = 1) and each border segment a quad.
  std::vector<uint32_t> border;
  for (uint32_t i = 0; i < cells; ++i) border.push_back(i);                 // j = 0, i up
  for (uint32_t j = 0; j < cells; ++j) border.push_back(j * side + cells);  // i = 4M, j up
  for (uint32_t i = cells; i > 0; --i) border.push_back(cells * side + i);  // j = 4M, i down
  for (uint32_t j = cells; j > 0; --j) border.push_back(j * side);          // i = 0, j down
  const uint32_t far0 = g.lattice_vertices;
  for (uint32_t b : border) {
    const uint32_t i = b % side, j = b / side;
    g.vertices.insert(g.vertices.end(), {float(i), float(j), 1.0f});
  }
  g.skirt.first = static_cast<uint32_t>(g.indices.size());
  const auto nb = static_cast<uint32_t>(border.size());
  for (uint32_t k = 0; k < nb; ++k) {
    const uint32_t a = border[k], b = border[(k + 1) % nb];
    const uint32_t fa = far0 + k, fb = far0 + (k + 1) % nb;
    // Outward quads (a, b, fb), (a, fb, fa): normals toward +y, as the cells.
    g.indices.insert(g.indices.end(), {a, b, fb, a, fb, fa});
  }
  g.skirt.count = static_cast<uint32_t>(g.indices.size()) - g.skirt.first;
  g.skirt_vertices = 2 * nb;
  return g;
}

OceanMeshLayout ocean_mesh_layout(const OceanMeshDesc& d, double cx, double cy, double cz) {
  assert(validate(d).ok());
  OceanMeshLayout out;
  const double h = std::isfinite(cy) ? std::abs(cy) : 0.0;
  if (!std::isfinite(cx)) cx = 0;
  if (!std::isfinite(cz)) cz = 0;
  // The finest level: the first one the altitude has not fully morphed.
  int first = 0;
  for (;; ++first) {
    double s = 0, e = 0;
    morph_range(d, d.base_cell_m * std::ldexp(1.0, first), s, e);
    if (h < e || first > 60) break;
  }
  for (int k = 0; k < d.levels; ++k) {
    OceanMeshLevel lv;
    lv.level = first + k;
    lv.cell_m = d.base_cell_m * std::ldexp(1.0, lv.level);
    const double step = 2.0 * lv.cell_m;
    lv.centre_x_m = std::floor(cx / step) * step;
    lv.centre_z_m = std::floor(cz / step) * step;
    morph_range(d, lv.cell_m, lv.morph_start_m, lv.morph_end_m);
    lv.full = k == 0;
    if (lv.full) {
      lv.altitude_morph = saturate((h - lv.morph_start_m) / (lv.morph_end_m - lv.morph_start_m));
    } else {
      const OceanMeshLevel& inner = out.levels.back();
      const int dx = static_cast<int>(std::lround((inner.centre_x_m - lv.centre_x_m) / lv.cell_m));
      const int dz = static_cast<int>(std::lround((inner.centre_z_m - lv.centre_z_m) / lv.cell_m));
      assert(dx >= 0 && dx <= 1 && dz >= 0 && dz <= 1);
      lv.parity = dx + 2 * dz;
    }
    out.levels.push_back(lv);
  }
  const auto m = static_cast<uint64_t>(d.ring_half_cells);
  const uint64_t lattice = (4 * m + 1) * (4 * m + 1);
  const uint64_t ring = lattice - (2 * m - 1) * (2 * m - 1);
  out.vertices = lattice + ring * static_cast<uint64_t>(d.levels - 1) + 2 * 16 * m;
  out.triangles = 2 * 16 * m * m + 2 * 12 * m * m * static_cast<uint64_t>(d.levels - 1) + 2 * 16 * m;
  out.outer_half_extent_m = 2.0 * d.ring_half_cells * out.levels.back().cell_m;
  out.skirt_half_extent_m = out.outer_half_extent_m * d.skirt_scale;
  return out;
}

MorphedVertex morph_vertex(const OceanMeshDesc& d, const OceanMeshLevel& lv, double i, double j, double cam_x,
                           double cam_z) {
  const double m2 = 2.0 * d.ring_half_cells;
  // Rest position before the morph, and its Chebyshev distance to the camera.
  const double x = lv.centre_x_m + (i - m2) * lv.cell_m;
  const double z = lv.centre_z_m + (j - m2) * lv.cell_m;
  const double dist = std::max(std::abs(x - cam_x), std::abs(z - cam_z));
  double m = saturate((dist - lv.morph_start_m) / (lv.morph_end_m - lv.morph_start_m));
  m = std::max(m, lv.altitude_morph);
  // Odd coordinates slide toward the even neighbour below (fract(i/2) = 0.5).
  const double fi = i * 0.5 - std::floor(i * 0.5), fj = j * 0.5 - std::floor(j * 0.5);
  MorphedVertex v;
  v.morph = m;
  v.x_m = lv.centre_x_m + (i - 2.0 * fi * m - m2) * lv.cell_m;
  v.z_m = lv.centre_z_m + (j - 2.0 * fj * m - m2) * lv.cell_m;
  v.cell_m = lv.cell_m * (1.0 + m);
  return v;
}

}  // namespace marea
