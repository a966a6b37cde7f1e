// The water's forces on floating bodies (marea/bodies.hpp), one core:
//   bodies/forces_still   water_forces() of one hull on still water: the
//                         clipping and pressure integration alone
//   bodies/forces_ocean   the same on a 4-cascade FFT ocean (one height
//                         query per hull vertex, one full query per body)
//   bodies/world32        a BodyWorld of 32 boat hulls on that ocean, one
//                         60 Hz tick (4 internal steps at 240 Hz)
//   waves/step256         one internal step of a 256^2 WaveField with its
//                         fields, measured in the same loop as world32:
//                         the counter `ratio` = tick / wave step
//   bodies/tick32x500     issue 9's speed case: a ScenarioRunner with 32
//                         hulls of ~500 triangles (the boat at detail 3,
//                         from an OBJ) on still sea water in a 256^2, 64 m
//                         window with its 128^2 flow, one 60 Hz tick
//                         (2 wave steps, 4 body steps, the coupling, the
//                         bodies' own field, the flow); measured in the same
//                         loop as the window alone (a 256^2 WaveField's two
//                         steps of that tick, on as many threads: the
//                         argument `threads`): `ratio` = tick / window
//                         (wall), `cpu_ratio` the same of the process's
//                         CPU time (all its threads) with `tick_cpu_ms`
//                         and `window_cpu_ms`: on a shared machine the
//                         wall time of a preempted run is inflated, its CPU
//                         time much less
// Items per second count hull triangles (forces_*).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "marea/bodies.hpp"
#include "marea/ocean.hpp"
#include "marea/scenario.hpp"
#include "marea/waves.hpp"

namespace {

const marea::Ocean& ocean() {
  static const marea::Ocean o = [] {
    marea::OceanDesc d;
    d.spectrum = {.type = marea::SpectrumType::jonswap, .wind_speed_mps = 10, .fetch_km = 100};
    d.resolution = 128;
    d.cascade_count = 4;
    d.threads = 1;
    auto r = marea::Ocean::create(d);
    r->update(20.0);
    return std::move(*r);
  }();
  return o;
}

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

marea::TriangleMesh hull() {
  auto m = marea::make_body_mesh({.shape = marea::BodyShape::boat, .length_m = 6});
  return *m;
}

void run_forces(benchmark::State& state, const marea::WaterSurface& water) {
  const marea::TriangleMesh mesh = hull();
  const marea::BodyState s{.position_m = {0, 0.3, 0}, .velocity_mps = {3, 0, 0}};
  for (auto _ : state) {
    marea::WaterForces f = marea::water_forces(mesh, s, water, 1025.0, 6.0);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(mesh.triangles.size()));
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}

void BM_forces_still(benchmark::State& state) { run_forces(state, marea::WaterSurface{}); }
void BM_forces_ocean(benchmark::State& state) { run_forces(state, marea::WaterSurface({.ocean = &ocean()})); }

void BM_world32(benchmark::State& state) {
  const marea::WaterSurface sea({.ocean = &ocean()});
  auto world = marea::BodyWorld::create({.water_density_kgm3 = 1025});
  for (int i = 0; i < 32; ++i)
    (void)world->add_body({.shape = {.shape = marea::BodyShape::boat, .length_m = 6},
                           .mass_kg = 900,
                           .position_m = {8.0 * (i % 8), 0.3, 8.0 * (i / 8)}});
  auto field = marea::WaveField::create({.size_m = 64, .resolution = 256});
  (void)field->add_impulse({.x_m = 1, .z_m = 1, .radius_m = 0.5, .strength_m = 0.05});
  double t_tick = 0, t_wave = 0;
  using clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const auto t0 = clock::now();
    (void)world->advance(1.0 / 60.0, sea);
    const auto t1 = clock::now();
    field->step();
    const auto t2 = clock::now();
    t_tick += std::chrono::duration<double>(t1 - t0).count();
    t_wave += std::chrono::duration<double>(t2 - t1).count();
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["tick_us"] = 1e6 * t_tick / it;
  state.counters["wave_step_us"] = 1e6 * t_wave / it;
  state.counters["ratio"] = t_wave > 0 ? t_tick / t_wave : 0;
}

// The boat hull at detail 3 as an OBJ in the temp directory (a scenario's
// "mesh" body); returns its path and triangle count.
std::pair<std::string, size_t> hull_obj() {
  const marea::TriangleMesh m = *marea::make_body_mesh({.shape = marea::BodyShape::boat, .length_m = 6, .detail = 3});
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "marea_bodies_bench";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "hull.obj").string();
  if (FILE* f = std::fopen(path.c_str(), "w")) {
    for (const marea::Vec3d& v : m.vertices) std::fprintf(f, "v %.9g %.9g %.9g\n", v[0], v[1], v[2]);
    for (const auto& t : m.triangles) std::fprintf(f, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
    std::fclose(f);
  }
  return {path, m.triangles.size()};
}

void BM_tick32(benchmark::State& state) {
  const auto [obj, triangles] = hull_obj();
  std::string bodies;
  for (int i = 0; i < 32; ++i)
    bodies += std::string(i ? "," : "") + R"({"name": "h)" + std::to_string(i) +
              R"(", "shape": "mesh", "mesh": "hull.obj", "mass_kg": 900, "position_m": [)" +
              std::to_string(-24.0 + 7.0 * (i % 8)) + ", 0.0, " + std::to_string(-14.0 + 8.0 * (i / 8)) + "]}";
  const std::string json = R"({"water": {"scene": "ocean", "sea": "still", "density_kgm3": 1025},
    "waves": {"window_m": 64, "resolution": 256}, "bodies": [)" +
                           bodies + "]}";
  auto sc = marea::parse_scenario(json, (std::filesystem::path(obj).parent_path() / "tick.json").string());
  if (!sc) {
    state.SkipWithError(sc.error().message.c_str());
    return;
  }
  const auto threads = static_cast<unsigned>(state.range(0));
  auto run = marea::ScenarioRunner::create(*sc, {}, threads);
  auto window = marea::WaveField::create({.size_m = 64, .resolution = 256, .threads = threads});
  if (!run || !window) {
    state.SkipWithError("scenario or field");
    return;
  }
  (void)window->add_impulse({.x_m = 1, .z_m = 1, .radius_m = 0.5, .strength_m = 0.05});
  (void)run->advance_to(1.0);  // the bodies settled, their fields running
  double t = 1.0, t_tick = 0, t_window = 0, c_tick = 0, c_window = 0;
  using clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const auto t0 = clock::now();
    const double c0 = process_cpu_s();
    t += 1.0 / 60.0;
    (void)run->advance_to(t);
    const auto t1 = clock::now();
    const double c1 = process_cpu_s();
    window->step();
    window->step();
    const auto t2 = clock::now();
    const double c2 = process_cpu_s();
    t_tick += std::chrono::duration<double>(t1 - t0).count();
    t_window += std::chrono::duration<double>(t2 - t1).count();
    c_tick += c1 - c0;
    c_window += c2 - c1;
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["triangles_per_hull"] = static_cast<double>(triangles);
  state.counters["tick_ms"] = 1e3 * t_tick / it;
  state.counters["window_ms"] = 1e3 * t_window / it;
  state.counters["ratio"] = t_window > 0 ? t_tick / t_window : 0;
  state.counters["tick_cpu_ms"] = 1e3 * c_tick / it;
  state.counters["window_cpu_ms"] = 1e3 * c_window / it;
  state.counters["cpu_ratio"] = c_window > 0 ? c_tick / c_window : 0;
}

}  // namespace

BENCHMARK(BM_forces_still)->Name("bodies/forces_still")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_forces_ocean)->Name("bodies/forces_ocean")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_world32)->Name("bodies/world32")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_tick32)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Name("bodies/tick32x500")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
