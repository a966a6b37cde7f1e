// LakeRenderer: the frame of the lake scene -- sky, reflection update,
// terrain and objects, water -- into whatever framebuffer is bound.
#include "marea/gl/renderer.hpp"

#include "marea/gl/gpu_timer.hpp"
#include "ocean_simulation_impl.hpp"  // is_software_renderer

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "frame_constants.hpp"
#include "frame_setup.hpp"
#include "gl_state.hpp"
#include "gl_util.hpp"
#include "gust_binding.hpp"
#include "objects_depth.hpp"
#include "surface_layers.hpp"
#include "underwater.hpp"
#include "uniform_buffer.hpp"
#include "marea/gl/lake.hpp"
#include "marea/gl/reflection.hpp"
#include "marea/gl/scene.hpp"
#include "marea/gl/sky.hpp"
#include "marea/sky_model.hpp"
#include "settings_clamp.hpp"

namespace marea::gl {

const char* to_string(FresnelModel m) { return m == FresnelModel::exact ? "exact" : "schlick"; }
const char* to_string(ReflectionMode m) { return m == ReflectionMode::static_environment ? "static" : "dynamic"; }

namespace {
// A user environment's values (sRGB-decoded LDR 0..1, or HDR relative
// radiance) mapped to kcd/m^2 so that 1.0 displays like a bright sky.
constexpr float kUserEnvScale = 10.0f;
constexpr float kWaterLevel = 0.0f;
}  // namespace

struct detail::LakeRendererState {
  Logger log;
  LakeSceneDesc desc;
  Sky sky;
  LakeScene scene;
  LakeSurface lake;
  Caustics caustics;
  StaticEnvironment static_env;
  DynamicCubemap dynamic;
  std::shared_ptr<ReflectionTechnique> injected;
  const ReflectionTechnique* last_technique = nullptr;
  std::vector<SurfaceLayer> layers;
  bool layers_logged = false;
  SurfaceGusts gusts;         // set_gusts(); none by default
  bool gusts_logged = false;  // "surface.bad_gusts" said once
  std::optional<Texture> user_env;
  uint64_t frame = 0;
  detail::ClampLogged clamp_logged;
  SceneHook user_hook;
  SceneHookPasses hook_passes = SceneHookPasses::captures;
  detail::UniformBuffer<detail::UnderwaterBlock> underwater{detail::kUnderwaterBinding};  // common/underwater.glsl
  // FrameStats' pass times: caustics, reflection, scene, water.
  enum Stage { stage_caustics, stage_reflection, stage_scene, stage_edge, stage_water, stage_count };
  detail::ObjectsDepth objects_depth;  // the own objects alone, for their soft waterline
  GpuStageTimers timers{stage_count, 4,
                        detail::is_software_renderer(reinterpret_cast<const char*>(glGetString(GL_RENDERER)))};

  LakeRendererState(const ShaderLibrary& shaders, const Logger& l, const LakeSceneDesc& d)
      : log(l),
        desc(d),
        sky(shaders, l, d.sky_face_size),
        scene(shaders, l,
              LakeBasinDesc{.resolution = d.terrain_resolution,
                            .size_m = d.terrain_size_m,
                            .lake_radius_m = d.lake_radius_m,
                            .lake_depth_m = d.lake_depth_m,
                            .hill_height_m = 70.0f,
                            .seed = d.seed},
              SceneObjectsDesc{.posts = d.objects, .rock = d.objects, .buoy = d.objects}),
        lake(shaders, l,
             LakeSurfaceDesc{.half_extent_m = 1.7f * d.lake_radius_m,
                             .grid = 96,
                             .reflection_module = DynamicCubemap::module_path()}),
        caustics(shaders, l, CausticsDesc{.grid = d.caustics_grid, .texture_size = d.caustics_texture}),
        dynamic(d.reflection_face_size, 1) {}
};

LakeRenderer::LakeRenderer(const ShaderLibrary& shaders, const Logger& log, const LakeSceneDesc& desc)
    : impl_(std::make_unique<detail::LakeRendererState>(shaders, log, desc)) {}
LakeRenderer::~LakeRenderer() = default;
LakeRenderer::LakeRenderer(LakeRenderer&&) noexcept = default;
LakeRenderer& LakeRenderer::operator=(LakeRenderer&&) noexcept = default;

glm::vec3 LakeRenderer::sun_direction(float elevation_deg, float azimuth_deg) {
  return glm::vec3(marea::sun_direction(elevation_deg, azimuth_deg));
}

bool LakeRenderer::set_environment(Texture environment) {
  std::string why;
  if (environment.fallback())
    why = environment.error() ? environment.error()->message : "the texture is a fallback";
  else if (environment.id() == 0)
    why = "the texture is empty";
  else if (environment.target() != GL_TEXTURE_CUBE_MAP)
    why = "the texture is not a cube map";
  if (!why.empty()) {
    impl_->log.warning("lake.env_rejected", "environment rejected, keeping the procedural sky: " + why);
    return false;
  }
  impl_->user_env = std::move(environment);
  impl_->dynamic.invalidate();
  return true;
}

void LakeRenderer::clear_environment() {
  impl_->user_env.reset();
  impl_->dynamic.invalidate();
}
bool LakeRenderer::has_user_environment() const { return impl_->user_env.has_value(); }
void LakeRenderer::invalidate_reflection() {
  impl_->dynamic.invalidate();
  if (impl_->injected) impl_->injected->invalidate();
}

void LakeRenderer::set_reflection_technique(std::shared_ptr<ReflectionTechnique> technique) {
  impl_->injected = std::move(technique);
  if (impl_->injected) impl_->lake.use_reflection_module(impl_->injected->fragment_module());
}

const ReflectionTechnique* LakeRenderer::reflection_technique() const { return impl_->last_technique; }

void LakeRenderer::set_surface_layers(std::vector<SurfaceLayer> layers) {
  impl_->layers = detail::usable_layers(layers, impl_->log, impl_->layers_logged);
}

void LakeRenderer::set_gusts(const SurfaceGusts& gusts) {
  impl_->gusts = detail::usable_gusts(gusts, impl_->log, impl_->gusts_logged);
}

void LakeRenderer::set_scene_hook(SceneHook hook, SceneHookPasses passes) {
  impl_->user_hook = std::move(hook);
  impl_->hook_passes = passes;
  impl_->dynamic.invalidate();
  if (impl_->injected) impl_->injected->invalidate();
}

bool LakeRenderer::reload_shaders_if_changed() {
  bool any = impl_->sky.reload_if_changed();
  any = impl_->scene.reload_if_changed() || any;
  any = impl_->lake.reload_if_changed() || any;
  any = impl_->caustics.reload_if_changed() || any;
  if (any) {
    impl_->dynamic.invalidate();
    if (impl_->injected) impl_->injected->invalidate();
  }
  return any;
}

bool LakeRenderer::shaders_ok() const {
  return impl_->sky.ok() && impl_->scene.ok() && impl_->lake.ok() && impl_->caustics.ok();
}

// The maths is marea::Camera's (GL-free, tests/sim/camera_test.cpp).
FrameView LakeRenderer::frame_view(const Camera& camera, float aspect, const DepthConvention& depth) {
  return camera.frame_view(aspect, depth);
}

FrameStats LakeRenderer::render(const Camera& camera, const LakeSettings& settings, double time_s,
                                const FrameTarget& target) {
  float aspect = 1.0f;
  const FrameTarget t = detail::resolve_target(target, aspect);
  return render(frame_view(camera, aspect), settings, time_s, t);
}

FrameStats LakeRenderer::render(const FrameView& view, const LakeSettings& in, double time_s,
                                const FrameTarget& target) {
  const auto t0 = std::chrono::steady_clock::now();
  detail::LakeRendererState& s = *impl_;
  FrameStats stats;
  stats.frame = ++s.frame;
  const std::optional<glm::ivec4> frame_vp = detail::frame_viewport("lake", view, target, s.log);
  if (!frame_vp) return stats;
  const glm::ivec4 vp = *frame_vp;
  // Settings, clamped to their documented ranges; NaN and infinities take
  // the struct's default, the one documented value per setting.
  const LakeSettings st = detail::clamp_settings(in, s.log, s.clamp_logged);
  if (!std::isfinite(time_s)) time_s = 0;

  // Everything changed below is restored as found (marea/gl/frame.hpp).
  const detail::GlStateScope keep;
  detail::set_internal_pass_state();

  // Sky: re-rendered only when the sun or the air changed.
  stats.sky_updated = s.sky.update({.sun_elevation_deg = st.sun_elevation_deg,
                                    .sun_azimuth_deg = st.sun_azimuth_deg,
                                    .turbidity = st.turbidity,
                                    .ground_albedo = 0.2,
                                    .kind = st.sky});
  if (stats.sky_updated) {
    s.dynamic.invalidate();
    if (s.injected) s.injected->invalidate();
  }
  const SkyModel& model = s.sky.model();
  const TextureRef env = s.user_env ? s.user_env->ref() : s.sky.cubemap();
  const float env_scale = s.user_env ? kUserEnvScale : 1.0f;

  // Per-frame constants (frame_constants.hpp).
  const detail::LakeRadiometry light = detail::lake_radiometry(st, model, s.sky.mip_levels());
  // The view from under the water (underwater.hpp): off in the captures,
  // on in the main pass; the lake's own coefficients.
  detail::UnderwaterInputs under{.main_pass = false,
                                 .eye = view.eye,
                                 .water_level_m = kWaterLevel,
                                 .extinction_per_m = light.extinction_per_m,
                                 .water_radiance = light.water_radiance,
                                 .ior = st.ior,
                                 .dispersion = st.dispersion,
                                 .temperature_c = 20.0f,
                                 .salinity_psu = 0.0f,
                                 .sun_dir = light.sun_dir};
  s.underwater.upload(detail::underwater_block(under));
  ScenePass lighting;
  lighting.exposure = light.exposure;
  lighting.sun_dir = light.sun_dir;
  lighting.sun_irradiance = light.sun_irradiance;
  lighting.sky_cubemap = s.sky.cubemap();
  lighting.sky_ambient_lod = light.sky_ambient_lod;
  lighting.visibility_m = light.visibility_m;

  // Caustics on the bed ahead of the camera, before anything draws the bed
  // (the captures and the main pass).
  s.timers.begin(detail::LakeRendererState::stage_caustics);
  if (st.caustics) {
    const float side =
        std::isfinite(s.desc.caustics_extent_m) ? std::clamp(s.desc.caustics_extent_m, 0.5f, 200.0f) : 6.0f;
    CausticsParams cp;
    cp.rect = Caustics::region_for_view(view, side, s.caustics.texture_size());
    cp.water_level_m = kWaterLevel;
    cp.ior = st.ior;
    // Dispersion: the caustic lines per channel, n(lambda) of fresh water at
    // 20 C about the settings' ior (underwater.hpp, as the window's rim).
    if (st.dispersion) cp.ior_rgb = detail::channel_ior(st.ior, true, 20.0f, 0.0f);
    cp.ripple_strength = st.ripple_strength;
    cp.time_s = time_s;
    cp.sun_dir = lighting.sun_dir;
    cp.layers = s.layers;
    cp.gusts = s.gusts;
    cp.heightmap = s.scene.heightmap_texture();
    cp.heightmap_rect = s.scene.heightmap_rect();
    cp.bed_depth_hint_m =
        kWaterLevel - s.scene.heightfield().height_at(cp.rect.x + 0.5f * cp.rect.z, cp.rect.y + 0.5f * cp.rect.w);
    stats.caustics = s.caustics.update(cp);
    detail::set_internal_pass_state();
    if (stats.caustics) {
      lighting.caustics = s.caustics.texture();
      lighting.caustics_rect = s.caustics.rect();
      lighting.caustics_water_level_m = kWaterLevel;
      // The refraction capture sees them when it is next redone (its own
      // schedule: reflection_update_every).
    }
  }

  // The lake's own terrain and objects, drawn through the same hook type a
  // caller's scene uses (marea/gl/scene_hook.hpp).
  const SceneHook own_objects = [&](const ScenePassRequest& r) {
    ScenePass pass = lighting;
    pass.view_proj = r.projection * r.view;
    pass.eye = r.eye;
    pass.clip_plane = r.clip_plane;
    pass.display = r.kind == ScenePassKind::main;
    pass.output = r.output;
    pass.depth = r.depth;
    s.scene.draw(pass);
  };
  // A request carries the light the own objects get (scene_hook.hpp).
  const auto with_lighting = [&](ScenePassRequest& r) {
    r.sun_dir = lighting.sun_dir;
    r.sun_irradiance = lighting.sun_irradiance;
    r.sky_cubemap = lighting.sky_cubemap;
    r.sky_ambient_lod = lighting.sky_ambient_lod;
    r.visibility_m = lighting.visibility_m;
  };
  const bool draw_sky = st.draw_sky;
  // What a reflection capture sees: the sky, the lake's own terrain and
  // objects, then the caller's scene (linear radiance).
  auto draw_scene = [&](const ScenePassRequest& request) {
    if (draw_sky)
      s.sky.draw(request.view, request.projection,
                 {.environment = env,
                  .environment_scale = env_scale,
                  .sun_disc = false,
                  .display = false,
                  .exposure = lighting.exposure});
    ScenePassRequest r = request;
    r.exposure = lighting.exposure;
    with_lighting(r);
    own_objects(r);
    if (s.user_hook) {
      // As the request says: depth LESS with writes, the clip plane on.
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      glDepthMask(GL_TRUE);
      glEnable(GL_CLIP_DISTANCE0);
      s.user_hook(r);
      glDisable(GL_CLIP_DISTANCE0);
    }
    // Whatever the hook changed, the next draws start from known state.
    detail::set_internal_pass_state();
  };

  // Reflection: the lake sees only the interface.
  ReflectionTechnique* technique = &s.static_env;
  if (s.injected) {
    technique = s.injected.get();
  } else if (st.reflection == ReflectionMode::dynamic_cubemap) {
    s.dynamic.set_update_every(st.reflection_update_every);
    technique = &s.dynamic;
  } else {
    s.static_env.set(env, env_scale);
  }
  s.timers.begin(detail::LakeRendererState::stage_reflection);
  {
    ReflectionContext ctx;
    ctx.view = view;
    ctx.viewport = vp;
    ctx.water_level_m = kWaterLevel;
    ctx.frame = s.frame;
    ctx.exposure = lighting.exposure;
    ctx.draw_scene = draw_scene;
    ctx.environment = env;
    ctx.environment_scale = env_scale;
    stats.reflection_updated = technique->update(ctx);
    detail::set_internal_pass_state();
  }
  s.last_technique = technique;

  // Main pass into the caller's framebuffer and viewport, after its opaque
  // pass: the captures above restored the binding; clear only if asked.
  s.timers.end();
  detail::begin_main_pass(keep, vp, target, view);
  s.timers.begin(detail::LakeRendererState::stage_scene);
  under.main_pass = true;
  s.underwater.upload(detail::underwater_block(under));
  ScenePass main = lighting;
  main.view_proj = view.projection * view.view;
  main.eye = view.eye;
  main.display = true;
  main.output = target.output;
  main.depth = view.depth;
  if (draw_sky)
    s.sky.draw(view.view, view.projection,
               {.environment = env,
                .environment_scale = env_scale,
                .sun_disc = !s.user_env,
                .display = true,
                .output = target.output,
                .exposure = main.exposure,
                .depth = view.depth});
  {
    ScenePassRequest r;
    r.kind = ScenePassKind::main;
    r.view = view.view;
    r.projection = view.projection;
    r.eye = view.eye;
    r.depth = view.depth;
    r.exposure = main.exposure;
    r.output = target.output;
    with_lighting(r);
    own_objects(r);
    if (s.user_hook && s.hook_passes == SceneHookPasses::captures_and_main)
      detail::call_hook_in_main_pass(s.user_hook, r, keep, vp);
  }

  // The own objects' depth alone: the water's edge fades into them as into
  // the terrain (objects_depth.hpp, lake/object_edge.glsl).
  s.timers.begin(detail::LakeRendererState::stage_edge);
  const TextureRef objects_depth = s.objects_depth.update(s.scene, main, vp);
  // Water.
  s.timers.begin(detail::LakeRendererState::stage_water);
  LakeDrawParams lp;
  lp.view_proj = main.view_proj;
  lp.eye = view.eye;
  lp.water_level_m = kWaterLevel;
  lp.ior = st.ior;
  lp.exact_fresnel = st.fresnel == FresnelModel::exact;
  lp.ripple_strength = st.ripple_strength;
  lp.time_s = time_s;
  lp.reflection = technique;
  lp.layers = s.layers;
  lp.gusts = s.gusts;
  lp.scene_colour = target.scene_colour;
  lp.scene_depth = target.scene_depth;
  lp.objects_depth = objects_depth;
  lp.objects_viewport = glm::vec4(vp);
  stats.surface_layers = static_cast<int>(s.layers.size());
  lp.heightmap = s.scene.heightmap_texture();
  lp.heightmap_rect = s.scene.heightmap_rect();
  lp.extinction_per_m = light.extinction_per_m;
  lp.water_radiance = light.water_radiance;
  lp.down_transmission = light.down_transmission;
  lp.sun_dir = lighting.sun_dir;
  lp.sun_irradiance = lighting.sun_irradiance;
  lp.sun_glint = !s.user_env;
  lp.display = true;
  lp.output = target.output;
  lp.depth = view.depth;
  lp.exposure = main.exposure;
  s.underwater.upload(detail::underwater_block(under));  // again: a caller's hook may have bound its own there
  s.lake.draw(lp);
  s.timers.end();
  s.timers.end_frame();
  stats.caustics_ms = s.timers.ms(detail::LakeRendererState::stage_caustics);
  stats.reflection_ms = s.timers.ms(detail::LakeRendererState::stage_reflection);
  stats.scene_ms = s.timers.ms(detail::LakeRendererState::stage_scene);
  stats.water_ms = s.timers.ms(detail::LakeRendererState::stage_water);
  stats.edge_ms = s.timers.ms(detail::LakeRendererState::stage_edge);

  stats.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace marea::gl
