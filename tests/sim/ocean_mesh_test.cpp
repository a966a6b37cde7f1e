// The ocean LOD grid: geometry counts and winding, the rings tile the plane
// without gaps or overlaps, no cracks at ring borders for many cameras (the
// morphed border vertices coincide exactly), continuity of the effective
// cell, the altitude hand-over, and a vertex count that is the same at any
// altitude while the mesh still reaches the horizon.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "marea/ocean_mesh.hpp"

namespace marea {
namespace {

OceanMeshDesc small_desc() {
  OceanMeshDesc d;
  d.ring_half_cells = 8;
  d.levels = 5;
  d.base_cell_m = 0.5;
  return d;
}

using Point = std::pair<double, double>;

TEST(OceanMesh, ValidateNamesTheBadField) {
  EXPECT_TRUE(validate(OceanMeshDesc{}).ok());
  auto check = [](OceanMeshDesc d, const char* field) {
    const Result<void> r = validate(d);
    ASSERT_FALSE(r.ok()) << field;
    EXPECT_EQ(r.error().id, "ocean_mesh.bad_parameter");
    EXPECT_NE(r.error().message.find(field), std::string::npos) << r.error().message;
  };
  OceanMeshDesc d;
  d.ring_half_cells = 7;
  check(d, "ring_half_cells");
  d = {};
  d.ring_half_cells = 256;
  check(d, "ring_half_cells");
  d = {};
  d.levels = 1;
  check(d, "levels");
  d = {};
  d.base_cell_m = std::nan("");
  check(d, "base_cell_m");
  d = {};
  d.base_cell_m = -1;
  check(d, "base_cell_m");
  d = {};
  d.morph_start = 1.0;
  check(d, "morph_start");
  d = {};
  d.skirt_scale = 1.0;
  check(d, "skirt_scale");
}

TEST(OceanMesh, GeometryCountsAndWinding) {
  const OceanMeshDesc d = small_desc();
  const OceanMeshGeometry g = build_ocean_mesh(d);
  const uint32_t m = 8, side = 4 * m + 1;
  EXPECT_EQ(g.lattice_vertices, side * side);
  EXPECT_EQ(g.full.count, 3u * 2 * 16 * m * m);
  for (const auto& r : g.ring) EXPECT_EQ(r.count, 3u * 2 * 12 * m * m);
  EXPECT_EQ(g.skirt.count, 3u * 2 * 16 * m);
  EXPECT_EQ(g.vertices.size(), 3u * (g.lattice_vertices + 16 * m));
  // Every index valid; every lattice triangle has a +y normal and area 1/2.
  for (uint32_t k = 0; k < g.indices.size(); k += 3) {
    const uint32_t a = g.indices[k], b = g.indices[k + 1], c = g.indices[k + 2];
    ASSERT_LT(std::max({a, b, c}), g.vertices.size() / 3);
    if (k >= g.skirt.first) continue;
    auto v = [&](uint32_t idx) { return static_cast<double>(g.vertices[idx]); };
    const double ax = v(3 * a), az = v(3 * a + 1);
    const double bx = v(3 * b) - ax, bz = v(3 * b + 1) - az;
    const double cx = v(3 * c) - ax, cz = v(3 * c + 1) - az;
    // y component of (b - a) x (c - a) = bz cx - bx cz.
    EXPECT_DOUBLE_EQ(bz * cx - bx * cz, 1.0) << "triangle " << k / 3;
  }
  // Distinct referenced vertices match the advertised counts.
  auto distinct = [&](const OceanMeshGeometry::Range& r) {
    std::set<uint32_t> s(g.indices.begin() + r.first, g.indices.begin() + r.first + r.count);
    return static_cast<uint32_t>(s.size());
  };
  EXPECT_EQ(distinct(g.full), g.full_vertices);
  for (const auto& r : g.ring) EXPECT_EQ(distinct(r), g.ring_vertices);
  EXPECT_EQ(distinct(g.skirt), g.skirt_vertices);
}

// Cells of a level in world coordinates (unmorphed), as their lower corners.
std::set<Point> level_cells(const OceanMeshDesc& d, const OceanMeshGeometry& g, const OceanMeshLevel& lv) {
  const auto& r = lv.full ? g.full : g.ring[static_cast<size_t>(lv.parity)];
  std::set<Point> cells;
  const double m2 = 2.0 * d.ring_half_cells;
  for (uint32_t k = r.first; k < r.first + r.count; k += 6) {  // two triangles per cell, (a, ...) first
    const uint32_t a = g.indices[k];
    cells.insert({lv.centre_x_m + (static_cast<double>(g.vertices[3 * a]) - m2) * lv.cell_m,
                  lv.centre_z_m + (static_cast<double>(g.vertices[3 * a + 1]) - m2) * lv.cell_m});
  }
  return cells;
}

TEST(OceanMesh, RingsTileThePlaneWithoutGapsOrOverlaps) {
  const OceanMeshDesc d = small_desc();
  const OceanMeshGeometry g = build_ocean_mesh(d);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-500, 500);
  for (int trial = 0; trial < 40; ++trial) {
    const double cx = pos(rng), cz = pos(rng), cy = trial % 3 == 0 ? 1.5 : std::abs(pos(rng)) * 0.05;
    const OceanMeshLayout lay = ocean_mesh_layout(d, cx, cy, cz);
    ASSERT_EQ(lay.levels.size(), static_cast<size_t>(d.levels));
    double area = 0;
    for (size_t l = 0; l < lay.levels.size(); ++l) {
      const OceanMeshLevel& lv = lay.levels[l];
      const auto cells = level_cells(d, g, lv);
      area += static_cast<double>(cells.size()) * lv.cell_m * lv.cell_m;
      // The camera is inside its snapped square, within 2 cells of the centre.
      EXPECT_GE(cx, lv.centre_x_m);
      EXPECT_LT(cx, lv.centre_x_m + 2 * lv.cell_m);
      if (l == 0) continue;
      // The hole is exactly the finer level's square: each finer cell's
      // coarse parent is absent from this ring, and the ring has no cell
      // inside the finer square.
      const OceanMeshLevel& in = lay.levels[l - 1];
      const double half_in = 2.0 * d.ring_half_cells * in.cell_m;
      for (const Point& p : cells) {
        const bool inside = p.first >= in.centre_x_m - half_in && p.first < in.centre_x_m + half_in &&
                            p.second >= in.centre_z_m - half_in && p.second < in.centre_z_m + half_in;
        EXPECT_FALSE(inside) << "ring " << l << " overlaps the finer level at " << p.first << "," << p.second;
      }
    }
    // Total area = the outermost square: nothing missing, nothing twice.
    const double side = 2.0 * lay.outer_half_extent_m;
    EXPECT_DOUBLE_EQ(area, side * side) << "camera " << cx << "," << cy << "," << cz;
  }
}

// The morphed positions of the vertices on a level's square border (outer)
// or on its hole border (inner).
std::set<Point> border(const OceanMeshDesc& d, const OceanMeshLevel& lv, bool outer, double cx, double cz,
                       double expect_morph) {
  const int n = 4 * d.ring_half_cells;
  const int hx = d.ring_half_cells + (lv.parity & 1), hz = d.ring_half_cells + (lv.parity >> 1);
  std::set<Point> out;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      bool on;
      if (outer) {
        on = i == 0 || j == 0 || i == n || j == n;
      } else {
        const int h2 = 2 * d.ring_half_cells;
        const bool in_box = i >= hx && i <= hx + h2 && j >= hz && j <= hz + h2;
        on = in_box && (i == hx || i == hx + h2 || j == hz || j == hz + h2);
      }
      if (!on) continue;
      const MorphedVertex v = morph_vertex(d, lv, i, j, cx, cz);
      EXPECT_EQ(v.morph, expect_morph) << (outer ? "outer" : "inner") << " border of level " << lv.level;
      out.insert({v.x_m, v.z_m});
    }
  return out;
}

TEST(OceanMesh, NoCracksAtRingBordersForManyCameras) {
  for (const OceanMeshDesc& d : {small_desc(), OceanMeshDesc{}}) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> pos(-3000, 3000), alt(0, 40);
    for (int trial = 0; trial < 25; ++trial) {
      const double cx = pos(rng), cz = pos(rng), cy = alt(rng);
      const OceanMeshLayout lay = ocean_mesh_layout(d, cx, cy, cz);
      for (size_t l = 1; l < lay.levels.size(); ++l) {
        // Finer level's outer edge fully morphed, coarser ring's inner edge
        // not morphed, and they are the same set of points (no T-junction:
        // every fine edge vertex sits on a coarse one).
        const auto fine = border(d, lay.levels[l - 1], true, cx, cz, 1.0);
        const auto coarse = border(d, lay.levels[l], false, cx, cz, 0.0);
        EXPECT_EQ(fine, coarse) << "level " << l << " camera " << cx << "," << cz;
        // The effective cell agrees across the border.
        const MorphedVertex a = morph_vertex(d, lay.levels[l - 1], 0, 0, cx, cz);
        const int hx = d.ring_half_cells + (lay.levels[l].parity & 1);
        const int hz = d.ring_half_cells + (lay.levels[l].parity >> 1);
        const MorphedVertex b = morph_vertex(d, lay.levels[l], hx, hz, cx, cz);
        EXPECT_EQ(a.x_m, b.x_m);
        EXPECT_EQ(a.z_m, b.z_m);
        EXPECT_EQ(a.cell_m, b.cell_m);
      }
    }
  }
}

TEST(OceanMesh, MorphIsContinuousInsideALevel) {
  const OceanMeshDesc d = small_desc();
  const OceanMeshLayout lay = ocean_mesh_layout(d, 3.3, 1.0, -7.1);
  const OceanMeshLevel& lv = lay.levels[2];
  const int n = 4 * d.ring_half_cells;
  // Neighbouring vertices move by less than a cell and their morph factors
  // differ by at most one cell's share of the morph band.
  const double band = lv.morph_end_m - lv.morph_start_m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i < n; ++i) {
      const MorphedVertex a = morph_vertex(d, lv, i, j, 3.3, -7.1), b = morph_vertex(d, lv, i + 1, j, 3.3, -7.1);
      EXPECT_LE(std::abs(a.morph - b.morph), lv.cell_m / band + 1e-12);
      EXPECT_LE(std::abs(b.x_m - a.x_m), 2 * lv.cell_m + 1e-9);
    }
}

TEST(OceanMesh, AltitudeHandOverIsSeamless) {
  const OceanMeshDesc d = small_desc();
  const OceanMeshLayout low = ocean_mesh_layout(d, 0.7, 0.0, 0.3);
  const OceanMeshLevel& f = low.levels[0];
  EXPECT_EQ(f.level, 0);
  EXPECT_EQ(f.altitude_morph, 0.0);
  // Just below the hand-over altitude the finest level is (almost) the
  // coarser one; just above it, it is gone and the next is the finest.
  const double h = f.morph_end_m;
  const OceanMeshLayout below = ocean_mesh_layout(d, 0.7, h * (1 - 1e-9), 0.3);
  const OceanMeshLayout above = ocean_mesh_layout(d, 0.7, h * (1 + 1e-9), 0.3);
  EXPECT_EQ(below.levels[0].level, 0);
  EXPECT_NEAR(below.levels[0].altitude_morph, 1.0, 1e-6);
  EXPECT_EQ(above.levels[0].level, 1);
  EXPECT_EQ(above.levels[0].altitude_morph, 0.0) << "the new finest level starts unmorphed";
  // At altitude morph 1 every vertex of level 0 sits on level 1's lattice
  // with level 1's cell: what the next layout draws there.
  OceanMeshLevel full = below.levels[0];
  full.altitude_morph = 1.0;
  const OceanMeshLevel& next = above.levels[0];
  for (int j = 0; j <= 4 * d.ring_half_cells; ++j)
    for (int i = 0; i <= 4 * d.ring_half_cells; ++i) {
      const MorphedVertex v = morph_vertex(d, full, i, j, 0.7, 0.3);
      const double gi = (v.x_m - next.centre_x_m) / next.cell_m, gj = (v.z_m - next.centre_z_m) / next.cell_m;
      EXPECT_EQ(gi, std::round(gi));
      EXPECT_EQ(gj, std::round(gj));
      EXPECT_EQ(v.cell_m, next.cell_m);
    }
  // The same count before and after.
  EXPECT_EQ(below.vertices, above.vertices);
  EXPECT_EQ(below.triangles, above.triangles);
}

TEST(OceanMesh, CountIsBoundedAtAnyAltitudeAndReachesTheHorizon) {
  const OceanMeshDesc d;  // the renderer's default
  const OceanMeshGeometry g = build_ocean_mesh(d);
  constexpr double kEarthRadius = 6.371e6;
  uint64_t count = 0;
  for (double alt : {2.0, 50.0, 500.0, 5000.0}) {
    const OceanMeshLayout lay = ocean_mesh_layout(d, 1234.5, alt, -987.6);
    if (count == 0) count = lay.vertices;
    EXPECT_EQ(lay.vertices, count) << "altitude " << alt;
    EXPECT_EQ(lay.vertices, g.full_vertices + (d.levels - 1) * uint64_t{g.ring_vertices} + g.skirt_vertices);
    EXPECT_EQ(lay.triangles * 3, g.full.count + (d.levels - 1) * uint64_t{g.ring[0].count} + g.skirt.count);
    // The rings reach the geometric horizon sqrt(2 R h) (or at least 10 km),
    // the skirt goes far beyond it.
    const double horizon = std::sqrt(2 * kEarthRadius * alt);
    EXPECT_GE(lay.outer_half_extent_m, std::min(horizon, 10000.0)) << "altitude " << alt;
    EXPECT_GE(lay.skirt_half_extent_m, 10 * horizon) << "altitude " << alt;
    // The finest cell grows with altitude, so a cell never gets much
    // smaller on screen than at 2 m: cell / altitude bounded below.
    EXPECT_GE(lay.levels[0].cell_m * (2 * d.ring_half_cells - 2.5), alt) << "altitude " << alt;
    std::printf("altitude %6.0f m: finest cell %7.2f m, rings to %9.0f m, %llu vertices, %llu triangles\n", alt,
                lay.levels[0].cell_m, lay.outer_half_extent_m, static_cast<unsigned long long>(lay.vertices),
                static_cast<unsigned long long>(lay.triangles));
  }
  EXPECT_LT(count, 300000u);
}

}  // namespace
}  // namespace marea
