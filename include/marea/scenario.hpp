// marea/scenario.hpp -- scenarios: a JSON file that says what happens to the
// water (the scene, the sea, the dynamic-wave window, stones and moving
// disturbances, when to take snapshots), a GL-free runner that plays it on a
// marea::WaveField and a marea::SurfaceFlow, and simulate(), which writes the
// snapshots to a directory (what `marea simulate` runs).
//
// What it does NOT do: no rendering (a renderer runs the scenario to its
// time with run_scenario() and draws the field), no FFT ocean (the "sea" is
// parsed, validated and echoed for the renderer; the snapshots hold the
// dynamic waves only). The wind drives the surface flow's drift current,
// which carries the waves (its window mean, WaveField::set_current); gusts
// ("wind": {"gusts": true}) are a GustField the runner exposes (gusts())
// for a renderer's roughness: they do not change the dynamic waves or the
// snapshots.
//
// The format (docs/interaction.md, "Scenarios", has every key, its default
// and its range):
//   {"water": {"scene": "ocean", "sea": "still", "depth_m": 1000, "density_kgm3": 1025},
//    "waves": {"window_m": 256, "resolution": 512, "center_m": [0, 0]},
//    "wind": {"speed_mps": 0, "direction_deg": 0, "gusts": false,
//             "gust_strength": 0.3, "gust_size_m": 40, "gust_seed": 1},
//    "disturbances": [
//      {"type": "impulse", "t_s": 0, "position_m": [0, 0], "radius_m": 0.5, "strength_m": 0.2},
//      {"type": "moving", "t_s": 0, "duration_s": 25, "position_m": [-60, 0],
//       "velocity_mps": [3, 0], "radius_m": 0.6, "strength_m": 0.05}],
//    "output": {"snapshots_s": [4.0, 8.0], "sample_hz": 60}}
// Positions are world (x, z) metres, y up, still water at y = 0; directions
// are compass azimuths (marea/azimuth.hpp). Every key is optional (a default
// each) except a disturbance's "type", "position_m" and a moving one's
// "velocity_mps"; an unknown key is an error.
//
// Usage:
//   auto sc = marea::load_scenario("examples/scenarios/stone.json", log);
//   if (!sc) return;                                    // sc.error().message names the JSON path
//   auto field = marea::run_scenario(*sc, 8.0, log);    // the WaveField at t = 8 s (Result<WaveField>)
//   // or step by step (a viewer):
//   auto run = marea::ScenarioRunner::create(*sc, log);
//   run->advance_to(t_s);  const marea::WaveField& f = run->field();
//
// Errors: Result<> values, logged: "scenario.bad_file" (cannot be read),
// "scenario.bad_json" (not JSON: the parser's position), "scenario.invalid"
// ("<file>: <json.path>: <reason>", e.g. "s.json: disturbances[1].radius_m:
// must be > 0, got -2"), "scenario.bad_time"; simulate() adds the bake
// staging's "bake.output_dir", "bake.not_empty", "bake.write_failed" and
// "output.*". Nothing throws or prints.
//
// Thread safety: parse/load/validate are pure. A ScenarioRunner is not safe
// to modify from two threads. Results are bit-identical for any thread
// count and any caller step.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "marea/bodies.hpp"
#include "marea/gusts.hpp"
#include "marea/log.hpp"
#include "marea/ocean.hpp"
#include "marea/result.hpp"
#include "marea/spectrum.hpp"
#include "marea/spray.hpp"
#include "marea/surface_flow.hpp"
#include "marea/terrain.hpp"
#include "marea/waves.hpp"

namespace marea {

enum class ScenarioScene { ocean, lake };
enum class ScenarioSeaKind { still, preset, spectrum };

struct ScenarioWater {
  ScenarioScene scene = ScenarioScene::ocean;  // "ocean" | "lake"
  // "sea": "still" (no FFT waves), a preset name (marea/ocean_presets.hpp:
  // calm, beaufort4, beaufort6, beaufort8), or a spectrum object whose keys
  // are SpectrumDesc's fields as bake.json writes them ("type",
  // "wind_speed_mps", "fetch_km", ..., "swell": {...}); its depth_m
  // defaults to water.depth_m. The lake takes "still" only.
  ScenarioSeaKind sea = ScenarioSeaKind::still;
  std::string sea_preset = {};  // the preset's name when sea == preset
  SpectrumDesc spectrum = {};   // the sea when preset or spectrum (the preset's filled in)
  // Ocean: the depth everywhere, (0, 11000] m. Lake: not allowed in the
  // file (the depth is the lake terrain's, see scenario_lake_basin()).
  double depth_m = 1000.0;
  double density_kgm3 = 1025.0;  // (0, 1e5]; default 1025 (sea water) on the ocean, 1000 on the lake
};

struct ScenarioWaves {
  double window_m = 256.0;                      // side of the WaveField window, [1e-3, 1e5] m
  int resolution = 512;                         // power of two, 16..2048
  std::array<double, 2> center_m = {0.0, 0.0};  // world (x, z) of the window's centre
  double time_step_s = 1.0 / 120.0;             // "time_step_s": the field's fixed step, (0, 1] s
};

struct ScenarioWind {
  double speed_mps = 0.0;      // U10, [0, 75] m/s: drives the surface flow's drift current (3 % of U10)
  double direction_deg = 0.0;  // compass azimuth it blows toward, finite
  bool gusts = false;          // a GustField (marea/gusts.hpp) at this wind: ScenarioRunner::gusts()
  double gust_strength = 0.3;  // "gust_strength": F - 1 at a patch's peak, [0, 3]
  double gust_size_m = 40.0;   // "gust_size_m": a patch's diameter, [0.1, 1e5] m
  uint64_t gust_seed = 1;      // "gust_seed": whole number in [0, 2^53]
};

enum class DisturbanceType { impulse, moving };

struct ScenarioDisturbance {
  DisturbanceType type = DisturbanceType::impulse;
  double t_s = 0.0;                                             // impulse: when; moving: start; [0, 1e7] s
  double duration_s = std::numeric_limits<double>::infinity();  // moving only, > 0; default: to the end
  std::array<double, 2> position_m = {0, 0};                    // world (x, z) at t_s (required)
  std::array<double, 2> velocity_mps = {0, 0};                  // moving only (required), |v| <= 1000
  double radius_m = 0.5;                                        // (0, window_m / 4]
  double strength_m = 0.1;                                      // |.| <= 100, != 0; default 0.1 impulse, 0.05 moving
};

// A floating body ("bodies": [...], docs/bodies.md). Positions are the
// centre of mass, world metres; rotation_deg about the world x, then y,
// then z axes.
struct ScenarioBody {
  std::string name = {};                      // "name": required, unique
  BodyShape shape = BodyShape::box;           // "shape": box | sphere | cylinder | capsule | boat | mesh
  std::array<double, 3> size_m = {1, 1, 1};   // box: full extents
  double radius_m = 0.5;                      // sphere, cylinder, capsule
  double height_m = 1.0;                      // cylinder, capsule (straight part)
  double length_m = 6.0;                      // boat
  std::string mesh = {};                      // "mesh": an OBJ file, relative to the scenario's directory
  double density_kgm3 = 0;                    // one of density_kgm3 / mass_kg
  double mass_kg = 0;
  std::array<double, 3> position_m = {0, 0, 0};   // required
  std::array<double, 3> rotation_deg = {0, 0, 0};
  std::array<double, 3> velocity_mps = {0, 0, 0};
  BodyMotion motion = BodyMotion::free;       // "motion": "free" | "prescribed"
  double thrust_N = 0;                        // "thrust_N": a boat's thrust (BodyControls), [-1e7, 1e7] N
  double rudder_deg = 0;                      // "rudder_deg": its rudder, [-90, 90]; + turns to starboard
};

struct ScenarioOutput {
  std::vector<double> snapshots_s = {};  // strictly increasing, each in [0, 1e7] s
  double sample_hz = 60.0;               // caller rate of a viewer/renderer, (0, 1e4]; does not change the result
};

struct Scenario {
  std::string source = {};  // the file name (or what parse_scenario was given), for messages
  ScenarioWater water = {};
  ScenarioWaves waves = {};
  ScenarioWind wind = {};
  std::vector<ScenarioDisturbance> disturbances = {};
  std::vector<ScenarioBody> bodies = {};
  ScenarioOutput output = {};
};

// Parses and validates a scenario; `source` names it in messages.
// @errors "scenario.bad_json", "scenario.invalid". @thread_safety any thread.
Result<Scenario> parse_scenario(const std::string& text, const std::string& source, const Logger& log = {});
// Reads `path` and parses it. @errors "scenario.bad_file" and parse_scenario's.
Result<Scenario> load_scenario(const std::string& path, const Logger& log = {});
// The canonical JSON of a scenario (every key, defaults filled in), as
// simulate.json echoes it; parse_scenario of it gives the same Scenario.
std::string scenario_json(const Scenario& scenario);

// The lake scene's world, as the renderer builds it (marea::gl::LakeRenderer
// with its default LakeSceneDesc): the basin, and the objects standing in
// the water as obstacles (ten jetty posts, r = 0.22 m; the rock as a
// cylinder of its waterline's equal-area radius). The buoy floats: not an
// obstacle.
LakeBasinDesc scenario_lake_basin();
std::vector<WaveObstacle> scenario_lake_obstacles();

// The WaveFieldDesc a scenario runs with (ocean: depth_m everywhere; lake:
// depth = -terrain height, dry land masked, depth bands 0.5, 2, 6 m).
WaveFieldDesc scenario_wave_field_desc(const Scenario& scenario, unsigned threads = 1);

// The SurfaceFlowDesc a scenario runs with: the wave window (same size and
// centre) at half the waves' resolution, clamped to [16, 128] (a 128^2 step
// costs under 1 ms of one core, a 256^2 one about 3 ms: bench/); the wind's
// speed and azimuth drive the drift current; foam decays as whitecaps in
// fresh water on the lake (2.54 s) and salt water on the ocean (3.85 s,
// Monahan 1971). The flow ignores the lake's shores (it is periodic in its
// window).
SurfaceFlowDesc scenario_flow_desc(const Scenario& scenario, unsigned threads = 1);

// The FFT sea of a scenario whose "sea" is a preset or a spectrum, as
// `marea render --scenario` draws it by default: the preset's OceanDesc
// (marea/ocean_presets.hpp) at this resolution, cascade count and seed; a
// spectrum object replaces beaufort6's spectrum. nullopt for "still".
std::optional<OceanDesc> scenario_ocean_desc(const Scenario& scenario, int resolution = 256, int cascades = 4,
                                             uint64_t seed = 7, unsigned threads = 1);

// Plays a scenario on a WaveField and a SurfaceFlow with their fixed steps,
// from t = 0. The moving disturbances drag the flow and make wake foam, the
// impulses make splash foam; every kScenarioCouplingS of field time (fixed
// times, so the result does not depend on how advance_to is called) the
// flow is brought to the field's time and its window mean becomes the
// waves' current, and the field's breaking crests (marea/wave_foam.hpp,
// default WaveFoamDesc) become the flow's foam production until the next.
inline constexpr double kScenarioCouplingS = 0.25;
// A body entering the water faster than this (downward) splashes
// (ScenarioRunner::splashes()).
inline constexpr double kSplashSpeed_mps = 1.0;
struct ScenarioSplash {
  double t_s = 0;          // field time of the step it entered the water
  BodyId body = 0;
  double x_m = 0, z_m = 0; // where (the body's centre)
  double radius_m = 0;     // the foam's radius: the body's bounding radius
  double speed_mps = 0;    // its downward speed then
};
class ScenarioRunner {
 public:
  // Builds the field and the flow and schedules every disturbance.
  // @errors "waves.*", "fft.bad_size". @thread_safety any thread.
  static Result<ScenarioRunner> create(const Scenario& scenario, const Logger& log = {}, unsigned threads = 1);
  // Runs the internal steps up to the last one ending at or before t_s
  // (steps = floor(t_s / dt + 1e-9)); fields() are then those of time
  // field().time_s(). `progress(steps done, steps to run)` is called about
  // every 1 % of the steps; returning false stops ("scenario.cancelled").
  // @errors "scenario.bad_time" (t_s earlier than now, or not finite).
  Result<void> advance_to(double t_s, const std::function<bool(int64_t, int64_t)>& progress = {});
  const WaveField& field() const { return field_; }
  WaveField& field() { return field_; }
  // The surface flow, at the field's time (to within one flow step).
  const SurfaceFlow& flow() const { return flow_; }
  SurfaceFlow& flow() { return flow_; }
  const Scenario& scenario() const { return scenario_; }
  // The wind's gusts (marea/gusts.hpp) when "wind.gusts" is true, at the
  // scenario's wind speed and direction; nullptr otherwise. The field is a
  // function of (x, z, t): sample it at field().time_s().
  const GustField* gusts() const { return gusts_ ? &*gusts_ : nullptr; }
  // The scenario's floating bodies (docs/bodies.md), stepped with the waves
  // (two internal steps per wave step, on the FFT sea (ocean()) plus the
  // dynamic waves) and making waves in them (BodyWaveCoupling: rings,
  // wakes); nullptr when the scenario has none.
  const BodyWorld* bodies() const { return bodies_ ? &*bodies_ : nullptr; }
  // The FFT sea the bodies float on (scenario_ocean_desc), kept at the
  // field's time; only when the scenario has bodies and a sea that is not
  // "still" (nullptr otherwise). The snapshots never hold it.
  const Ocean* ocean() const { return ocean_ ? &*ocean_ : nullptr; }
  // The splashes so far: each body that entered the water (its submerged
  // volume 0, then > 0) falling faster than kSplashSpeed_mps; each put foam
  // on flow() at its point (docs/bodies.md, "Stones: splashes").
  const std::vector<ScenarioSplash>& splashes() const { return splashes_; }
  // The splashes' spray (marea/spray.hpp): droplets launched at each
  // splash, flown with the bodies' steps, gone when they fall back; nullptr
  // when the scenario has no bodies.
  const Spray* spray() const { return spray_ ? &*spray_ : nullptr; }

 private:
  ScenarioRunner(Scenario s, WaveField f, SurfaceFlow flow, Logger log)
      : scenario_(std::move(s)), field_(std::move(f)), flow_(std::move(flow)), log_(std::move(log)) {}
  void flow_to_field_time();
  void splash_on_impact();
  Scenario scenario_;
  WaveField field_;
  SurfaceFlow flow_;
  Logger log_;
  std::optional<GustField> gusts_ = {};
  std::optional<BodyWorld> bodies_ = {};
  BodyWaveCoupling coupling_ = {};
  // The bodies' own waves alone (same desc as field_, stepped with it):
  // taken away from what the bodies feel (BodyWaveCoupling).
  std::optional<WaveField> radiated_ = {};
  std::optional<Ocean> ocean_ = {};
  std::map<BodyId, double> last_submerged_ = {};  // m^3, after the last step
  std::vector<ScenarioSplash> splashes_ = {};
  std::optional<Spray> spray_ = {};
  // The waves' own foam (marea/wave_foam.hpp) on the flow's texels, 1/s:
  // computed from the field at each coupling time, held for the flow's
  // steps until the next one (fixed times: independent of the chunking).
  std::vector<float> wave_foam_rate_ = {};
  bool wave_foam_nonzero_ = false;
};

// The WaveField of `scenario` at t_s (run from 0 with the fixed step): what
// `render --scenario FILE --time T` draws. Errors as ScenarioRunner's.
Result<WaveField> run_scenario(const Scenario& scenario, double t_s, const Logger& log = {}, unsigned threads = 1);

// What `marea simulate` does. Layout of out_dir (a unit, as a bake is:
// staged in out_dir/.simulate-partial/, simulate.json written last):
//   simulate.json     {"generator", "version", "scenario" (scenario_json),
//                      "duration_s", "time_step_s", "snapshots": [{"file",
//                      "t_s", "field_time_s", "steps", "origin_m": [x, z],
//                      "texel_m", "resolution"}], "complete", "manifest"}
//   waves.NNNN.npy    snapshot NNNN: float32 (n, n), the dynamic-wave height
//                     (m), element [j][i] = texel (i, j), row j along +z
struct SimulateDesc {
  Scenario scenario = {};
  double duration_s = 0;     // finite, (0, 1e7]
  std::string out_dir = {};  // created if missing; empty unless overwrite
  bool overwrite = false;    // replace the simulation in out_dir (only the files its simulate.json lists)
  unsigned threads = 1;      // 0 = all cores; the files do not depend on it
  // (steps done, steps in all); returning false cancels ("scenario.cancelled").
  std::function<bool(int64_t, int64_t)> progress = {};
};

struct SimulateSnapshot {
  std::string file;         // "waves.0000.npy"
  double t_s = 0;           // requested time
  double field_time_s = 0;  // steps * time_step_s, the state's actual time (<= t_s, within one step)
  int64_t steps = 0;
  double origin_x_m = 0, origin_z_m = 0;  // world (x, z) of texel (0, 0)
  double texel_m = 0;
  int resolution = 0;
};

struct SimulateSummary {
  std::vector<SimulateSnapshot> snapshots;
  // Snapshot times of the scenario beyond duration_s: not written (each
  // also logged as the warning "scenario.snapshot_skipped").
  std::vector<double> skipped_s;
};

// Snapshots: the scenario's snapshots_s within [0, duration_s] (later ones
// are skipped with a warning; if every one is later it is an error), or,
// when snapshots_s is empty, one at duration_s.
// @errors "scenario.bad_time" (duration, or no snapshot within it),
//         "scenario.cancelled", the runner's, "bake.output_dir",
//         "bake.not_empty", "bake.write_failed", "output.*".
Result<SimulateSummary> simulate(const SimulateDesc& desc, const Logger& log = {});

}  // namespace marea
