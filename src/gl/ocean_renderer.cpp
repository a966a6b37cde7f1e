// OceanRenderer: sky, then the LOD mesh displaced by the simulation's
// cascades and shaded (shaders/ocean/*), into whatever framebuffer is bound.
#include "marea/gl/ocean_renderer.hpp"

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "frame_setup.hpp"
#include "gl_state.hpp"
#include "gl_util.hpp"
#include "marea/gl/ocean_mesh.hpp"
#include "marea/gl/reflection.hpp"
#include "marea/gl/sky.hpp"
#include "marea/sky_model.hpp"
#include "marea/spectrum.hpp"
#include "ocean_renderer_sky.hpp"
#include "scene_refraction.hpp"
#include "settings_clamp.hpp"
#include "surface_layers.hpp"

namespace marea::gl {
namespace {

// Display value per kcd/m^2 at exposure 1 (as the lake scene's).
constexpr float kBaseExposure = 0.08f;
constexpr float kMinEyeHeight = 0.5f;  // m above the mean level
constexpr double kPi = 3.14159265358979323846;

}  // namespace

struct OceanRenderer::Impl {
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
  bool layers_logged = false;          // "surface.bad_layer" said once
  std::set<std::string> scene_logged;  // scene-texture problems said once
  // Reflection techniques: the ocean's sky as it is; with a scene hook, a
  // mipmapped mirrored-eye capture of sky and scene; or the caller's.
  StaticEnvironment sky_reflection;
  std::unique_ptr<DynamicCubemap> scene_reflection;
  std::shared_ptr<ReflectionTechnique> injected;
  const ReflectionTechnique* last_technique = nullptr;

  Impl(const ShaderLibrary& library, const Logger& l, const OceanSceneDesc& d)
      : log(l),
        desc(sanitize(d, l)),
        sky(library, l, desc.sky_face_size),
        ocean_sky(library, l, desc.sky_face_size),
        mesh(desc.mesh),
        shaders(library) {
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
    : impl_(std::make_unique<Impl>(shaders, log, desc)) {}
OceanRenderer::~OceanRenderer() = default;
OceanRenderer::OceanRenderer(OceanRenderer&&) noexcept = default;
OceanRenderer& OceanRenderer::operator=(OceanRenderer&&) noexcept = default;

const OceanSceneDesc& OceanRenderer::desc() const { return impl_->desc; }

bool OceanRenderer::reload_shaders_if_changed() {
  bool any = impl_->sky.reload_if_changed();
  if (any) impl_->ocean_sky.invalidate();
  if (impl_->ocean_sky.reload_if_changed()) any = true;
  for (auto& [module, program] : impl_->programs) any = program.reload_if_changed() || any;
  if (any) {
    if (impl_->scene_reflection) impl_->scene_reflection->invalidate();
    if (impl_->injected) impl_->injected->invalidate();
  }
  return any;
}

void OceanRenderer::set_scene_hook(SceneHook hook) { impl_->hook = std::move(hook); }

void OceanRenderer::set_reflection_technique(std::shared_ptr<ReflectionTechnique> technique) {
  impl_->injected = std::move(technique);
  if (impl_->injected) impl_->program_for(impl_->injected->fragment_module());
}

const ReflectionTechnique* OceanRenderer::reflection_technique() const { return impl_->last_technique; }

bool OceanRenderer::shaders_ok() const {
  return impl_->sky.ok() && impl_->ocean_sky.ok() &&
         std::all_of(impl_->programs.begin(), impl_->programs.end(), [](const auto& p) { return p.second.ok(); });
}

glm::mat4 OceanRenderer::projection(const Camera& camera, float aspect, const DepthConvention& depth) {
  const float near_m = std::isfinite(camera.near_m) ? std::clamp(camera.near_m, 1e-3f, 100.0f) : 0.1f;
  const float fov = std::isfinite(camera.fov_y_deg) ? std::clamp(camera.fov_y_deg, 1.0f, 170.0f) : 55.0f;
  return perspective(glm::radians(fov), aspect, near_m, kInfiniteFar, depth);
}

FrameView OceanRenderer::frame_view(const Camera& camera_in, float aspect, const DepthConvention& depth) {
  Camera camera = camera_in;
  if (!std::isfinite(camera.position.x) || !std::isfinite(camera.position.y) || !std::isfinite(camera.position.z))
    camera.position = glm::vec3(0, 10, 0);
  camera.position.y = std::max(camera.position.y, kMinEyeHeight);
  FrameView v;
  v.view = camera.view();
  v.projection = projection(camera, aspect, depth);
  v.eye = camera.position;
  v.depth = depth;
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
  Impl& s = *impl_;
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
                                              .ground_albedo = 0.2});
  const PreethamSky& model = s.sky.model();
  stats.sky_updated = s.ocean_sky.update(s.sky, st.overcast, preetham_updated) || preetham_updated;
  const glm::dvec3 sun_dir = model.sun_direction();
  const double clear = 1.0 - static_cast<double>(st.overcast);
  // Light reaching the sea: the direct sun is cut by the cloud deck; the
  // overcast sky's own light is what OceanSky put in the cube map.
  const glm::dvec3 e_sun = model.sun_irradiance() * clear;
  const glm::dvec3 e_sky = model.sky_irradiance() * clear + s.ocean_sky.overcast_irradiance() * (1.0 - clear);
  const glm::dvec3 e_down = e_sun * std::max(sun_dir.y, 0.0) + e_sky;

  // Reflection: the ocean sees only the technique. Built in: the sky as it
  // is, or with a scene hook a mirrored-eye capture of the sky and the
  // caller's scene above the water (exact for a flat sea; its mips blur it
  // as the sky's do), every frame.
  const float exposure = st.exposure * kBaseExposure;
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
    ctx.exposure = exposure;
    ctx.draw_scene = [&](const ScenePassRequest& request) {
      s.sky.draw(request.view, request.projection,
                 {.environment = s.ocean_sky.cubemap(),
                  .environment_scale = 1.0f,
                  .sun_disc = false,
                  .display = false,
                  .exposure = exposure});
      if (s.hook) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
        glEnable(GL_CLIP_DISTANCE0);
        s.hook(request);
        glDisable(GL_CLIP_DISTANCE0);
      }
      detail::set_internal_pass_state();
    };
    technique->update(ctx);
    detail::set_internal_pass_state();
  }
  s.last_technique = technique;

  // Main pass into the caller's framebuffer and viewport, after its opaque
  // pass (the sky captures above restored the binding); clear only if asked.
  detail::begin_main_pass(keep, vp, target, view);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // rough reflections read low mips across face edges
  const glm::mat4& proj = view.projection;
  if (st.draw_sky)
    s.sky.draw(view.view, proj,
               {.environment = s.ocean_sky.cubemap(),
                .environment_scale = 1.0f,
                .sun_disc = st.overcast < 0.5f,
                .display = true,
                .output = target.output,
                .exposure = exposure,
                .depth = view.depth,
                .sun_disc_radius_deg = 0.6f});

  // Mesh layout for this camera.
  const OceanMeshDesc& md = s.mesh.desc();
  const OceanMeshLayout layout = ocean_mesh_layout(md, eye.x, eye.y, eye.z);
  stats.vertices = layout.vertices;
  stats.triangles = layout.triangles;
  stats.levels = static_cast<int>(layout.levels.size());
  stats.finest_level = layout.levels.front().level;
  stats.finest_cell_m = layout.levels.front().cell_m;
  stats.outer_extent_m = layout.outer_half_extent_m;

  // Per-frame uniforms.
  const Program& p = s.program_for(technique->fragment_module());
  p.use();
  // Camera-relative: positions arrive as P - eye, so the view's own
  // translation cancels (exactly zero for a view built from `eye`).
  const glm::mat4 view_rel = view.view * glm::translate(glm::mat4(1.0f), eye);
  p.set("u_view_proj_rel", proj * view_rel);
  p.set("u_eye", eye);
  p.set("u_half2", 2.0f * static_cast<float>(md.ring_half_cells));
  p.set("u_skirt_scale", static_cast<float>(md.skirt_scale));
  const SurfaceCascades sim = surface.cascades();
  const bool have_textures = sim.displacement && sim.slope_foam;
  const int cascades = have_textures ? std::min(static_cast<int>(sim.cascades.size()), 8) : 0;
  const int n = std::max(sim.resolution, 1);
  p.set("u_cascades", cascades);
  p.set("u_resolution", static_cast<float>(n));
  p.set("u_max_lod", static_cast<float>(std::log2(static_cast<double>(n))));
  double m0 = 0;
  for (int c = 0; c < cascades; ++c) {
    const CascadeInfo& info = sim.cascades[static_cast<size_t>(c)];
    const double patch = info.patch_size_m;
    double k_lo = 2 * kPi / patch, k_hi = kPi * n / patch;
    if (info.k_max_rad_per_m > 0) {
      k_lo = std::max(info.k_min_rad_per_m, 2 * kPi / patch);
      k_hi = std::max(info.k_max_rad_per_m, k_lo * 1.0001);
    }
    auto element = [c](const char* array) {
      char name[48];
      std::snprintf(name, sizeof name, "%s[%d]", array, c);
      return std::string(name);
    };
    p.set(element("u_inv_patch"), static_cast<float>(1.0 / patch));
    p.set(element("u_texel_m"), static_cast<float>(patch / n));
    p.set(element("u_longest_m"), static_cast<float>(2 * kPi / k_lo));
    p.set(element("u_slope_var"), static_cast<float>(info.slope_variance));
    p.set(element("u_log_band"), static_cast<float>(std::log(k_hi / k_lo)));
    stats.resolved_mss += info.slope_variance;
    m0 += info.height_variance_m2;
  }
  // Cox & Munk's clean-surface mean-square slope is the whole sea's; what
  // the cascades do not hold is the sub-cascade (capillary) band.
  stats.sub_cascade_mss = std::max(cox_munk_mean_square_slope(sim.wind_speed_mps) - stats.resolved_mss, 0.0);
  p.set("u_sub_mss", static_cast<float>(stats.sub_cascade_mss));
  p.set("u_hs", static_cast<float>(4.0 * std::sqrt(m0)));
  p.set_texture("u_displacement", 0, GL_TEXTURE_2D_ARRAY, sim.displacement.id);
  p.set_texture("u_slope_foam", 1, GL_TEXTURE_2D_ARRAY, sim.slope_foam.id);
  p.set_texture("u_sky", 2, GL_TEXTURE_CUBE_MAP, s.ocean_sky.cubemap());
  const std::vector<SurfaceLayer> layers = detail::usable_layers(surface.layers(), s.log, s.layers_logged);
  detail::bind_surface_layers(p, layers, 3);
  stats.surface_layers = static_cast<int>(layers.size());
  constexpr int kSceneUnit = 3 + detail::kSurfaceLayerUnits;
  detail::bind_scene_refraction(p, target.scene_colour, target.scene_depth, view.projection * view.view, view.eye,
                                view.depth, kSceneUnit, s.log, s.scene_logged);
  technique->bind(p, kSceneUnit + detail::kSceneRefractionUnits);
  p.set("u_sky_ambient_lod", static_cast<float>(std::max(0, s.ocean_sky.mip_levels() - 2)));
  p.set("u_visibility_m", st.visibility_m > 0 ? st.visibility_m : 75000.0f / st.turbidity);
  p.set("u_sun_dir", glm::vec3(sun_dir));
  p.set("u_sun_irradiance", glm::vec3(e_sun));
  p.set("u_sky_irradiance", glm::vec3(e_sky));
  p.set("u_ior", st.ior);
  p.set("u_fresnel_exact", st.fresnel == FresnelModel::exact ? 1 : 0);
  // Water-leaving radiance L_w = Rrs E_d (the definition of the remote-sensing reflectance).
  p.set("u_body_radiance", glm::vec3(glm::dvec3(st.body_reflectance_per_sr) * e_down));
  p.set("u_absorption", st.absorption_per_m);
  p.set("u_subsurface", st.subsurface);
  p.set("u_foam_intensity", st.foam_intensity);
  p.set("u_foam_albedo", st.foam_albedo);
  p.set("u_foam_threshold", st.foam_jacobian_threshold);
  p.set("u_foam_softness", st.foam_softness);
  p.set("u_time", static_cast<float>(std::fmod(time_s, 3600.0)));
  const int flags = (st.sun_specular ? 1 : 0) | (st.sky_reflection ? 2 : 0) | (st.body_colour ? 4 : 0) |
                    (st.subsurface_scattering ? 8 : 0) | (st.foam ? 16 : 0) | (st.aerial_perspective ? 32 : 0) |
                    (st.pixel_normals ? 64 : 0) | (st.unresolved_roughness ? 128 : 0);
  p.set("u_flags", flags);
  p.set("u_display", detail::display_mode(true, target.output));
  p.set("u_exposure", exposure);

  // Draw every level, finest first (front to back for early depth rejection), then the skirt.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(detail::depth_lequal(view.depth));
  glBindVertexArray(s.mesh.vertex_array());
  const OceanMeshGeometry& g = s.mesh.geometry();
  auto draw_all = [&] {
    for (const OceanMeshLevel& lv : layout.levels) {
      p.set("u_centre", glm::vec2(static_cast<float>(lv.centre_x_m), static_cast<float>(lv.centre_z_m)));
      p.set("u_cell", static_cast<float>(lv.cell_m));
      p.set("u_morph_start", static_cast<float>(lv.morph_start_m));
      p.set("u_morph_end", static_cast<float>(lv.morph_end_m));
      p.set("u_alt_morph", static_cast<float>(lv.altitude_morph));
      s.mesh.draw(lv.full ? g.full : g.ring[static_cast<size_t>(lv.parity)]);
    }
    s.mesh.draw(g.skirt);  // with the outermost level's uniforms
  };
  p.set("u_wire", 0);
  draw_all();
  if (st.wireframe) {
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

  stats.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace marea::gl
