// The lake in the viewer: LakeRenderer plus its parameters in the panel.
#include <imgui.h>

#include <memory>
#include <vector>

#include "marea/gl/body_meshes.hpp"
#include "marea/gl/planar_reflection.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/texture.hpp"
#include "marea/azimuth.hpp"
#include "marea/terrain.hpp"
#include "view_gusts.hpp"
#include "view_scene.hpp"
#include "view_widgets.hpp"

namespace marea::app {
namespace {

class LakeView final : public ViewScene {
 public:
  LakeView(const gl::ShaderLibrary& shaders, const Logger& log, const ViewSceneArgs& args)
      : lake_(shaders, log, desc_),
        env_(args.env),
        basin_(lake_basin()),
        waves_(log, desc_.lake_depth_m,
               [this](double x, double z) {
                 return -static_cast<double>(basin_.height_at(static_cast<float>(x), static_cast<float>(z)));
               },
               {0.5, 2.0, static_cast<double>(desc_.lake_depth_m)},
               2.54),  // whitecap decay in fresh water (Monahan 1971)
        gusts_(log, 256.0, 128, true),
        body_meshes_(shaders, log) {
    // The floating bodies, in view, reflected and depth-tested against the water.
    lake_.set_scene_hook([this](const gl::ScenePassRequest& r) { body_meshes_.draw(r); },
                         gl::SceneHookPasses::captures_and_main);
    // The ripples travel along LakeDrawParams' default wind_dir (0.6, -0.8):
    // the gusts drift that way, at a light breeze the panel sets.
    gusts_.set_wind(3.0, azimuth_deg(0.6, -0.8));
    if (!env_.empty() && !lake_.set_environment(gl::Texture::load_environment(env_, log)))
      log.warning("view.env_fallback", "environment '" + env_ + "' not usable; using the procedural sky");
  }

  Camera initial_camera() const override { return Camera::look_at({0.0f, 3.0f, 76.0f}, {0.0f, 1.0f, 0.0f}); }

  void input(const ViewInput& in, const Camera& camera, int width, int height) override {
    if (width > 0 && height > 0)
      waves_.input(in, gl::LakeRenderer::frame_view(camera, static_cast<float>(width) / static_cast<float>(height)),
                   width, height);
  }

  void render(const Camera& fly_camera, double time_s, int width, int height) override {
    const Camera camera = waves_.chase_camera(fly_camera).value_or(fly_camera);
    waves_.update(camera, time_s);
    if (const BodyWorld* b = waves_.bodies())
      body_meshes_.update(*b, waves_.spray() ? waves_.spray()->droplets() : std::span<const SprayDroplet>{});
    gusts_.update(camera, time_s);
    lake_.set_gusts(gusts_.gusts());
    const auto layer = waves_.layer();
    lake_.set_surface_layers(layer ? std::vector<gl::SurfaceLayer>{*layer} : std::vector<gl::SurfaceLayer>{});
    stats_ = lake_.render(camera, settings_, time_s, {.viewport = {0, 0, width, height}, .clear = gl::ClearMode::all});
  }

  void panel() override {
    ImGui::Text("render CPU %.2f ms, reflection updated: %s", stats_.cpu_ms, stats_.reflection_updated ? "yes" : "no");
    ImGui::Text("passes (GPU ms): caustics %.1f, reflection %.1f, scene %.1f, water %.1f", stats_.caustics_ms,
                stats_.reflection_ms, stats_.scene_ms, stats_.water_ms);
    if (ImGui::CollapsingHeader("Sun and sky", ImGuiTreeNodeFlags_DefaultOpen)) {
      sun_and_sky_controls(settings_.sun_elevation_deg, settings_.sun_azimuth_deg, settings_.turbidity,
                           settings_.exposure);
      sky_model_control(settings_.sky);
      if (lake_.has_user_environment()) {
        ImGui::Text("environment: %s", env_.c_str());
        if (ImGui::Button("use the procedural sky")) lake_.clear_environment();
      }
    }
    if (ImGui::CollapsingHeader("Water", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::SliderFloat("IOR n2/n1", &settings_.ior, 1.0f, 2.0f, "%.3f");
      ImGui::Checkbox("dispersion (n per RGB channel)", &settings_.dispersion);  // docs/optics.md
      enum_combo("Fresnel", settings_.fresnel,
                 {{gl::FresnelModel::schlick, "Schlick"}, {gl::FresnelModel::exact, "exact dielectric"}});
      ImGui::SliderFloat("ripple strength", &settings_.ripple_strength, 0.0f, 4.0f);
      ImGui::Checkbox("caustics", &settings_.caustics);
      // The water's own optics (marea/water_optics.hpp): 0 pure, 1 a clear lake, 10 murky.
      ImGui::SliderFloat("water turbidity", &settings_.water_turbidity, 0.0f, 10.0f, "%.2f");
    }
    if (ImGui::CollapsingHeader("Dynamic waves", ImGuiTreeNodeFlags_DefaultOpen)) waves_.panel();
    if (ImGui::CollapsingHeader("Gusts", ImGuiTreeNodeFlags_DefaultOpen)) gusts_.panel(true);
    if (ImGui::CollapsingHeader("Reflection", ImGuiTreeNodeFlags_DefaultOpen)) {
      // The built-in modes, or the planar technique injected (its own file).
      if (enum_combo("technique", technique_,
                     {{Technique::dynamic, "dynamic cube map (scene)"},
                      {Technique::static_sky, "static environment (sky)"},
                      {Technique::planar, "planar (mirrored camera)"}})) {
        settings_.reflection = technique_ == Technique::static_sky ? gl::ReflectionMode::static_environment
                                                                   : gl::ReflectionMode::dynamic_cubemap;
        lake_.set_reflection_technique(technique_ == Technique::planar ? planar_ : nullptr);
      }
      if (technique_ == Technique::planar) {
        float scale = planar_->desc().resolution_scale;
        if (ImGui::SliderFloat("resolution scale", &scale, 0.25f, 1.0f, "%.2f")) planar_->set_resolution_scale(scale);
        ImGui::Text("capture %dx%d", planar_->size().x, planar_->size().y);
        // planar_update_every: the mirrored scene rendered every N frames.
        int planar_every = planar_->desc().update_every;
        if (ImGui::SliderInt("planar update every N frames", &planar_every, 1, 120)) planar_->set_update_every(planar_every);
      } else {
        ImGui::SliderInt("update every N frames", &settings_.reflection_update_every, 1, 120);
      }
    }
  }

  bool reload_shaders_if_changed() override { return lake_.reload_shaders_if_changed(); }
  std::string bodies_summary() const override { return waves_.bodies_summary(); }
  bool shaders_ok() const override { return lake_.shaders_ok(); }

 private:
  // The basin the renderer draws (the same description as LakeRenderer's:
  // src/gl/renderer.cpp), for the waves' shores: depth = -terrain height.
  Heightfield lake_basin() const {
    return make_lake_basin({.resolution = desc_.terrain_resolution,
                            .size_m = desc_.terrain_size_m,
                            .lake_radius_m = desc_.lake_radius_m,
                            .lake_depth_m = desc_.lake_depth_m,
                            .hill_height_m = 70.0f,
                            .seed = desc_.seed});
  }

  enum class Technique { dynamic, static_sky, planar };
  gl::LakeSceneDesc desc_;
  gl::LakeRenderer lake_;
  Technique technique_ = Technique::dynamic;
  std::shared_ptr<gl::PlanarReflection> planar_ = std::make_shared<gl::PlanarReflection>();
  gl::LakeSettings settings_;
  gl::FrameStats stats_;
  std::string env_;
  Heightfield basin_;
  ViewWaves waves_;
  ViewGusts gusts_;  // over 256 m around the camera (the lake is 150 m across)
  gl::BodyMeshes body_meshes_;
};

}  // namespace

std::unique_ptr<ViewScene> make_lake_view(const gl::ShaderLibrary& shaders, const Logger& log,
                                          const ViewSceneArgs& args) {
  return std::make_unique<LakeView>(shaders, log, args);
}

}  // namespace marea::app
