// OceanRenderer: sky, then the LOD mesh displaced by the simulation's
// cascades and shaded (shaders/ocean/*), into whatever framebuffer is bound.
#include "marea/gl/ocean_renderer.hpp"

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "frame_constants.hpp"
#include "frame_setup.hpp"
#include "gl_state.hpp"
#include "gl_util.hpp"
#include "gust_binding.hpp"
#include "ocean_bed.hpp"
#include "marea/azimuth.hpp"
#include "marea/foam.hpp"
#include "marea/gl/ocean_mesh.hpp"
#include "marea/gl/reflection.hpp"
#include "marea/gl/sky.hpp"
#include "marea/sky_model.hpp"
#include "ocean_renderer_sky.hpp"
#include "scene_refraction.hpp"
#include "settings_clamp.hpp"
#include "surface_layers.hpp"
#include "underwater.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl {
namespace {

// The eye may go under the sea (common/underwater_surface.glsl); the
// floor only keeps it out of the abyss (the deepest ocean is ~11 km).
constexpr float kMinEyeHeight = -11000.0f;  // m, from the mean level

// What the per-frame constants need of the surface's cascades
// (frame_constants.hpp): those drawn (none without textures: a flat sea)
// and their bands.
detail::OceanSimStats simulation_stats(const SurfaceCascades& sim) {
  detail::OceanSimStats st;
  st.resolution = sim.resolution;
  const bool have_textures = sim.displacement && sim.slope_foam;
  const int cascades = have_textures ? std::min(static_cast<int>(sim.cascades.size()), detail::kMaxCascades) : 0;
  for (int c = 0; c < cascades; ++c) {
    const CascadeInfo& info = sim.cascades[static_cast<size_t>(c)];
    detail::CascadeStats cs;
    cs.patch_m = info.patch_size_m;
    cs.has_band = info.k_max_rad_per_m > 0;  // (0, 0): the patch's own band
    cs.k_min_rad_per_m = info.k_min_rad_per_m;
    cs.k_max_rad_per_m = info.k_max_rad_per_m;
    cs.slope_variance = info.slope_variance;
    cs.height_variance_m2 = info.height_variance_m2;
    st.cascades.push_back(cs);
  }
  st.wind_speed_mps = sim.wind_speed_mps;
  st.has_unresolved_mss = sim.has_unresolved_mss;
  st.unresolved_mss = sim.unresolved_mss;
  return st;
}

}  // namespace

struct detail::OceanRendererState {
  Logger log;
  OceanSceneDesc desc;
  Sky sky;
  OceanSky ocean_sky;
  OceanMeshBuffers mesh;
  ShaderLibrary shaders;
  // One program per reflection module linked in (marea/gl/reflection.hpp).
  std::map<std::string, Program> programs;
  uint64_t frame = 0;
  detail::ClampLogged clamp_logged;
  SceneHook hook;
  SceneHookPasses hook_passes = SceneHookPasses::captures;
  bool layers_logged = false;          // "surface.bad_layer" said once
  SurfaceGusts gusts;                  // set_gusts(); none by default
  bool gusts_logged = false;           // "surface.bad_gusts" said once
  detail::SceneRefractionState scene_logged;  // scene-texture problems said once, the SceneRefraction block
  // Reflection techniques: the ocean's sky as it is; with a scene hook, a
  // mipmapped mirrored-eye capture of sky and scene; or the caller's.
  StaticEnvironment sky_reflection;
  std::unique_ptr<DynamicCubemap> scene_reflection;
  std::shared_ptr<ReflectionTechnique> injected;
  UniformBuffer<UnderwaterBlock> underwater{kUnderwaterBinding};  // common/underwater.glsl
  const ReflectionTechnique* last_technique = nullptr;
  detail::UniformBuffer<detail::OceanFrameBlock> frame_block{detail::kOceanFrameBinding};
  detail::UniformBuffer<detail::ScenePassBlock> pass_block{detail::kScenePassBinding};
  detail::UniformBuffer<detail::DisplayBlock> display_block{detail::kDisplayBinding};
  detail::UniformBuffer<detail::SurfaceLayersBlock> layers_block{detail::kSurfaceLayersBinding};
  detail::OceanBed bed;  // a shallow sea's bed and its caustics (ocean_bed.hpp)

  OceanRendererState(const ShaderLibrary& library, const Logger& l, const OceanSceneDesc& d)
      : log(l),
        desc(sanitize(d, l)),
        sky(library, l, desc.sky_face_size),
        ocean_sky(library, l, desc.sky_face_size),
        mesh(desc.mesh),
        shaders(library),
        bed(library, l, desc) {
    program_for(StaticEnvironment::module_path());
  }

  const Program& program_for(const std::string& module) {
    auto it = programs.find(module);
    if (it == programs.end())
      it = programs
               .emplace(module, Program::build({.name = "ocean", .stages = {"ocean/ocean.vert", "ocean/ocean.frag"}, .defines = {}}, {module}, shaders, log))
               .first;
    return it->second;
  }

  static OceanSceneDesc sanitize(OceanSceneDesc d, const Logger& l) {
    if (const Result<void> ok = validate(d.mesh); !ok) {
      l.error("ocean.bad_parameter", ok.error().message + "; using the default mesh");
      d.mesh = OceanMeshDesc{};
    }
    d.sky_face_size = std::clamp(d.sky_face_size, 16, 1024);
    return d;
  }
};

OceanRenderer::OceanRenderer(const ShaderLibrary& shaders, const Logger& log, const OceanSceneDesc& desc)
    : impl_(std::make_unique<detail::OceanRendererState>(shaders, log, desc)) {}
OceanRenderer::~OceanRenderer() = default;
OceanRenderer::OceanRenderer(OceanRenderer&&) noexcept = default;
OceanRenderer& OceanRenderer::operator=(OceanRenderer&&) noexcept = default;

const OceanSceneDesc& OceanRenderer::desc() const { return impl_->desc; }

bool OceanRenderer::reload_shaders_if_changed() {
  bool any = impl_->sky.reload_if_changed();
  if (any) impl_->ocean_sky.invalidate();
  if (impl_->ocean_sky.reload_if_changed()) any = true;
  for (auto& [module, program] : impl_->programs) any = program.reload_if_changed() || any;
  any = impl_->bed.reload_if_changed() || any;
  if (any) {
    if (impl_->scene_reflection) impl_->scene_reflection->invalidate();
    if (impl_->injected) impl_->injected->invalidate();
  }
  return any;
}

void OceanRenderer::set_scene_hook(SceneHook hook, SceneHookPasses passes) {
  impl_->hook = std::move(hook);
  impl_->hook_passes = passes;
}
void OceanRenderer::set_gusts(const SurfaceGusts& gusts) {
  impl_->gusts = detail::usable_gusts(gusts, impl_->log, impl_->gusts_logged);
}

void OceanRenderer::set_reflection_technique(std::shared_ptr<ReflectionTechnique> technique) {
  impl_->injected = std::move(technique);
  if (impl_->injected) impl_->program_for(impl_->injected->fragment_module());
}

const ReflectionTechnique* OceanRenderer::reflection_technique() const { return impl_->last_technique; }

const char* to_string(OceanAov a) {
  switch (a) {
    case OceanAov::none: return "none";
    case OceanAov::foam_height_depth: return "foam_height_depth";
    case OceanAov::normal: return "normal";
  }
  return "?";
}

bool OceanRenderer::shaders_ok() const {
  return impl_->sky.ok() && impl_->ocean_sky.ok() && impl_->bed.ok() &&
         std::all_of(impl_->programs.begin(), impl_->programs.end(), [](const auto& p) { return p.second.ok(); });
}

// The maths is marea::Camera's (GL-free, tests/sim/camera_test.cpp).
glm::mat4 OceanRenderer::projection(const Camera& camera, float aspect, const DepthConvention& depth) {
  return camera.infinite_projection(aspect, depth);
}

FrameView OceanRenderer::frame_view(const Camera& camera, float aspect, const DepthConvention& depth) {
  FrameView v = camera.infinite_frame_view(aspect, kMinEyeHeight, depth);
  // Camera::view() looks from the position toward position + forward, both
  // floats: 10^7 m from the origin that target is on a 1 m grid and the view
  // turns by tens of degrees. The rotation is the same camera's at the
  // origin (exact at any distance), then the translation to the eye.
  Camera at_origin = camera;
  at_origin.position = glm::vec3(0.0f);
  v.view = at_origin.view() * glm::translate(glm::mat4(1.0f), -v.eye);
  return v;
}

OceanFrameStats OceanRenderer::render(const Camera& camera, const OceanRenderSettings& settings,
                                      const SurfaceInputs& sim, double time_s, const FrameTarget& target) {
  float aspect = 1.0f;
  const FrameTarget t = detail::resolve_target(target, aspect);
  return render(frame_view(camera, aspect), settings, sim, time_s, t);
}

OceanFrameStats OceanRenderer::render(const FrameView& view, const OceanRenderSettings& in,
                                      const SurfaceInputs& surface, double time_s, const FrameTarget& target) {
  const auto t0 = std::chrono::steady_clock::now();
  detail::OceanRendererState& s = *impl_;
  OceanFrameStats stats;
  stats.frame = ++s.frame;
  const std::optional<glm::ivec4> frame_vp = detail::frame_viewport("ocean", view, target, s.log);
  if (!frame_vp) return stats;
  const glm::ivec4 vp = *frame_vp;
  // Settings, clamped to their documented ranges; NaN and infinities take
  // the struct's default, the one documented value per setting.
  const OceanRenderSettings st = detail::clamp_settings(in, s.log, s.clamp_logged);
  if (!std::isfinite(time_s)) time_s = 0;
  const glm::vec3 eye = view.eye;

  // Everything changed below is restored as found (marea/gl/frame.hpp).
  const detail::GlStateScope keep;
  detail::set_internal_pass_state();

  // Sky: Preetham cube map, then the ocean's (overcast blend, sea below the horizon).
  const bool preetham_updated = s.sky.update({.sun_elevation_deg = st.sun_elevation_deg,
                                              .sun_azimuth_deg = st.sun_azimuth_deg,
                                              .turbidity = st.turbidity,
                                              .ground_albedo = 0.2,
                                              .kind = st.sky});
  const detail::OceanRadiometry light =
      detail::ocean_radiometry(st, s.sky.model(), overcast_irradiance_of(s.sky.model()));
  // Per-frame constants (frame_constants.hpp) for the OceanFrame and
  // ScenePass blocks; the sea's slopes and body colour also set what the
  // sky map shows below the horizon (ocean/sea_below_horizon.glsl).
  const OceanMeshDesc& md = s.mesh.desc();
  const SurfaceCascades sim = surface.cascades();
  const detail::OceanFrameConstants k = detail::ocean_frame_constants(st, view, light, simulation_stats(sim), md,
                                                                      {.mip_levels = s.ocean_sky.mip_levels()}, time_s);
  const SeaBelowHorizon below{.mss = static_cast<float>(k.resolved_mss + k.sub_cascade_mss),
                              .body_radiance = k.frame.u_body_radiance,
                              .ior = st.ior,
                              .fresnel_exact = st.fresnel == FresnelModel::exact};
  stats.sky_updated = s.ocean_sky.update(s.sky, st.overcast, below, preetham_updated) || preetham_updated;
  // The view from under the sea (underwater.hpp): off in the captures, on
  // in the main pass; the ocean's own attenuation and body radiance (as the
  // OceanFrame block's u_absorption and u_body_radiance: marea/water_optics.hpp),
  // seawater's n(lambda).
  const optics::WaterOptics water = detail::water_optics_of(st.water_turbidity);
  detail::UnderwaterInputs under{
      .main_pass = false,
      .eye = eye,
      .water_level_m = 0.0f,
      .extinction_per_m = glm::vec3(water.extinction_per_m),
      .water_radiance = glm::vec3(optics::body_radiance(water, detail::ocean_downwelling(light, st.ior))),
      .ior = st.ior,
      .dispersion = st.dispersion,
      .temperature_c = 20.0f,
      .salinity_psu = 35.0f,
      .sun_dir = glm::vec3(light.sun_dir)};
  s.underwater.upload(detail::underwater_block(under));

  // Reflection: the ocean sees only the technique. Built in: the sky as it
  // is, or with a scene hook a mirrored-eye capture of the sky and the
  // caller's scene above the water (exact for a flat sea; its mips blur it
  // as the sky's do), every frame.
  // A hook's request carries the light the ocean's objects would get
  // (scene_hook.hpp): the sun through the cloud deck, the ocean's sky.
  const auto with_lighting = [&](ScenePassRequest& r) {
    r.sun_dir = glm::vec3(light.sun_dir);
    r.sun_irradiance = glm::vec3(light.e_sun);
    r.sky_cubemap = s.ocean_sky.cubemap();
    r.sky_ambient_lod = static_cast<float>(std::max(0, s.ocean_sky.mip_levels() - 2));  // as the ocean's ambient
    r.visibility_m = 25000.0f;
  };
  ReflectionTechnique* technique = &s.sky_reflection;
  s.sky_reflection.set(s.ocean_sky.cubemap(), 1.0f, s.ocean_sky.face_size(), s.ocean_sky.mip_levels());
  if (s.injected) {
    technique = s.injected.get();
  } else if (s.hook) {
    if (!s.scene_reflection || s.scene_reflection->face_size() != s.ocean_sky.face_size())
      s.scene_reflection = std::make_unique<DynamicCubemap>(DynamicCubemapDesc{.face_size = s.ocean_sky.face_size(),
                                                                               .update_every = 1,
                                                                               .mipmaps = true,
                                                                               .refraction = false,
                                                                               .far_m = 20000.0f});
    technique = s.scene_reflection.get();
  }
  if (technique != &s.sky_reflection) {
    // What a capture sees: the ocean's sky (linear radiance, no disc: the
    // sun is the shader's lobe), then the caller's scene.
    ReflectionContext ctx;
    ctx.view = view;
    ctx.viewport = vp;
    ctx.water_level_m = 0.0f;
    ctx.frame = s.frame;
    ctx.exposure = light.exposure;
    ctx.environment = s.ocean_sky.cubemap();
    ctx.draw_scene = [&](const ScenePassRequest& request) {
      s.sky.draw(request.view, request.projection,
                 {.environment = s.ocean_sky.cubemap(),
                  .environment_scale = 1.0f,
                  .sun_disc = false,
                  .display = false,
                  .exposure = light.exposure});
      if (s.hook) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glEnable(GL_CLIP_DISTANCE0);
        ScenePassRequest r = request;
        with_lighting(r);
        s.hook(r);
        glDisable(GL_CLIP_DISTANCE0);
      }
      detail::set_internal_pass_state();
    };
    technique->update(ctx);
    detail::set_internal_pass_state();
  }
  s.last_technique = technique;

  // A shallow sea's bed: the caustics of this frame's surface on it, before
  // the main pass (ocean_bed.hpp).
  const std::vector<SurfaceLayer> layers = detail::usable_layers(surface.layers(), s.log, s.layers_logged);
  if (st.aov == OceanAov::none) s.bed.update(view, st, glm::vec3(light.sun_dir), sim, layers, stats);

  // Main pass into the caller's framebuffer and viewport, after its opaque
  // pass (the sky captures above restored the binding); clear only if asked.
  detail::begin_main_pass(keep, vp, target, view);
  under.main_pass = true;
  s.underwater.upload(detail::underwater_block(under));
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // rough reflections read low mips across face edges
  const bool aov = st.aov != OceanAov::none;  // values, not radiance: no sky, no hook
  if (st.draw_sky && !aov)
    s.sky.draw(view.view, view.projection,
               {.environment = s.ocean_sky.cubemap(),
                .environment_scale = 1.0f,
                .sun_disc = light.sun_disc,
                .display = true,
                .output = target.output,
                .exposure = light.exposure,
                .depth = view.depth});
  if (s.hook && s.hook_passes == SceneHookPasses::captures_and_main && !aov) {
    ScenePassRequest r;
    r.kind = ScenePassKind::main;
    r.view = view.view;
    r.projection = view.projection;
    r.eye = view.eye;
    r.depth = view.depth;
    r.exposure = light.exposure;
    r.output = target.output;
    with_lighting(r);
    detail::call_hook_in_main_pass(s.hook, r, keep, vp);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  }

  // Mesh layout for this camera.
  const OceanMeshLayout layout = ocean_mesh_layout(md, eye.x, eye.y, eye.z);
  stats.vertices = layout.vertices;
  stats.triangles = layout.triangles;
  stats.levels = static_cast<int>(layout.levels.size());
  stats.finest_level = layout.levels.front().level;
  stats.finest_cell_m = layout.levels.front().cell_m;
  stats.outer_extent_m = layout.outer_half_extent_m;

  // The per-frame constants (above) into the OceanFrame and ScenePass
  // blocks; the samplers, the output mode and the per-level values stay uniforms.
  stats.resolved_mss = k.resolved_mss;
  stats.sub_cascade_mss = k.sub_cascade_mss;
  s.frame_block.upload(k.frame);
  s.pass_block.upload(k.pass);
  s.display_block.upload(detail::display_block(true, target.output, light.exposure));
  s.underwater.upload(detail::underwater_block(under));  // again: a caller's hook may have bound its own there
  if (!aov) s.bed.draw(view, st, s.ocean_sky.cubemap());
  const Program& p = s.program_for(technique->fragment_module());
  p.use();
  p.set_texture("u_displacement", 0, GL_TEXTURE_2D_ARRAY, sim.displacement.id);
  p.set_texture("u_slope_foam", 1, GL_TEXTURE_2D_ARRAY, sim.slope_foam.id);
  // The sky for ambient light and haze (common/lighting.glsl); the extra
  // surface layers' maps from unit 3, the caller's scene textures, then the
  // reflection technique's.
  p.set_texture("u_sky", 2, s.ocean_sky.cubemap());
  detail::bind_surface_layers(p, layers, 3, s.layers_block);
  stats.surface_layers = static_cast<int>(layers.size());
  constexpr int kSceneUnit = 3 + detail::kSurfaceLayerUnits;
  detail::bind_scene_refraction(p, target.scene_colour, target.scene_depth, view.projection * view.view, view.eye,
                                view.depth, kSceneUnit, s.log, s.scene_logged);
  // Gusts (gust_binding.hpp has the unit table), the bed's caustics, then the technique.
  constexpr int kGustUnit = kSceneUnit + detail::kSceneRefractionUnits;
  constexpr int kBedUnit = kGustUnit + detail::kGustUnits;
  static_assert(kBedUnit + 1 + 2 <= detail::kSavedUnits, "the built-in techniques' 2 units are saved");
  detail::bind_gusts(p, s.gusts, kGustUnit);
  s.bed.bind(p, kBedUnit, st);
  technique->bind(p, kBedUnit + 1);

  // The eye reduced modulo each cascade's period, in double (surface.glsl).
  const double eye_x = static_cast<double>(eye.x), eye_z = static_cast<double>(eye.z);
  for (int c = 0; c < std::min(static_cast<int>(sim.cascades.size()), detail::kMaxCascades); ++c) {
    const double patch = sim.cascades[static_cast<size_t>(c)].patch_size_m;
    p.set("u_eye_phase[" + std::to_string(c) + "]", detail::eye_phase(eye_x, eye_z, patch));
  }
  // The one foam state and how it is drawn (ocean/foam_look.glsl).
  p.set("u_foam_cascade", std::clamp(sim.foam_cascade, 0, std::max(static_cast<int>(sim.cascades.size()) - 1, 0)));
  p.set("u_foam_wind", glm::vec2(azimuth_direction(sim.wind_direction_deg)));

  // Draw every level, finest first (front to back for early depth rejection), then the skirt.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(detail::depth_lequal(view.depth));
  // Where a caller's object pierces the sea the water's alpha fades it
  // into the object (common/water_edge.glsl); alpha is 1 everywhere else.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBlendEquation(GL_FUNC_ADD);
  glBindVertexArray(s.mesh.vertex_array().id);
  const OceanMeshGeometry& g = s.mesh.geometry();
  auto draw_all = [&] {
    for (const OceanMeshLevel& lv : layout.levels) {
      // Camera-relative, from doubles (surface.glsl: precision far from the origin).
      p.set("u_centre_rel", glm::vec2(static_cast<float>(lv.centre_x_m - eye_x), static_cast<float>(lv.centre_z_m - eye_z)));
      p.set("u_cell", static_cast<float>(lv.cell_m));
      p.set("u_morph_start", static_cast<float>(lv.morph_start_m));
      p.set("u_morph_end", static_cast<float>(lv.morph_end_m));
      p.set("u_alt_morph", static_cast<float>(lv.altitude_morph));
      s.mesh.draw(lv.full ? g.full : g.ring[static_cast<size_t>(lv.parity)]);
    }
    s.mesh.draw(g.skirt);  // with the outermost level's uniforms
  };
  p.set("u_wire", 0);
  p.set("u_aov", static_cast<int>(st.aov));
  draw_all();
  p.set("u_aov", 0);
  if (st.wireframe && !aov) {
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    p.set("u_wire", 1);
    draw_all();
    p.set("u_wire", 0);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  }
  glBindVertexArray(0);

  s.bed.end_frame(stats);
  stats.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace marea::gl
