// The open ocean in the viewer: an OceanSimulation (GPU compute, CPU upload
// or flat, per the capability ladder) drawn by OceanRenderer, with the sea
// state, foam, sun and shading in the panel and the frame time per stage.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "marea/gl/body_meshes.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/ocean_simulation.hpp"
#include "marea/gl/planar_reflection.hpp"
#include "marea/ocean_presets.hpp"
#include "view_gusts.hpp"
#include "view_scene.hpp"
#include "view_widgets.hpp"

namespace marea::app {
namespace {

class OceanView final : public ViewScene {
 public:
  OceanView(const gl::ShaderLibrary& shaders, const Logger& log, const ViewSceneArgs& args)
      : shaders_(shaders),
        log_(log),
        renderer_(shaders, log),
        waves_(log, 1000.0, {}, {}, 3.85, 1025.0),  // sea water
        gusts_(log, 2048.0, 256, true),
        body_meshes_(shaders, log) {
    // The floating bodies, in view, reflected and depth-tested against the sea.
    renderer_.set_scene_hook([this](const gl::ScenePassRequest& r) { body_meshes_.draw(r); },
                             gl::SceneHookPasses::captures_and_main);
    const auto sea = find_sea_preset(args.preset.empty() ? "beaufort4" : args.preset);
    if (!sea) log.warning("view.unknown_preset", "unknown sea preset '" + args.preset + "'; using beaufort4");
    apply_sea_preset(sea.value_or(sea_preset(SeaPresetId::beaufort4)));
    const auto tod = find_time_of_day(args.time_of_day.empty() ? "noon" : args.time_of_day);
    if (!tod) log.warning("view.unknown_time_of_day", "unknown time of day '" + args.time_of_day + "'; using noon");
    apply_time_of_day(tod.value_or(time_of_day_preset(TimeOfDayId::noon)));
    rebuild();
  }

  Camera initial_camera() const override {
    Camera c;
    c.position = {0.0f, 10.0f, 0.0f};
    c.yaw_deg = settings_.sun_azimuth_deg + 30.0f;
    c.pitch_deg = -8.0f;
    return c;
  }

  void input(const ViewInput& in, const Camera& camera, int width, int height) override {
    if (width > 0 && height > 0)
      waves_.input(in, gl::OceanRenderer::frame_view(camera, static_cast<float>(width) / static_cast<float>(height)),
                   width, height);
  }

  void render(const Camera& fly_camera, double time_s, int width, int height) override {
    if (dirty_) rebuild();
    const Camera camera = waves_.chase_camera(fly_camera).value_or(fly_camera);
    // The foam state's window follows the eye (marea::FoamWindow).
    sim_.set_foam_center(static_cast<double>(camera.position.x), static_cast<double>(camera.position.z));
    sim_.update(time_s);
    // The bodies ride the sea that is drawn (the CPU core at the simulation's time).
    waves_.update(camera, time_s, sim_.ocean());
    if (const BodyWorld* b = waves_.bodies())
      body_meshes_.update(*b, waves_.spray() ? waves_.spray()->droplets() : std::span<const SprayDroplet>{});
    gusts_.set_wind(desc_.ocean.spectrum.wind_speed_mps, desc_.ocean.spectrum.wind_direction_deg);
    gusts_.update(camera, time_s);
    renderer_.set_gusts(gusts_.gusts());
    const auto layer = waves_.layer();
    const gl::LayeredSurface surface(sim_, layer ? std::vector<gl::SurfaceLayer>{*layer} : std::vector<gl::SurfaceLayer>{});
    stats_ = renderer_.render(camera, settings_, surface, time_s, {.viewport = {0, 0, width, height}, .clear = gl::ClearMode::all});
  }

  void panel() override {
    timings_panel();
    if (ImGui::CollapsingHeader("Presets", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::TextUnformatted("sea state:");
      for (const SeaPreset& p : sea_presets()) {
        ImGui::SameLine();
        if (ImGui::Button(p.name)) {
          apply_sea_preset(p);
          dirty_ = true;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.description);
      }
      // The still sea (no waves, a mirror for optics checks) is not a Beaufort sea state.
      ImGui::SameLine();
      if (ImGui::Button("still")) {
        apply_sea_preset(sea_preset(SeaPresetId::still));
        dirty_ = true;
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", sea_preset(SeaPresetId::still).description);
      ImGui::TextUnformatted("time of day:");
      for (const TimeOfDayPreset& p : time_of_day_presets()) {
        ImGui::SameLine();
        if (ImGui::Button(p.name)) apply_time_of_day(p);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.description);
      }
    }
    if (ImGui::CollapsingHeader("Sea state", ImGuiTreeNodeFlags_DefaultOpen)) sea_controls();
    if (ImGui::CollapsingHeader("Foam")) foam_controls();
    if (ImGui::CollapsingHeader("Dynamic waves", ImGuiTreeNodeFlags_DefaultOpen)) waves_.panel();
    if (ImGui::CollapsingHeader("Gusts", ImGuiTreeNodeFlags_DefaultOpen)) gusts_.panel(false);
    if (ImGui::CollapsingHeader("Sun and sky", ImGuiTreeNodeFlags_DefaultOpen)) {
      sun_and_sky_controls(settings_.sun_elevation_deg, settings_.sun_azimuth_deg, settings_.turbidity,
                           settings_.exposure);
      sky_model_control(settings_.sky);
      ImGui::SliderFloat("overcast", &settings_.overcast, 0.0f, 1.0f);
    }
    if (ImGui::CollapsingHeader("Shading")) shading_controls();
  }

  bool reload_shaders_if_changed() override {
    const bool sim = sim_.reload_shaders_if_changed();
    const bool draw = renderer_.reload_shaders_if_changed();
    return sim || draw;
  }
  std::string bodies_summary() const override { return waves_.bodies_summary(); }
  bool shaders_ok() const override { return renderer_.shaders_ok(); }

 private:
  void apply_sea_preset(const SeaPreset& p) {
    desc_.ocean = p.ocean_desc(desc_.ocean.resolution > 0 ? desc_.ocean.resolution : 256,
                               desc_.ocean.cascade_count > 0 ? desc_.ocean.cascade_count : 4, desc_.ocean.seed);
    desc_.foam = p.foam_desc();
  }

  void apply_time_of_day(const TimeOfDayPreset& p) {
    settings_.sun_elevation_deg = static_cast<float>(p.sun_elevation_deg);
    settings_.sun_azimuth_deg = static_cast<float>(p.sun_azimuth_deg);
    settings_.turbidity = static_cast<float>(p.turbidity);
    settings_.exposure = static_cast<float>(p.exposure);
    settings_.overcast = static_cast<float>(p.overcast);
  }

  // A new sea needs new amplitudes: rebuild the simulation (the renderer
  // stays). Invalid values are reported by the library and give a flat sea.
  void rebuild() {
    sim_ = gl::OceanSimulation::create(desc_, shaders_, log_);
    dirty_ = false;
  }

  // Marks the sea for a rebuild once the user lets go of a widget.
  void rebuild_after_edit() { dirty_ |= ImGui::IsItemDeactivatedAfterEdit(); }

  void sea_controls() {
    SpectrumDesc& s = desc_.ocean.spectrum;
    if (enum_combo("spectrum", s.type,
                   {{SpectrumType::phillips, "Phillips (thesis)"},
                    {SpectrumType::pierson_moskowitz, "Pierson-Moskowitz"},
                    {SpectrumType::jonswap, "JONSWAP"},
                    {SpectrumType::tma, "TMA (finite depth)"},
                    {SpectrumType::elfouhaily, "Elfouhaily (long + short waves)"}})) {
      // Elfouhaily's short waves are gravity-capillary waves.
      if (s.type == SpectrumType::elfouhaily) s.capillary = true;
      dirty_ = true;
    }
    float wind = static_cast<float>(s.wind_speed_mps), dir = static_cast<float>(s.wind_direction_deg);
    float fetch = static_cast<float>(s.fetch_km), depth = static_cast<float>(s.depth_m);
    ImGui::SliderFloat("wind U10 (m/s)", &wind, 0.0f, 35.0f);
    rebuild_after_edit();
    ImGui::SliderFloat("wind direction (deg)", &dir, 0.0f, 360.0f);
    rebuild_after_edit();
    ImGui::SliderFloat("fetch (km)", &fetch, 1.0f, 2000.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
    rebuild_after_edit();
    ImGui::SliderFloat("depth (m)", &depth, 1.0f, 5000.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    rebuild_after_edit();
    s.wind_speed_mps = wind;
    s.wind_direction_deg = dir;
    s.fetch_km = fetch;
    s.depth_m = depth;
    if (s.type == SpectrumType::elfouhaily) {
      // Inverse wave age U10 / c_p: 0 = from the fetch (Eq. 37 of the paper).
      float age = static_cast<float>(s.inverse_wave_age);
      ImGui::SliderFloat("inverse wave age (0 = fetch)", &age, 0.0f, 5.0f, "%.2f");
      rebuild_after_edit();
      s.inverse_wave_age = age < 0.84f ? 0.0 : static_cast<double>(age);
      ImGui::Text("Omega_c %.2f, u* %.3f m/s", elfouhaily_parameters(s).inverse_wave_age,
                  elfouhaily_parameters(s).u_star);
    }
    if (enum_combo("spreading", s.spreading,
                   {{Spreading::donelan_banner, "Donelan-Banner"},
                    {Spreading::hasselmann, "Hasselmann"},
                    {Spreading::cos2s, "cos-2s"}}))
      dirty_ = true;
    if (ImGui::Checkbox("swell", &s.swell.enabled)) dirty_ = true;
    if (s.swell.enabled) {
      float h = static_cast<float>(s.swell.height_m), t = static_cast<float>(s.swell.period_s);
      float sd = static_cast<float>(s.swell.direction_deg);
      ImGui::SliderFloat("swell Hs (m)", &h, 0.1f, 8.0f);
      rebuild_after_edit();
      ImGui::SliderFloat("swell period (s)", &t, 4.0f, 25.0f);
      rebuild_after_edit();
      ImGui::SliderFloat("swell direction (deg)", &sd, 0.0f, 360.0f);
      rebuild_after_edit();
      s.swell.height_m = h;
      s.swell.period_s = t;
      s.swell.direction_deg = sd;
    }
    float chop = static_cast<float>(desc_.ocean.choppiness);
    ImGui::SliderFloat("choppiness lambda", &chop, 0.0f, 2.5f);
    rebuild_after_edit();
    desc_.ocean.choppiness = chop;
    ImGui::SliderInt("cascades", &desc_.ocean.cascade_count, 1, kMaxCascades);
    rebuild_after_edit();
    int res_index = static_cast<int>(std::log2(std::max(16, desc_.ocean.resolution))) - 4;
    const char* resolutions[] = {"16", "32", "64", "128", "256", "512", "1024"};
    if (ImGui::Combo("resolution", &res_index, resolutions, 7)) {
      desc_.ocean.resolution = 16 << res_index;
      dirty_ = true;
    }
    if (enum_combo("simulation path", desc_.path,
                   {{gl::OceanSimPath::automatic, "automatic (ladder)"},
                    {gl::OceanSimPath::gpu_compute, "GPU compute"},
                    {gl::OceanSimPath::cpu_upload, "CPU + upload"},
                    {gl::OceanSimPath::flat, "flat, still"}}))
      dirty_ = true;
    const SeaState st = sea_state(s);
    ImGui::Text("Hs %.2f m, Tp %.2f s, peak wavelength %.1f m", st.hs_m, st.peak_period_s, st.peak_wavelength_m);
  }

  void foam_controls() {
    FoamDesc foam = sim_.foam();
    float decay = static_cast<float>(foam.decay_s), thr = static_cast<float>(foam.jacobian_threshold);
    float rate = static_cast<float>(foam.rate_per_s);
    bool changed = ImGui::SliderFloat("decay time (s)", &decay, 0.1f, 20.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    changed |= ImGui::SliderFloat("Jacobian threshold", &thr, -0.5f, 1.0f);
    changed |= ImGui::SliderFloat("rate (1/s)", &rate, 0.0f, 20.0f);
    if (changed) {
      foam.decay_s = decay;
      foam.jacobian_threshold = thr;
      foam.rate_per_s = rate;
      sim_.set_foam(foam);
      desc_.foam = foam;
    }
    ImGui::SliderFloat("intensity", &settings_.foam_intensity, 0.0f, 4.0f);
    ImGui::SliderFloat("crest threshold (J)", &settings_.foam_jacobian_threshold, -1.0f, 1.0f);
    if (ImGui::Button("clear foam")) sim_.reset_foam();
    ImGui::Text("Monahan whitecap fraction at this wind: %.2f%%",
                100.0 * whitecap_fraction_monahan(desc_.ocean.spectrum.wind_speed_mps));
  }

  void shading_controls() {
    enum_combo("Fresnel", settings_.fresnel,
               {{gl::FresnelModel::schlick, "Schlick"}, {gl::FresnelModel::exact, "exact dielectric"}});
    ImGui::SliderFloat("IOR n2/n1", &settings_.ior, 1.0f, 2.0f, "%.3f");
    ImGui::Checkbox("dispersion (n per RGB channel)", &settings_.dispersion);  // docs/optics.md
    ImGui::SliderFloat("subsurface", &settings_.subsurface, 0.0f, 4.0f);
    // The water's own optics (marea/water_optics.hpp): 0 pure, 0.1 open ocean, 10 murky.
    ImGui::SliderFloat("water turbidity", &settings_.water_turbidity, 0.0f, 10.0f, "%.2f");
    ImGui::Checkbox("sun specular", &settings_.sun_specular);
    ImGui::Checkbox("sky reflection", &settings_.sky_reflection);
    // The planar technique (its own file) injected: the sky and any scene
    // hook's objects mirrored, sharp; rough-sea blur is not modelled.
    if (ImGui::Checkbox("planar reflection (mirrored camera)", &planar_on_))
      renderer_.set_reflection_technique(planar_on_ ? planar_ : nullptr);
    ImGui::Checkbox("body colour", &settings_.body_colour);
    ImGui::Checkbox("subsurface scattering", &settings_.subsurface_scattering);
    ImGui::Checkbox("foam", &settings_.foam);
    ImGui::Checkbox("aerial perspective", &settings_.aerial_perspective);
    ImGui::Checkbox("per-pixel normals", &settings_.pixel_normals);
    ImGui::Checkbox("unresolved slopes -> roughness", &settings_.unresolved_roughness);
    ImGui::Checkbox("wireframe", &settings_.wireframe);
  }

  void timings_panel() {
    const gl::OceanSimTimings& t = sim_.timings();
    ImGui::Text("simulation: %s", gl::to_string(sim_.path()));
    ImGui::TextWrapped("(%s)", sim_.path_reason().c_str());
    if (sim_.path() == gl::OceanSimPath::gpu_compute) {
      ImGui::Text("GPU%s: evolve %.2f, FFT %.2f, pack %.2f, foam %.2f, mips %.2f ms", t.cpu_clock ? " (CPU clock)" : "",
                  t.evolve_ms, t.fft_ms, t.pack_ms, t.foam_ms, t.mipmaps_ms);
    } else if (sim_.path() == gl::OceanSimPath::cpu_upload) {
      ImGui::Text("CPU update %.2f ms, upload %.2f ms, mips %.2f ms", t.cpu_update_ms, t.upload_ms, t.mipmaps_ms);
    }
    ImGui::Text("update() %.2f ms, render CPU %.2f ms", t.update_call_ms, stats_.cpu_ms);
    ImGui::Text("mesh: %llu vertices, %llu triangles, %d levels", static_cast<unsigned long long>(stats_.vertices),
                static_cast<unsigned long long>(stats_.triangles), stats_.levels);
  }

  const gl::ShaderLibrary& shaders_;
  Logger log_;
  gl::OceanRenderer renderer_;
  bool planar_on_ = false;
  std::shared_ptr<gl::PlanarReflection> planar_ = std::make_shared<gl::PlanarReflection>(
      gl::PlanarReflectionDesc{.resolution_scale = 0.5f, .refraction = false, .far_m = 20000.0f});
  gl::OceanSimulation sim_;
  gl::OceanSimDesc desc_;
  gl::OceanRenderSettings settings_;
  gl::OceanFrameStats stats_;
  bool dirty_ = false;
  ViewWaves waves_;  // deep water: the ocean's waves it makes are much shorter than any sea-floor depth here
  ViewGusts gusts_;  // over 2 km around the camera, at the spectrum's wind
  gl::BodyMeshes body_meshes_;
};

}  // namespace

std::unique_ptr<ViewScene> make_ocean_view(const gl::ShaderLibrary& shaders, const Logger& log,
                                           const ViewSceneArgs& args) {
  return std::make_unique<OceanView>(shaders, log, args);
}

}  // namespace marea::app
