// The ocean LOD mesh: vertices and triangles drawn at altitudes from 2 m to
// 5 km (counters: the same at every altitude), the cost of the per-frame
// layout (CPU, per camera) and of building the shared geometry once.
#include <benchmark/benchmark.h>

#include "marea/ocean_mesh.hpp"

namespace {

void BM_OceanMeshLayout(benchmark::State& state) {
  marea::OceanMeshDesc d;
  d.ring_half_cells = static_cast<int>(state.range(0));
  const double altitude = static_cast<double>(state.range(1));
  marea::OceanMeshLayout lay;
  double x = 0;
  for (auto _ : state) {
    lay = marea::ocean_mesh_layout(d, x, altitude, 0.37 * x);
    x += 0.173;  // a moving camera
    benchmark::DoNotOptimize(lay.levels.data());
  }
  state.counters["altitude_m"] = altitude;
  state.counters["vertices"] = static_cast<double>(lay.vertices);
  state.counters["triangles"] = static_cast<double>(lay.triangles);
  state.counters["finest_cell_m"] = lay.levels.front().cell_m;
  state.counters["rings_to_m"] = lay.outer_half_extent_m;
}
BENCHMARK(BM_OceanMeshLayout)->ArgNames({"M", "altitude_m"})->ArgsProduct({{16, 32}, {2, 50, 500, 5000}});

void BM_OceanMeshBuild(benchmark::State& state) {
  marea::OceanMeshDesc d;
  d.ring_half_cells = static_cast<int>(state.range(0));
  size_t indices = 0;
  for (auto _ : state) {
    const marea::OceanMeshGeometry g = marea::build_ocean_mesh(d);
    indices = g.indices.size();
    benchmark::DoNotOptimize(g.indices.data());
  }
  state.counters["indices"] = static_cast<double>(indices);
}
BENCHMARK(BM_OceanMeshBuild)->ArgName("M")->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);

}  // namespace
