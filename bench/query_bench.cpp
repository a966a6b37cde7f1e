// Surface queries on one core: the full query (height, normal, velocity;
// Newton on the displacement and its gradient) beside the height-only
// query (chord Newton on the displacement alone), with 4 cascades of 256^2,
// and the height-only query summing only the first 2 cascades.
// Items per second count queries; the ratio full / height-only is read from
// one run (README, docs/ocean.md).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "marea/ocean.hpp"

namespace {

const marea::Ocean& ocean() {
  static const marea::Ocean o = [] {
    marea::OceanDesc d;
    d.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 12, .fetch_km = 100};
    d.resolution = 256;
    d.cascade_count = 4;
    d.threads = 1;
    auto r = marea::Ocean::create(d);
    r->update(20.0);
    return std::move(*r);
  }();
  return o;
}

// 4096 points spread uniformly over a square of side `side_m`: 1000 m
// scatters them over the whole largest patch (every query misses the
// caches), 20 m is a buoyancy workload (probes of a few hulls).
std::vector<marea::QueryPoint> points(double side_m) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-side_m / 2, side_m / 2);
  std::vector<marea::QueryPoint> p(4096);
  for (auto& q : p) q = {u(rng), u(rng)};
  return p;
}

void BM_QueryFull(benchmark::State& state) {
  const auto& o = ocean();
  const auto p = points(static_cast<double>(state.range(0)));
  size_t i = 0;
  for (auto _ : state) {
    const auto& q = p[i++ & 4095];
    benchmark::DoNotOptimize(o.query(q.x_m, q.z_m));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_QueryHeight(benchmark::State& state) {
  const auto& o = ocean();
  const auto p = points(static_cast<double>(state.range(0)));
  marea::QueryOptions opt = marea::kHeightQueryDefaults;
  opt.max_cascades = static_cast<int>(state.range(1));
  size_t i = 0;
  for (auto _ : state) {
    const auto& q = p[i++ & 4095];
    benchmark::DoNotOptimize(o.query_height(q.x_m, q.z_m, opt));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(BM_QueryFull)->Arg(1000)->Arg(20)->ArgName("side_m");
BENCHMARK(BM_QueryHeight)->Args({1000, 4})->Args({20, 4})->Args({20, 2})->ArgNames({"side_m", "cascades"});
