// `marea render --scene ocean` (see render_ocean.hpp).
#include "render_ocean.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "headless_session.hpp"
#include "marea/camera.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/planar_reflection.hpp"
#include "marea/gl/ocean_simulation.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/body_meshes.hpp"
#include "marea/gl/gust_layer.hpp"
#include "marea/gl/wave_layer.hpp"
#include "scenario_render.hpp"
#include "marea/ocean_presets.hpp"

namespace marea::app {
namespace {

int bad(const char* what) {
  std::fprintf(stderr, "marea render --scene ocean: %s\n", what);
  return 2;
}

}  // namespace

int render_ocean(const OceanRenderArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  // Arguments the parser could not check.
  const std::optional<SeaPreset> sea = find_sea_preset(a.preset);
  if (!sea) return bad("--preset must be one of calm, beaufort4, beaufort6, beaufort8, still");
  const std::optional<TimeOfDayPreset> tod = find_time_of_day(a.time_of_day);
  if (!tod) return bad("--time-of-day must be one of sunrise, noon, sunset, overcast");
  if (a.width < 16 || a.height < 16 || a.width > 8192 || a.height > 8192)
    return bad("--size must be WxH with both in 16..8192");
  if (!std::isfinite(a.time_s) || std::abs(a.time_s) > 1e7) return bad("--time must be finite seconds, |t| <= 1e7");
  gl::OceanSimPath path = gl::OceanSimPath::automatic;
  if (a.sim_path == "gpu")
    path = gl::OceanSimPath::gpu_compute;
  else if (a.sim_path == "cpu")
    path = gl::OceanSimPath::cpu_upload;
  else if (a.sim_path == "flat")
    path = gl::OceanSimPath::flat;
  else if (a.sim_path != "auto")
    return bad("--sim must be auto, gpu, cpu or flat");
  if (const std::string why = check_aov_names(a.outputs.aovs); !why.empty()) return bad(why.c_str());
  OceanMeshDesc mesh;
  mesh.ring_half_cells = a.mesh_half_cells;
  if (const Result<void> ok = validate(mesh); !ok) return bad(ok.error().message.c_str());
  OceanDesc ocean = a.ocean ? *a.ocean : sea->ocean_desc(a.resolution, a.cascades, a.seed);
  if (const Result<void> ok = validate(ocean); !ok) return bad(ok.error().message.c_str());

  // Settings: the time of day, then the overrides.
  gl::OceanRenderSettings s;
  s.sun_elevation_deg = a.sun_elevation_deg.value_or(static_cast<float>(tod->sun_elevation_deg));
  s.sun_azimuth_deg = a.sun_azimuth_deg.value_or(static_cast<float>(tod->sun_azimuth_deg));
  s.turbidity = a.turbidity.value_or(static_cast<float>(tod->turbidity));
  s.exposure = a.exposure.value_or(static_cast<float>(tod->exposure));
  s.overcast = a.overcast.value_or(static_cast<float>(tod->overcast));
  s.fresnel = a.fresnel == "exact" ? gl::FresnelModel::exact : gl::FresnelModel::schlick;
  s.wireframe = a.wireframe;
  s.dispersion = a.dispersion;
  s.sky = a.sky;
  if (a.water_turbidity) s.water_turbidity = *a.water_turbidity;
  // A shallow sea shows its bed (OceanRenderSettings::bed_depth_m); deeper
  // than the limit the water hides it.
  if (ocean.spectrum.depth_m <= 30.0) s.bed_depth_m = static_cast<float>(ocean.spectrum.depth_m);
  s.caustics = a.caustics;

  // Camera: 10 m up, looking 30 degrees to the right of the sun, slightly down.
  Camera camera;
  camera.position = a.camera.value_or(glm::vec3(0.0f, 10.0f, 0.0f));
  camera.yaw_deg = a.yaw_deg.value_or(s.sun_azimuth_deg + 30.0f);
  camera.pitch_deg = a.pitch_deg.value_or(-8.0f);
  camera.fov_y_deg = a.fov_deg;
  if (a.look_at) {
    if (*a.look_at == camera.position) return bad("--look-at must differ from --camera");
    camera = Camera::look_at(camera.position, *a.look_at, a.fov_deg);
  }

  auto session = HeadlessSession::open({.width = a.width, .height = a.height, .shader_dir = a.shaders,
                                        .verbose = a.verbose, .always_show = "ocean.sim_path"});
  if (!session) return 1;
  const Logger& log = session->log();
  const gl::ShaderLibrary& shaders = session->shaders();
  gl::OceanSimDesc sd;
  sd.ocean = ocean;
  sd.path = path;
  sd.foam = sea->foam_desc();
  sd.timers = false;
  gl::OceanSimulation sim = gl::OceanSimulation::create(sd, shaders, log);
  // The foam a viewer would see after --time seconds of sea (integrated
  // from 0, within e^-4; fixed steps, so the same on any machine).
  // The foam state's window around the camera (marea::FoamWindow).
  sim.set_foam_center(static_cast<double>(camera.position.x), static_cast<double>(camera.position.z));
  sim.spin_up(a.time_s);
  gl::OceanSceneDesc scene;
  scene.mesh = mesh;
  gl::OceanRenderer renderer(shaders, log, scene);
  // --reflection planar: the sky and the bodies mirrored, sharp (no blur by
  // the sea's roughness), the far plane at the ocean's horizon.
  if (a.planar_scale > 0.0f)
    renderer.set_reflection_technique(std::make_shared<gl::PlanarReflection>(
        gl::PlanarReflectionDesc{.resolution_scale = a.planar_scale, .refraction = false, .far_m = 20000.0f}));

  // The scenario's dynamic waves, a layer over their window on the sea.
  gl::WaveLayer waves({.log = log});
  std::vector<gl::SurfaceLayer> layers;
  if (a.waves != nullptr) {
    waves.upload(*a.waves, a.foam);
    layers.push_back(waves.layer());
  }
  // The bodies: drawn through the scene hook, in the main view and in the
  // water's reflection.
  gl::BodyMeshes bodies(shaders, log);
  if (a.bodies != nullptr) {
    if (a.spray != nullptr)
      bodies.update(*a.bodies, a.spray->droplets(), a.spray->desc().droplet_radius_m);
    else
      bodies.update(*a.bodies);
    renderer.set_scene_hook([&bodies](const gl::ScenePassRequest& r) { bodies.draw(r); },
                            gl::SceneHookPasses::captures_and_main);
  }
  gl::GustLayer gusts;
  if (a.gusts != nullptr && a.waves != nullptr) {
    const WaveWindow w = a.waves->window();
    if (gusts.upload(*a.gusts, scenario_gust_grid(w), a.time_s)) renderer.set_gusts(gusts.gusts());
  }
  const gl::LayeredSurface surface(sim, layers);

  session->bind_target();
  const gl::OceanFrameStats st = renderer.render(camera, s, surface, a.time_s,
                                                 {.viewport = {0, 0, a.width, a.height}, .clear = gl::ClearMode::all});
  if (!session->write_png(a.out, a.output)) return 3;  // reading back waits for the GPU
  // Render outputs: the same frame drawn again into a float target.
  const auto draw_outputs = [&](gl::OceanAov aov, gl::OutputEncoding encoding) {
    gl::OceanRenderSettings so = s;
    so.aov = aov;
    so.wireframe = false;
    renderer.render(camera, so, surface, a.time_s,
                    {.viewport = {0, 0, a.width, a.height}, .clear = gl::ClearMode::all, .output = encoding});
  };
  if (!write_render_outputs(a.outputs, a.out, a.width, a.height, draw_outputs, log)) return 3;
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "marea render: wrote %s (%dx%d, scene ocean%s%s, preset %s, %s, t=%.3f s, sun %.1f/%.1f deg, %s Fresnel, "
      "sim %s: %s) in %.0f ms; mesh %llu vertices, %llu triangles, %d levels from %.2f m cells to %.0f m\n",
      a.out.c_str(), a.width, a.height, a.scenario.empty() ? "" : ", scenario ", a.scenario.c_str(),
      a.sea_label.empty() ? sea->name : a.sea_label.c_str(),
      tod->name, a.time_s, static_cast<double>(s.sun_elevation_deg),
      static_cast<double>(s.sun_azimuth_deg), gl::to_string(s.fresnel), gl::to_string(sim.path()),
      sim.path_reason().c_str(), ms, static_cast<unsigned long long>(st.vertices),
      static_cast<unsigned long long>(st.triangles), st.levels, st.finest_cell_m, st.outer_extent_m);
  if (s.bed_depth_m > 0.0f)
    std::printf("marea render: sea bed at %.1f m, caustics %s (GPU ms: caustics %.1f, bed %.1f)\n",
                static_cast<double>(s.bed_depth_m), st.caustics ? "drawn" : "off", st.caustics_ms, st.bed_ms);
  for (const std::string& file : output_paths(a.outputs, a.out)) std::printf("marea render: wrote %s\n", file.c_str());
  if (!renderer.shaders_ok()) std::fprintf(stderr, "marea render: some shaders fell back (see the log above)\n");
  if (a.strict && session->warned()) {
    std::fprintf(stderr, "marea render: --strict: finished with a fallback or warning (see above)\n");
    return 4;
  }
  return 0;
}

}  // namespace marea::app
