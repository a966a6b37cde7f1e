// scenario.cpp -- playing a scenario (marea/scenario.hpp) on a WaveField,
// and simulate(): its snapshots written as a unit through the bake staging.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <regex>

#include "bake_formats.hpp"
#include "bake_staging.hpp"
#include "logged_error.hpp"
#include "marea/azimuth.hpp"
#include "marea/ocean_presets.hpp"
#include "marea/scenario.hpp"
#include "marea/version.hpp"
#include "scenario_bodies.hpp"
#include "marea/wave_foam.hpp"

namespace marea {

namespace {

using nlohmann::ordered_json;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// Steps of a fixed step dt that end at or before t: floor(t / dt) with a
// little slack, so t = 4 at dt = 1/120 is 480 steps and not 479.
int64_t steps_until(double t_s, double dt_s) { return static_cast<int64_t>(std::floor(t_s / dt_s + 1e-9)); }

bool is_simulate_file_name(const std::string& name) {
  static const std::regex re(R"(^waves\.[0-9]{4,}\.npy$)");
  return name == "simulate.json" || name == "bodies.csv" || std::regex_match(name, re);
}

std::string snapshot_name(size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "waves.%04zu.npy", index);
  return buf;
}

}  // namespace

LakeBasinDesc scenario_lake_basin() {
  // marea::gl::LakeRenderer's basin for its default LakeSceneDesc
  // (src/gl/renderer.cpp): 192 samples over 900 m, radius 75 m, 6 m deep,
  // hills of 70 m, seed 7.
  return LakeBasinDesc{.resolution = 192,
                       .size_m = 900.0f,
                       .lake_radius_m = 75.0f,
                       .lake_depth_m = 6.0f,
                       .hill_height_m = 70.0f,
                       .seed = 7};
}

std::vector<WaveObstacle> scenario_lake_obstacles() {
  // Where src/gl/scene_meshes.cpp (lake_objects, ObjectPlacement) puts
  // them: two rows of five jetty posts, r = 0.22 m, and the rock, an
  // ellipsoid centred 0.6 m under the water with radii (3.6, 2.4, 3.0) m,
  // whose waterline ellipse (semi-axes 3.6 and 3.0 times sqrt(1 - (0.6 /
  // 2.4)^2)) becomes the circle of the same area.
  std::vector<WaveObstacle> o;
  for (int i = 0; i < 5; ++i)
    for (int row = 0; row < 2; ++row)
      o.push_back({.x_m = 14.0 + 4.2 * i + (row ? 0.3 : 0.0), .z_m = 34.0 + 3.0 * row - 0.6 * i, .radius_m = 0.22});
  const double shrink = std::sqrt(1.0 - (0.6 / 2.4) * (0.6 / 2.4));
  o.push_back({.x_m = -21.0, .z_m = 38.0, .radius_m = std::sqrt(3.6 * 3.0) * shrink});
  return o;
}

WaveFieldDesc scenario_wave_field_desc(const Scenario& s, unsigned threads) {
  WaveFieldDesc d{.size_m = s.waves.window_m,
                  .resolution = s.waves.resolution,
                  .center_x_m = s.waves.center_m[0],
                  .center_z_m = s.waves.center_m[1],
                  .depth_m = s.water.depth_m,
                  .capillary = s.water.sea != ScenarioSeaKind::still && s.water.spectrum.capillary,
                  .time_step_s = s.waves.time_step_s,
                  .density_kgm3 = s.water.density_kgm3,
                  .threads = threads};
  if (s.water.scene == ScenarioScene::lake) {
    // Depth = -terrain height; dry land (depth <= 0) is masked. The basin
    // is shared by every field made from this desc (it is immutable).
    auto hf = std::make_shared<const Heightfield>(make_lake_basin(scenario_lake_basin()));
    d.depth_at_m = [hf](double x, double z) {
      return -static_cast<double>(hf->height_at(static_cast<float>(x), static_cast<float>(z)));
    };
    d.depth_bands_m = {0.5, 2.0, 6.0};
  }
  return d;
}

SurfaceFlowDesc scenario_flow_desc(const Scenario& s, unsigned threads) {
  SurfaceFlowDesc d{.size_m = s.waves.window_m,
                         .resolution = std::clamp(s.waves.resolution / 2, 16, 128),
                         .center_x_m = s.waves.center_m[0],
                         .center_z_m = s.waves.center_m[1],
                         .wind_speed_mps = s.wind.speed_mps,
                         .wind_direction_deg = s.wind.direction_deg,
                         // Whitecap decay: fresh water on the lake, salt on the ocean (Monahan 1971).
                         .foam_decay_s = s.water.scene == ScenarioScene::lake ? 2.54 : 3.85,
                         .threads = threads};
  // On the lake the flow knows the shores as the waves do (the runner adds
  // the posts and the rock).
  if (s.water.scene == ScenarioScene::lake) d.depth_at_m = scenario_wave_field_desc(s, threads).depth_at_m;
  return d;
}

Result<ScenarioRunner> ScenarioRunner::create(const Scenario& s, const Logger& log, unsigned threads) {
  auto field = WaveField::create(scenario_wave_field_desc(s, threads), log);
  if (!field) return field.error();
  auto flow = SurfaceFlow::create(scenario_flow_desc(s, threads), log);
  if (!flow) return flow.error();
  if (s.water.scene == ScenarioScene::lake) {
    const auto obstacles = scenario_lake_obstacles();
    if (auto ok = field->set_obstacles(obstacles); !ok) return ok.error();
    if (auto ok = flow->set_obstacles(obstacles); !ok) return ok.error();
  }
  // Gusts: a GustField at the scenario's wind (marea/gusts.hpp); with no
  // wind there are none to ride on (the field is then F = 1 everywhere).
  std::optional<GustField> gusts;
  if (s.wind.gusts) {
    auto g = GustField::create({.wind_speed_mps = s.wind.speed_mps,
                                .wind_direction_deg = s.wind.direction_deg,
                                .strength = s.wind.gust_strength,
                                .size_m = s.wind.gust_size_m,
                                .seed = s.wind.gust_seed},
                               log);
    if (!g) return detail::logged_error(log, "scenario.invalid", s.source + ": wind: " + g.error().message);
    if (s.wind.speed_mps == 0)
      log.warning("scenario.gusts_without_wind", s.source + ": wind.gusts: wind.speed_mps is 0, so there are none");
    gusts = std::move(*g);
  }
  // Every disturbance is scheduled now, in field time (steps * dt from 0).
  for (size_t i = 0; i < s.disturbances.size(); ++i) {
    const ScenarioDisturbance& d = s.disturbances[i];
    Result<void> ok;
    if (d.type == DisturbanceType::impulse) {
      ok = field->add_impulse({.x_m = d.position_m[0],
                               .z_m = d.position_m[1],
                               .radius_m = d.radius_m,
                               .strength_m = d.strength_m,
                               .time_s = d.t_s});
      // The splash: foam over the stone's radius (a radius beyond the
      // flow's window / 4 cannot be, the windows are the same).
      if (ok) ok = flow->add_foam({.x_m = d.position_m[0], .z_m = d.position_m[1], .radius_m = d.radius_m, .time_s = d.t_s});
    } else {
      auto id = field->add_disturbance({.x_m = d.position_m[0],
                                        .z_m = d.position_m[1],
                                        .velocity_x_mps = d.velocity_mps[0],
                                        .velocity_z_mps = d.velocity_mps[1],
                                        .radius_m = d.radius_m,
                                        .strength_m = d.strength_m,
                                        .start_s = d.t_s,
                                        .duration_s = d.duration_s});
      if (!id) ok = id.error();
    }
    if (!ok)
      return detail::logged_error(log, "scenario.invalid",
                                  s.source + ": disturbances[" + std::to_string(i) + "]: " + ok.error().message);
  }
  // The moving ones drag the flow along their paths.
  if (auto ok = flow->set_disturbances(field->disturbances()); !ok)
    return detail::logged_error(log, "scenario.invalid", s.source + ": disturbances: " + ok.error().message);
  if (auto ok = field->set_current(flow->mean_velocity_mps()[0], flow->mean_velocity_mps()[1]); !ok) return ok.error();
  ScenarioRunner runner(s, std::move(*field), std::move(*flow), log);
  runner.gusts_ = std::move(gusts);
  auto bodies = detail::scenario_body_world(s, log, threads);
  if (!bodies) return bodies.error();
  runner.bodies_ = std::move(*bodies);
  if (runner.bodies_) {
    // The scenario's mean wind blows on the bodies' emerged parts (gusts not).
    const glm::dvec2 toward = azimuth_direction(s.wind.direction_deg);
    if (auto ok = runner.bodies_->set_wind({s.wind.speed_mps * toward.x, 0.0, s.wind.speed_mps * toward.y}); !ok)
      return detail::logged_error(log, "scenario.invalid", s.source + ": wind: " + ok.error().message);
    auto radiated = WaveField::create(runner.field_.desc(), log);
    if (!radiated) return radiated.error();
    if (s.water.scene == ScenarioScene::lake)
      if (auto ok = radiated->set_obstacles(scenario_lake_obstacles()); !ok) return ok.error();
    runner.radiated_ = std::move(*radiated);
    // The splashes' spray (marea/spray.hpp): default model, a fixed seed.
    auto spray = Spray::create({.seed = 7}, log);
    if (!spray) return spray.error();
    runner.spray_ = std::move(*spray);
    if (const std::optional<OceanDesc> od = scenario_ocean_desc(s, 256, 4, 7, threads)) {
      auto ocean = Ocean::create(*od, log);
      if (!ocean) return detail::logged_error(log, "scenario.invalid", s.source + ": water.sea: " + ocean.error().message);
      runner.ocean_ = std::move(*ocean);
    }
  }
  return runner;
}

// A body that enters the water fast (its submerged volume 0 before this
// step, > 0 after, falling faster than kSplashSpeed_mps) splashes: foam on
// the flow at the impact point, over the body's bounding radius, its
// amount growing with the speed to full at 4 m/s (a stone dropped from 1 m
// hits at 4.4 m/s). The rings come from the coupling (the displaced volume
// starts to grow); a body placed in the water, or lowered gently, makes none.
void ScenarioRunner::splash_on_impact() {
  std::map<BodyId, double> now;
  for (BodyId id : bodies_->bodies()) {
    const double v = bodies_->forces(id)->submerged_volume_m3;
    now[id] = v;
    const auto before = last_submerged_.find(id);
    if (before == last_submerged_.end() || before->second > 0 || !(v > 0)) continue;
    const BodyState st = *bodies_->state(id);
    if (!(-st.velocity_mps[1] > kSplashSpeed_mps)) continue;
    double radius = 0;
    for (const Vec3d& p : (*bodies_->mesh(id))->vertices)
      radius = std::max(radius, std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
    radius = std::min(radius, flow_.desc().size_m / 4);
    const double amount = std::min(1.0, -st.velocity_mps[1] / 4.0);
    // Valid by construction (finite, radius in (0, S/4], amount in (0, 1]).
    (void)flow_.add_foam({.x_m = st.position_m[0], .z_m = st.position_m[2], .radius_m = radius, .amount = amount,
                          .time_s = field_.time_s()});
    splashes_.push_back({.t_s = field_.time_s(), .body = id, .x_m = st.position_m[0], .z_m = st.position_m[2],
                         .radius_m = radius, .speed_mps = -st.velocity_mps[1]});
    // Its spray, from the rim of its footprint (valid by construction: the
    // body's mass and the world's density are checked where they are made).
    const WaterForces f = *bodies_->forces(id);
    (void)spray_->launch({.x_m = st.position_m[0],
                          .y_m = f.waterline_height_m,
                          .z_m = st.position_m[2],
                          .radius_m = std::clamp(std::sqrt(f.footprint_m2 / std::numbers::pi), 0.01, radius),
                          .speed_mps = -st.velocity_mps[1],
                          .mass_kg = bodies_->mass(id)->mass_kg,
                          .water_density_kgm3 = bodies_->desc().water_density_kgm3});
  }
  last_submerged_ = std::move(now);
}

// The flow's steps that end at or before the field's time (exact counts, so
// the flow's state at a given field step never depends on the chunking).
void ScenarioRunner::flow_to_field_time() {
  const int64_t want = steps_until(field_.time_s(), flow_.desc().time_step_s);
  while (flow_.steps() < want) {
    // Valid by construction (n*n, finite, >= 0); it counts for this step.
    if (wave_foam_nonzero_) (void)flow_.add_foam_rate(wave_foam_rate_);
    flow_.step();
  }
}

Result<void> ScenarioRunner::advance_to(double t_s, const std::function<bool(int64_t, int64_t)>& progress) {
  const double dt = field_.desc().time_step_s;
  if (!std::isfinite(t_s) || t_s < 0)
    return detail::logged_error(log_, "scenario.bad_time", "advance_to(" + fmt(t_s) + " s): must be finite and >= 0");
  const int64_t target = steps_until(t_s, dt);
  if (target < field_.steps())
    return detail::logged_error(log_, "scenario.bad_time",
                                "advance_to(" + fmt(t_s) + " s): the field is already at " + fmt(field_.time_s()) +
                                    " s (a runner only goes forward)");
  const int64_t first = field_.steps(), total = target - first;
  // Chunks of whole steps (advance() refreshes the output fields once per
  // call), at most the field's per-call limit, about 1 % of the run each.
  const int64_t chunk = std::clamp<int64_t>(total / 100, 1, field_.desc().max_steps_per_advance);
  // Coupling times: every `couple` field steps the flow catches up and its
  // mean becomes the waves' current; chunks end there.
  const int64_t couple = std::max<int64_t>(1, std::llround(kScenarioCouplingS / dt));
  int64_t next_report = first + chunk;  // progress stays at about every 1 %
  while (field_.steps() < target) {
    if (field_.steps() % couple == 0) {
      flow_to_field_time();
      const auto mean = flow_.mean_velocity_mps();
      if (auto ok = field_.set_current(mean[0], mean[1]); !ok) return ok;
      if (radiated_)
        if (auto ok = radiated_->set_current(mean[0], mean[1]); !ok) return ok;
      const size_t fn = static_cast<size_t>(flow_.window().resolution);
      wave_foam_rate_.resize(fn * fn);
      // The bodies' own radiated waves are no breakers (docs/bodies.md, "The
      // foam halo"): the crests are read from the waves without them.
      if (auto ok =
              wave_foam_rate_on(field_, flow_.window(), {}, wave_foam_rate_, log_, radiated_ ? &*radiated_ : nullptr);
          !ok)
        return ok;
      wave_foam_nonzero_ = std::any_of(wave_foam_rate_.begin(), wave_foam_rate_.end(), [](float r) { return r > 0; });
    }
    const int64_t next_couple = (field_.steps() / couple + 1) * couple;
    // With bodies, one step at a time: they float on the waves of each step.
    const int64_t want = std::min({field_.steps() + (bodies_ ? 1 : chunk), target, next_couple});
    if (auto ok = field_.advance(static_cast<double>(want - field_.steps()) * dt); !ok) return ok;
    // advance() counts caller time in floating point; make the count exact.
    while (field_.steps() < want) field_.step();
    if (bodies_) {
      while (radiated_->steps() < field_.steps()) radiated_->step();
      if (ocean_) ocean_->update(field_.time_s());
      const WaterSurface felt(
          {.ocean = ocean_ ? &*ocean_ : nullptr, .waves = &field_, .waves_excluded = &*radiated_, .log = log_});
      if (auto ok = bodies_->advance(dt, felt); !ok) return ok;
      splash_on_impact();
      if (auto ok = spray_->advance(dt, felt); !ok) return ok;
      // The bodies' displaced water enters the next step (two-way coupling).
      if (auto ok = coupling_.update(*bodies_, field_, felt, dt, &*radiated_); !ok) return ok;
    }
    if (progress && field_.steps() < next_report && field_.steps() < target) continue;
    next_report = field_.steps() + chunk;
    if (progress && !progress(field_.steps() - first, total))
      return detail::logged_error(log_, "scenario.cancelled",
                                  "scenario run cancelled at " + fmt(field_.time_s()) + " s");
  }
  flow_to_field_time();
  return {};
}

std::optional<OceanDesc> scenario_ocean_desc(const Scenario& s, int resolution, int cascades, uint64_t seed,
                                             unsigned threads) {
  if (s.water.sea == ScenarioSeaKind::still) return std::nullopt;
  const std::optional<SeaPreset> sea =
      find_sea_preset(s.water.sea == ScenarioSeaKind::preset ? s.water.sea_preset : std::string("beaufort6"));
  if (!sea) return std::nullopt;
  OceanDesc d = sea->ocean_desc(resolution, cascades, seed);
  if (s.water.sea == ScenarioSeaKind::spectrum) d.spectrum = s.water.spectrum;
  d.threads = threads;
  return d;
}

Result<WaveField> run_scenario(const Scenario& scenario, double t_s, const Logger& log, unsigned threads) {
  auto run = ScenarioRunner::create(scenario, log, threads);
  if (!run) return run.error();
  if (auto ok = run->advance_to(t_s); !ok) return ok.error();
  return std::move(run->field());
}

Result<SimulateSummary> simulate(const SimulateDesc& desc, const Logger& log) {
  const Scenario& sc = desc.scenario;
  // Validate everything before touching the disk.
  if (!std::isfinite(desc.duration_s) || desc.duration_s <= 0 || desc.duration_s > 1e7)
    return detail::logged_error(log, "scenario.bad_time",
                                "simulate: duration = " + fmt(desc.duration_s) + " s: must be finite, > 0 and <= 1e7");
  SimulateSummary summary;
  std::vector<double> times;
  for (double t : sc.output.snapshots_s) {
    if (t <= desc.duration_s) {
      times.push_back(t);
    } else {
      summary.skipped_s.push_back(t);
      log.warning("scenario.snapshot_skipped", sc.source + ": output.snapshots_s: " + fmt(t) +
                                                   " s is beyond the duration (" + fmt(desc.duration_s) +
                                                   " s): not written");
    }
  }
  if (sc.output.snapshots_s.empty()) times.push_back(desc.duration_s);
  if (times.empty())
    return detail::logged_error(log, "scenario.bad_time",
                                sc.source + ": output.snapshots_s: every snapshot time is beyond the duration (" +
                                    fmt(desc.duration_s) + " s): nothing to write");
  auto run = ScenarioRunner::create(sc, log, desc.threads);
  if (!run) return run.error();

  // What determines the files (so --overwrite of the same run is checked
  // against nothing else; simulate has no resume).
  ordered_json head{{"generator", "marea simulate"},
                    {"version", version_string()},
                    {"scenario", ordered_json::parse(scenario_json(sc))},
                    {"source", sc.source},
                    {"duration_s", desc.duration_s},
                    {"time_step_s", run->field().desc().time_step_s}};
  static constexpr detail::StagingLayout kLayout{.what = "simulate",
                                                 .noun = "simulation",
                                                 .staging = ".simulate-partial",
                                                 .manifest = "simulate.json",
                                                 .is_unit_file = is_simulate_file_name};
  auto staging = detail::BakeStaging::open(desc.out_dir, head.dump(2), desc.overwrite, false, log, kLayout);
  if (!staging) return staging.error();

  const double dt = run->field().desc().time_step_s;
  const int64_t total = steps_until(desc.duration_s, dt);
  std::vector<BakeFile> files;
  ordered_json snapshots = ordered_json::array();
  // bodies.csv: every body at t = k / sample_hz up to the duration, taken
  // between the snapshots in time order.
  std::string csv;
  int64_t next_sample = 0;
  const double hz = sc.output.sample_hz;
  auto sample_until = [&](double t_end) -> Result<void> {
    if (run->bodies() == nullptr) return {};
    for (; static_cast<double>(next_sample) / hz <= t_end + 1e-9; ++next_sample) {
      const double ts = static_cast<double>(next_sample) / hz;
      const int64_t before = run->field().steps();
      auto ok = run->advance_to(ts, [&](int64_t done, int64_t) {
        return desc.progress ? desc.progress(before + done, total) : true;
      });
      if (!ok) return ok;
      detail::append_bodies_csv(*run->bodies(), run->field().time_s(), csv);
    }
    return {};
  };
  if (run->bodies() != nullptr) csv = detail::kBodiesCsvHeader;
  for (size_t i = 0; i < times.size(); ++i) {
    if (auto ok = sample_until(times[i]); !ok) return ok.error();
    const int64_t before = run->field().steps();
    auto ok = run->advance_to(
        times[i], [&](int64_t done, int64_t) { return desc.progress ? desc.progress(before + done, total) : true; });
    if (!ok) return ok.error();
    const WaveField& f = run->field();
    const WaveWindow w = f.window();
    const size_t n = static_cast<size_t>(w.resolution);
    const std::array<size_t, 2> shape{n, n};
    SimulateSnapshot snap{.file = snapshot_name(i),
                          .t_s = times[i],
                          .field_time_s = f.time_s(),
                          .steps = f.steps(),
                          .origin_x_m = w.origin_x_m,
                          .origin_z_m = w.origin_z_m,
                          .texel_m = w.texel_m,
                          .resolution = w.resolution};
    auto bytes = detail::encode_npy(snap.file, f.fields().height.data(), shape, log);
    if (!bytes) return bytes.error();
    auto file = staging->write(snap.file, *bytes);
    if (!file) return file.error();
    files.push_back(*file);
    snapshots.push_back({{"file", snap.file},
                         {"t_s", snap.t_s},
                         {"field_time_s", snap.field_time_s},
                         {"steps", snap.steps},
                         {"origin_m", {snap.origin_x_m, snap.origin_z_m}},
                         {"texel_m", snap.texel_m},
                         {"resolution", snap.resolution}});
    summary.snapshots.push_back(snap);
  }
  // The rest of the duration (the bodies' samples, and the run is the run
  // asked for: its progress reaches the end).
  if (auto ok = sample_until(desc.duration_s); !ok) return ok.error();
  if (run->bodies() != nullptr) {
    auto file = staging->write("bodies.csv", std::vector<uint8_t>(csv.begin(), csv.end()));
    if (!file) return file.error();
    files.push_back(*file);
  }
  if (auto ok = run->advance_to(desc.duration_s,
                                [&, before = run->field().steps()](int64_t done, int64_t) {
                                  return desc.progress ? desc.progress(before + done, total) : true;
                                });
      !ok)
    return ok.error();

  ordered_json manifest = head;
  manifest["snapshots"] = snapshots;
  if (auto ok = staging->commit(files, manifest); !ok) return ok.error();
  return summary;
}

}  // namespace marea
