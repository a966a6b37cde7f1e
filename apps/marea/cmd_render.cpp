// marea render -- a headless render of the lake scene to a PNG (EGL,
// surfaceless; Mesa llvmpipe where there is no GPU). Deterministic: the
// same arguments give the same image on the same machine.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <span>
#include <tuple>
#include <utility>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/planar_reflection.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/texture.hpp"
#include "marea/gl/body_meshes.hpp"
#include "marea/gl/gust_layer.hpp"
#include "marea/gl/wave_layer.hpp"
#include "marea/output_file.hpp"
#include "marea/ocean_presets.hpp"
#include "marea/scenario.hpp"
#include "headless_session.hpp"
#include "render_ocean.hpp"
#include "render_options.hpp"
#include "scenario_render.hpp"
#include "sea_overrides.hpp"
#include "spectrum_options.hpp"

namespace marea::app {
namespace {

struct RenderArgs {
  std::string scene = "lake";
  std::string out = "marea.png";
  std::string size = "960x540";
  double time_s = 0.0;
  float sun_elevation_deg = 18.0f;
  float sun_azimuth_deg = 200.0f;
  float turbidity = 2.5f;
  float exposure = 1.0f;
  float ior = 1.333f;
  std::string fresnel = "schlick";
  std::string reflection = "dynamic";
  float planar_scale = 0.5f;  // --planar-scale: the planar capture's size per side, of the image's
  float ripple = 0.6f;
  std::string env;
  std::string shaders;
  std::string camera;   // "x,y,z"
  std::string look_at;  // "x,y,z"
  float fov_deg = 55.0f;
  bool verbose = false;
  // --scene ocean (render_ocean.hpp); the sun options override the time of day only when given.
  std::string preset = "beaufort6";
  std::string time_of_day = "noon";
  int resolution = 256;
  std::string sim = "auto";
  bool wireframe = false;
  bool strict = false;
  bool follow_symlinks = false;
  std::string scenario;  // --scenario FILE: its scene, sea and dynamic waves at --time
  // --scene ocean: the spectrum flags of bake and seastate, applied over the
  // preset where given (sea_overrides.hpp); `sea` holds their parsed values.
  SpectrumDesc sea = {};
  SpectrumFlags sea_names = {};
  CLI::App* sea_flags = nullptr;  // their option group
  // --scene ocean: render outputs beside the PNG (render_outputs.hpp).
  std::vector<std::string> aovs;
  std::string hdr;
  std::string dispersion = "off";  // --dispersion on|off: refraction per RGB channel (docs/optics.md)
  std::string sky = "physical";    // --sky physical|preetham: the clear-sky model (marea/sky_model.hpp)
  std::string caustics = "on";  // --caustics on|off: the lake bed's caustics (marea/gl/caustics.hpp)
  CLI::Option *sun_elevation_opt = nullptr, *sun_azimuth_opt = nullptr, *turbidity_opt = nullptr,
              *exposure_opt = nullptr;
  // --water-turbidity: what the water holds (marea/water_optics.hpp); unset = the scene's default.
  float water_turbidity = 1.0f;
  CLI::Option* water_turbidity_opt = nullptr;
};

// What --scenario adds to a render: the dynamic waves at --time, and the
// scenario's sea and window (for the default camera).
struct ScenarioFrame {
  const Scenario* scenario = nullptr;
  const WaveField* waves = nullptr;
  std::span<const float> foam = {};  // the surface flow's wake and splash foam on the waves' texels
  const GustField* gusts = nullptr;
  const BodyWorld* bodies = nullptr;
  const Spray* spray = nullptr;  // the splashes' droplets in flight
};

// The default camera of a scenario render: above and south (+z) of the
// window's centre, looking down at it at about 27 degrees, most of the
// window in view.
std::pair<glm::vec3, glm::vec3> scenario_camera(const Scenario& sc) {
  const float s = static_cast<float>(sc.waves.window_m);
  const glm::vec3 centre(static_cast<float>(sc.waves.center_m[0]), 0.0f, static_cast<float>(sc.waves.center_m[1]));
  return {centre + glm::vec3(0.0f, 0.25f * s, 0.5f * s), centre};
}

// The preset's sea with the spectrum flags given (none: the preset as it is).
// Returns 2, naming the flag, when the result is not a valid spectrum.
int apply_sea_flags(const RenderArgs& a, OceanRenderArgs& o) {
  const std::string given = given_sea_flags(*a.sea_flags);
  if (given.empty()) return 0;
  const std::optional<SeaPreset> preset = find_sea_preset(o.preset);
  if (!preset) return 0;  // render_ocean() names the bad --preset
  OceanDesc d = preset->ocean_desc(o.resolution, o.cascades, o.seed);
  d.spectrum = override_spectrum(*a.sea_flags, d.spectrum);
  if (const Result<void> ok = validate(d.spectrum); !ok) {
    const char* flag = flag_for_spectrum_field(ok.error().message);
    std::fprintf(stderr, "marea render: %s: %s%s%s%s\n", ok.error().id.c_str(), ok.error().message.c_str(),
                 flag ? " (flag " : "", flag ? flag : "", flag ? ")" : "");
    return 2;
  }
  o.ocean = d;
  o.sea_label = std::string(preset->name) + " with " + given;
  return 0;
}

// --scene ocean: the same size, time, camera and Fresnel options, plus the presets.
int run_render_ocean(const RenderArgs& a, const ScenarioFrame& scenario = {}) {
  OceanRenderArgs o;
  o.strict = a.strict;
  o.output = {.follow_symlinks = a.follow_symlinks};
  o.preset = a.preset;
  o.time_of_day = a.time_of_day;
  o.out = a.out;
  const auto size = parse_size(a.size);
  if (!size) {
    std::fprintf(stderr, "marea render: --size '%s' must be WxH with both in 16..8192 (e.g. 960x540)\n",
                 a.size.c_str());
    return 2;
  }
  o.width = size->width;
  o.height = size->height;
  o.time_s = a.time_s;
  if (a.sun_elevation_opt->count()) o.sun_elevation_deg = a.sun_elevation_deg;
  if (a.sun_azimuth_opt->count()) o.sun_azimuth_deg = a.sun_azimuth_deg;
  if (a.turbidity_opt->count()) o.turbidity = a.turbidity;
  if (a.exposure_opt->count()) o.exposure = a.exposure;
  if (a.water_turbidity_opt->count()) o.water_turbidity = a.water_turbidity;
  o.fresnel = a.fresnel;
  o.dispersion = a.dispersion == "on";
  o.caustics = a.caustics == "on";  // the bed's, where --depth <= 30 m
  o.sky = sky_kind_from_string(a.sky).value_or(SkyKind::physical);
  if (!a.camera.empty()) {
    o.camera = parse_vec3(a.camera);
    if (!o.camera) {
      std::fprintf(stderr, "marea render: --camera '%s' must be x,y,z in metres\n", a.camera.c_str());
      return 2;
    }
  }
  if (!a.look_at.empty()) {
    o.look_at = parse_vec3(a.look_at);
    if (!o.look_at) {
      std::fprintf(stderr, "marea render: --look-at '%s' must be x,y,z in metres\n", a.look_at.c_str());
      return 2;
    }
  }
  o.fov_deg = a.fov_deg;
  o.resolution = a.resolution;
  o.sim_path = a.sim;
  o.wireframe = a.wireframe;
  o.shaders = a.shaders;
  o.verbose = a.verbose;
  if (int rc = apply_sea_flags(a, o)) return rc;
  o.outputs = {.aovs = a.aovs, .hdr = a.hdr};
  if (a.reflection == "planar") o.planar_scale = a.planar_scale;
  if (const Scenario* sc = scenario.scenario) {
    o.waves = scenario.waves;
    o.foam = scenario.foam;
    o.gusts = scenario.gusts;
    o.bodies = scenario.bodies;
    o.spray = scenario.spray;
    o.scenario = sc->source;
    if (sc->water.sea == ScenarioSeaKind::still) o.sim_path = "flat";  // no FFT waves
    o.sea_label = sc->water.sea == ScenarioSeaKind::still    ? "(still sea)"
                  : sc->water.sea == ScenarioSeaKind::preset ? sc->water.sea_preset
                                                             : "(scenario's spectrum)";
    if (sc->water.sea == ScenarioSeaKind::preset) o.preset = sc->water.sea_preset;
    // The sea the scenario's bodies float on (ScenarioRunner::ocean()) at this render's resolution.
    o.ocean = scenario_ocean_desc(*sc, o.resolution, o.cascades, o.seed);
    if (!o.camera && !o.look_at) std::tie(o.camera, o.look_at) = scenario_camera(*sc);
  }
  return render_ocean(o);
}

// Exit 3 naming the path and the reason when `out` cannot be written: checked
// before any work, so a long render does not fail at its end.
int check_out(const std::string& out, const OutputOptions& options) {
  const Logger log([](const LogMessage& m) {
    std::fprintf(stderr, "marea render: %.*s\n", static_cast<int>(m.text.size()), m.text.data());
  });
  return check_output_path(out, options, log) ? 0 : 3;
}

int run_render_scene(const RenderArgs& a, const CLI::App& cmd, const ScenarioFrame& scenario);

// The sea flags shape only the ocean scene's own preset sea.
int reject_sea_flags(const RenderArgs& a, const std::string& scene) {
  const std::string given = given_sea_flags(*a.sea_flags);
  if (given.empty()) return 0;
  std::fprintf(stderr, "marea render: %s does not apply to --scene %s (the sea flags shape the ocean's preset)\n",
               given.c_str(), scene.c_str());
  return 2;
}

// --scenario FILE: load it, run its dynamic waves from 0 to --time with the
// fixed step (as `marea simulate` does), then render its scene with them.
int run_render_scenario(const RenderArgs& a, const CLI::App& cmd) {
  const Logger log([](const LogMessage& m) {
    std::fprintf(stderr, "marea render: %.*s\n", static_cast<int>(m.text.size()), m.text.data());
  });
  if (int rc = reject_flags_for_scene(cmd, "from --scenario", {"--preset", "--sim"})) return rc;
  if (int rc = reject_sea_flags(a, "from --scenario")) return rc;
  if (!std::isfinite(a.time_s) || a.time_s < 0 || a.time_s > 1e7) {
    std::fprintf(stderr, "marea render: --time must be in [0, 1e7] s with --scenario, got %g\n", a.time_s);
    return 2;
  }
  Result<Scenario> sc = load_scenario(a.scenario, log);
  if (!sc) {
    std::fprintf(stderr, "marea render: --scenario: cannot use it (see above)\n");
    return 2;
  }
  RenderArgs b = a;
  b.scene = sc->water.scene == ScenarioScene::lake ? "lake" : "ocean";
  const CLI::Option* scene_opt = cmd.get_option_no_throw("--scene");
  if (scene_opt != nullptr && scene_opt->count() > 0 && a.scene != b.scene) {
    std::fprintf(stderr, "marea render: --scene %s contradicts the scenario '%s', whose scene is %s\n",
                 a.scene.c_str(), a.scenario.c_str(), b.scene.c_str());
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  // The same state for any thread count: waves, surface flow, gusts.
  Result<ScenarioRunner> runner = ScenarioRunner::create(*sc, log, 0);
  if (runner) {
    if (Result<void> ok = runner->advance_to(a.time_s); !ok) runner = ok.error();
  }
  if (!runner) {
    std::fprintf(stderr, "marea render: --scenario '%s' could not be simulated (see above)\n", a.scenario.c_str());
    return 2;
  }
  const WaveField& waves = runner->field();
  const int n = waves.window().resolution;
  std::vector<float> foam(static_cast<size_t>(n) * static_cast<size_t>(n), 0.0f);
  if (!runner->flow().resample_foam(waves.window(), foam)) foam.clear();
  std::printf("marea render: simulated scenario %s to t=%.4f s (%lld steps of %.5f s) in %.0f ms\n",
              a.scenario.c_str(), waves.time_s(), static_cast<long long>(waves.steps()), waves.desc().time_step_s,
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  return run_render_scene(b, cmd,
                          {.scenario = &*sc,
                           .waves = &waves,
                           .foam = foam,
                           .gusts = runner->gusts(),
                           .bodies = runner->bodies(),
                           .spray = runner->spray()});
}

int run_render(const RenderArgs& a, const CLI::App& cmd) {
  if (!a.scenario.empty()) return run_render_scenario(a, cmd);
  return run_render_scene(a, cmd, {});
}

int run_render_scene(const RenderArgs& a, const CLI::App& cmd, const ScenarioFrame& scenario) {
  // Flags of the other scene are errors, not silently ignored.
  if (a.scene == "ocean") {
    if (int rc = reject_flags_for_scene(cmd, a.scene, {"--env", "--ior", "--ripple"})) return rc;
    // The ocean takes one technique by name: planar (its own is the sky, or
    // the scene's cube map with bodies).
    const CLI::Option* refl = cmd.get_option_no_throw("--reflection");
    if (refl != nullptr && refl->count() > 0 && a.reflection != "planar") {
      std::fprintf(stderr, "marea render: --reflection %s is for --scene lake; the ocean takes only planar\n",
                   a.reflection.c_str());
      return 2;
    }
  } else if (int rc = reject_flags_for_scene(cmd, a.scene,
                                             {"--preset", "--time-of-day", "--resolution", "--sim", "--wireframe",
                                              "--aov", "--hdr"})) {
    return rc;
  } else if (int rc2 = reject_sea_flags(a, a.scene)) {
    return rc2;
  }
  if (const CLI::Option* scale = cmd.get_option_no_throw("--planar-scale");
      scale != nullptr && scale->count() > 0 && a.reflection != "planar") {
    std::fprintf(stderr, "marea render: --planar-scale needs --reflection planar\n");
    return 2;
  }
  const OutputOptions output{.follow_symlinks = a.follow_symlinks};
  if (int rc = check_out(a.out, output)) return rc;
  if (a.scene == "ocean") {
    for (const std::string& path : output_paths({.aovs = a.aovs, .hdr = a.hdr}, a.out))
      if (int rc = check_out(path, output)) return rc;
    return run_render_ocean(a, scenario);
  }
  const auto t0 = std::chrono::steady_clock::now();
  // Validate what the parser could not.
  const auto size = parse_size(a.size);
  if (!size) {
    std::fprintf(stderr, "marea render: --size '%s' must be WxH with both in 16..8192 (e.g. 960x540)\n",
                 a.size.c_str());
    return 2;
  }
  if (!std::isfinite(a.time_s)) {
    std::fprintf(stderr, "marea render: --time must be a finite number of seconds\n");
    return 2;
  }
  Camera camera;
  if (scenario.scenario != nullptr && a.camera.empty() && a.look_at.empty()) {
    const auto [eye, centre] = scenario_camera(*scenario.scenario);
    camera = Camera::look_at(eye, centre, a.fov_deg);
  }
  if (!a.camera.empty()) {
    const auto p = parse_vec3(a.camera);
    if (!p) {
      std::fprintf(stderr, "marea render: --camera '%s' must be x,y,z in metres\n", a.camera.c_str());
      return 2;
    }
    camera.position = *p;
  }
  if (!a.look_at.empty()) {
    const auto p = parse_vec3(a.look_at);
    if (!p || *p == camera.position) {
      std::fprintf(stderr, "marea render: --look-at '%s' must be x,y,z in metres, away from the camera\n",
                   a.look_at.c_str());
      return 2;
    }
    camera = Camera::look_at(camera.position, *p, a.fov_deg);
  }
  camera.fov_y_deg = a.fov_deg;

  auto session = HeadlessSession::open({.width = size->width, .height = size->height, .shader_dir = a.shaders,
                                        .verbose = a.verbose, .always_show = {}});
  if (!session) return 1;
  const Logger& log = session->log();
  gl::LakeRenderer renderer(session->shaders(), log);
  if (!a.env.empty()) {
    // A bad environment falls back to the procedural sky, saying why.
    gl::Texture env = gl::Texture::load_environment(a.env, log);
    if (env.fallback()) {
      std::fprintf(stderr, "marea render: environment '%s' unusable (%s); using the procedural sky\n", a.env.c_str(),
                   env.error() ? env.error()->message.c_str() : "unknown reason");
    } else if (!renderer.set_environment(std::move(env))) {
      std::fprintf(stderr, "marea render: environment '%s' rejected; using the procedural sky\n", a.env.c_str());
    }
  }

  gl::LakeSettings s;
  s.sun_elevation_deg = a.sun_elevation_deg;
  s.sun_azimuth_deg = a.sun_azimuth_deg;
  s.turbidity = a.turbidity;
  s.exposure = a.exposure;
  s.ior = a.ior;
  s.fresnel = a.fresnel == "exact" ? gl::FresnelModel::exact : gl::FresnelModel::schlick;
  s.reflection =
      a.reflection == "static" ? gl::ReflectionMode::static_environment : gl::ReflectionMode::dynamic_cubemap;
  // --reflection planar: a technique of its own file, injected (marea/gl/planar_reflection.hpp).
  if (a.reflection == "planar")
    renderer.set_reflection_technique(
        std::make_shared<gl::PlanarReflection>(gl::PlanarReflectionDesc{.resolution_scale = a.planar_scale}));
  s.ripple_strength = a.ripple;
  s.dispersion = a.dispersion == "on";
  s.sky = sky_kind_from_string(a.sky).value_or(SkyKind::physical);
  s.caustics = a.caustics == "on";
  if (a.water_turbidity_opt->count()) s.water_turbidity = a.water_turbidity;

  gl::BodyMeshes bodies(session->shaders(), log);  // the scenario's floating bodies, in view and reflected
  if (scenario.bodies != nullptr) {
    if (scenario.spray != nullptr)
      bodies.update(*scenario.bodies, scenario.spray->droplets(), scenario.spray->desc().droplet_radius_m);
    else
      bodies.update(*scenario.bodies);
    renderer.set_scene_hook([&bodies](const gl::ScenePassRequest& r) { bodies.draw(r); },
                            gl::SceneHookPasses::captures_and_main);
  }
  gl::WaveLayer waves({.log = log});  // the scenario's dynamic waves and their foam on the lake
  gl::GustLayer gusts;
  if (scenario.waves != nullptr) {
    waves.upload(*scenario.waves, scenario.foam);
    renderer.set_surface_layers({waves.layer()});
    if (scenario.gusts != nullptr &&
        gusts.upload(*scenario.gusts, scenario_gust_grid(scenario.waves->window()), a.time_s))
      renderer.set_gusts(gusts.gusts());
  }

  session->bind_target();
  const gl::FrameStats st = renderer.render(camera, s, a.time_s,
                                            {.viewport = {0, 0, size->width, size->height}, .clear = gl::ClearMode::all});
  if (!session->write_png(a.out, output)) return 3;  // reading back waits for the GPU
  const double render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "marea render: wrote %s (%dx%d, scene %s%s%s, t=%.3f s, sun %.1f/%.1f deg, ior %.3f, %s Fresnel, %s "
      "reflection, ripple %.2f, caustics %s%s%s) in %.0f ms (frame submit %.1f ms)\n",
      a.out.c_str(), size->width, size->height, a.scene.c_str(), scenario.scenario ? ", scenario " : "",
      scenario.scenario ? a.scenario.c_str() : "", a.time_s, static_cast<double>(s.sun_elevation_deg),
      static_cast<double>(s.sun_azimuth_deg), static_cast<double>(s.ior), gl::to_string(s.fresnel),
      renderer.reflection_technique() ? renderer.reflection_technique()->name() : gl::to_string(s.reflection),
      static_cast<double>(s.ripple_strength), st.caustics ? "drawn" : "off",
      renderer.has_user_environment() ? ", user environment" : "", s.dispersion ? ", dispersion" : "", render_ms,
      st.cpu_ms);
  if (st.water_ms >= 0)
    std::printf("marea render: passes (GPU ms): caustics %.1f, reflection %.1f, scene %.1f, water %.1f\n",
                st.caustics_ms, st.reflection_ms, st.scene_ms, st.water_ms);
  if (!renderer.shaders_ok()) std::fprintf(stderr, "marea render: some shaders fell back (see the log above)\n");
  if (a.strict && session->warned()) {
    std::fprintf(stderr, "marea render: --strict: finished with a fallback or warning (see above)\n");
    return 4;
  }
  return 0;
}

}  // namespace

void register_render(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = root.add_subcommand("render", "Render the lake or the ocean scene headless (EGL) to a PNG");
  cmd->add_option("--scene", args->scene, "Scene to render")
      ->check(CLI::IsMember({"lake", "ocean"}))
      ->capture_default_str();
  cmd->add_option("--out,-o", args->out, "Output PNG path")->capture_default_str();
  cmd->add_option("--size", args->size, "Image size WxH, 16..8192 each")->capture_default_str();
  cmd->add_option("--time,-t", args->time_s, "Time in seconds (drives the ripples)")->capture_default_str();
  args->sun_elevation_opt =
      cmd->add_option("--sun-elevation", args->sun_elevation_deg, "Sun elevation above the horizon, degrees")
          ->check(CLI::Range(-10.0f, 90.0f))
          ->capture_default_str();
  args->sun_azimuth_opt =
      cmd->add_option("--sun-azimuth", args->sun_azimuth_deg, "Sun azimuth, degrees clockwise from north (-Z)")
          ->check(CLI::Range(-360.0f, 720.0f))
          ->capture_default_str();
  args->turbidity_opt = cmd->add_option("--turbidity", args->turbidity, "Atmospheric turbidity (Preetham), 1.7..10")
                            ->check(CLI::Range(1.7f, 10.0f))
                            ->capture_default_str();
  args->exposure_opt = cmd->add_option("--exposure", args->exposure, "Exposure multiplier, 0.01..100")
                           ->check(CLI::Range(0.01f, 100.0f))
                           ->capture_default_str();
  cmd->add_option("--ior", args->ior, "Refractive index of the water, 1..3")
      ->check(CLI::Range(1.0f, 3.0f))
      ->capture_default_str();
  cmd->add_option("--fresnel", args->fresnel, "Fresnel model")
      ->check(CLI::IsMember({"schlick", "exact"}))
      ->capture_default_str();
  cmd->add_option("--reflection", args->reflection, "Reflection technique")
      ->check(CLI::IsMember({"dynamic", "static", "planar"}))
      ->capture_default_str();
  cmd->add_option("--planar-scale", args->planar_scale,
                  "With --reflection planar: the mirrored capture's size per side, as a fraction of the image's")
      ->check(CLI::Range(0.25f, 1.0f))
      ->capture_default_str();
  cmd->add_option("--ripple", args->ripple, "Ripple strength, 0 (mirror)..4")
      ->check(CLI::Range(0.0f, 4.0f))
      ->capture_default_str();
  cmd->add_option("--caustics", args->caustics, "Caustics on the lake bed (sunlight focused by the ripples) and on a shallow sea's bed (--scene ocean, --depth <= 30)")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  // The water's own optics, lake and ocean (docs/optics.md).
  args->water_turbidity_opt =
      cmd->add_option("--water-turbidity", args->water_turbidity,
                      "What the water holds besides itself: 0 = pure water, 1 = a clear lake, 10 = murky "
                      "(default: lake 1, ocean 0.1)")
          ->check(CLI::Range(0.0f, 10.0f));
  cmd->add_option("--env", args->env,
                  "Environment replacing the procedural sky: equirect panorama (.hdr/.png/...) or a folder of six "
                  "faces px nx py ny pz nz");
  cmd->add_option("--shaders", args->shaders, "Directory overriding the embedded shaders");
  cmd->add_option("--camera", args->camera, "Camera position x,y,z in metres (default 0,3,76)");
  cmd->add_option("--look-at", args->look_at, "Point the camera looks at, x,y,z in metres");
  cmd->add_option("--fov", args->fov_deg, "Vertical field of view, degrees")
      ->check(CLI::Range(5.0f, 150.0f))
      ->capture_default_str();
  cmd->add_option("--preset", args->preset, "Ocean sea state: calm, beaufort4, beaufort6, beaufort8, still (no waves: a mirror, for optics checks)")
      ->capture_default_str();
  cmd->add_option("--time-of-day", args->time_of_day, "Ocean sky: sunrise, noon, sunset, overcast")
      ->capture_default_str();
  cmd->add_option("--resolution", args->resolution, "Ocean cascade texels per side (power of two, 16..2048)")
      ->capture_default_str();
  args->sea_flags = cmd->add_option_group(
      "Sea", "--scene ocean: the spectrum flags of bake and seastate; given ones override the --preset's fields");
  add_spectrum_flags(*args->sea_flags, args->sea, args->sea_names);
  // Their defaults are the preset's here, not bake's: --help shows none.
  for (CLI::Option* opt : args->sea_flags->get_options()) opt->default_str("");
  cmd->add_option("--sim", args->sim, "Ocean simulation path: auto, gpu, cpu, flat")->capture_default_str();
  cmd->add_option("--scenario", args->scenario,
                  "Scenario JSON (docs/interaction.md): render its scene with its dynamic waves at --time, simulated "
                  "from 0 with the fixed step");
  cmd->add_option("--aov", args->aovs,
                  "Ocean: render outputs written as float EXR beside --out (sea.png -> sea.foam.exr, ...): any of "
                  "foam, height, normal, depth, comma-separated (docs/outputs.md)")
      ->delimiter(',');
  cmd->add_option("--hdr", args->hdr,
                  "Ocean: also write the linear radiance (times the exposure, before the tone curve) to this EXR");
  // The clear sky's model (docs/ocean_rendering.md, "Physically based sky").
  cmd->add_option("--sky", args->sky,
                  "Clear-sky model: physical (Rayleigh, Mie and ozone through the atmosphere, Hillaire 2020) or "
                  "preetham (Preetham et al. 1999's analytic fit)")
      ->check(CLI::IsMember({"physical", "preetham"}))
      ->capture_default_str();
  // The dispersion of light (docs/optics.md, "Under the water and dispersion").
  cmd->add_option("--dispersion", args->dispersion,
                  "Refraction per RGB channel with water's measured n(lambda) (Quan & Fry 1995): the coloured rim "
                  "of Snell's window seen from below")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  cmd->add_flag("--wireframe", args->wireframe, "Ocean: draw the LOD mesh's edges over the surface");
  cmd->add_flag("--verbose,-v", args->verbose, "Also print debug messages");
  cmd->add_flag("--strict", args->strict,
                "Exit 4 after rendering when anything fell back (a bad --env or shader file) or warned");
  cmd->add_flag("--follow-symlinks", args->follow_symlinks,
                "Write through a symbolic link at --out (default: refuse it)");
  cmd->callback([args, cmd, &exit_code] { exit_code = run_render(*args, *cmd); });
}

}  // namespace marea::app
