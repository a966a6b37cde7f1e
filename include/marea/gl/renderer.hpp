// marea/gl/renderer.hpp -- the lake scene renderer: procedural sky, terrain
// basin, objects, and the reflecting/refracting lake (the thesis's "Crear
// Lago"), drawn as a guest into the caller's frame: the bound framebuffer
// (a window or an offscreen FBO, marea/gl/render_target.hpp), the caller's
// viewport, view, projection and depth convention (marea/view.hpp), after
// the caller's opaque pass and depth-tested against it (marea/gl/frame.hpp).
//
// What it does NOT do: it never creates a window or a context, never reads
// input, never prints; never clears unless asked; the ocean has its own
// renderer. It owns its GL objects, so construct and destroy it with the
// context current.
//
// Usage (a viewer's frame loop, a frame of its own):
//   marea::gl::ShaderLibrary shaders(log);
//   marea::gl::LakeRenderer lake(shaders, log);           // {} = default scene
//   lake.set_environment(marea::gl::Texture::load_environment(path, log)); // optional
//   marea::gl::LakeSettings s;                             // defaults documented below
//   s.sun_elevation_deg = 12; s.fresnel = marea::gl::FresnelModel::exact;
//   glBindFramebuffer(GL_FRAMEBUFFER, 0);
//   marea::gl::FrameStats st = lake.render(camera, s, time_s, {.viewport = {0, 0, w, h},
//                                                              .clear = marea::gl::ClearMode::all});
//   lake.reload_shaders_if_changed();                      // hot reload, e.g. once a frame
// In an engine's frame (its FBO and viewport bound, its opaque pass drawn):
//   lake.render(marea::FrameView{.view = V, .projection = P, .eye = eye, .depth = dc}, s, time_s);
//
// GL state contract of render(): as written in marea/gl/frame.hpp -- every
// piece of state it sets is restored as found; GL_TEXTURE_CUBE_MAP_SEAMLESS
// is read, not set (the lake's cube maps are sampled at mip 0).
//
// Errors: shader problems fall back to visible programs (see program.hpp)
// and are logged; a fallback environment texture is rejected with
// "lake.env_rejected" and the procedural sky stays. Settings out of range
// (NaN, ior <= 0, ...) are clamped to the documented ranges and logged once
// per field as "lake.setting_clamped".
// Thread safety: GL thread only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "marea/camera.hpp"
#include "marea/gl/caustics.hpp"
#include "marea/gl/frame.hpp"
#include "marea/gl/gust_layer.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/reflection.hpp"
#include "marea/gl/scene_hook.hpp"
#include "marea/gl/surface_inputs.hpp"
#include "marea/gl/texture.hpp"
#include "marea/log.hpp"
#include "marea/sky_model.hpp"
#include "marea/view.hpp"

namespace marea::gl {

enum class FresnelModel { schlick, exact };
enum class ReflectionMode {
  dynamic_cubemap,     // the scene rendered into a cube map from the lake ("Generar mapa de reflexion")
  static_environment,  // the sky (or the user's environment) only
};
const char* to_string(FresnelModel m);
const char* to_string(ReflectionMode m);

// Everything a viewer may change from frame to frame. Every field has a
// default; ranges in the comments (values outside are clamped).
struct LakeSettings {
  // Sun and sky: the physical atmosphere (marea/atmosphere_sky.hpp) or Preetham et al. 1999.
  SkyKind sky = SkyKind::physical;
  float sun_elevation_deg = 18.0f;  // -10..90, above the horizon
  float sun_azimuth_deg = 200.0f;   // -720..720 (a turn repeats), clockwise from north (-Z) seen from above: 90 = east (+X)
  float turbidity = 2.5f;           // 1.7..10 (Preetham's range); 2 = very clear, 6 = hazy; the physical sky's aerosols too
  float exposure = 1.0f;            // 0.01..100, multiplier of the lake's base exposure (0.06 per kcd/m^2)
  // Water optics.
  float ior = 1.333f;  // 1.0..3.0, refractive index of the water (n2; air is n1 = 1)
  FresnelModel fresnel = FresnelModel::schlick;
  float ripple_strength = 0.6f;  // 0..4; 0 = a perfect mirror, 1 = RMS slope 0.1 (a light breeze)
  // 0..10: what the water holds besides itself (dissolved matter, particles):
  // 0 = pure water, 1 = a clear lake (c(550) ~ 0.4 /m), 10 = murky
  // (c(550) ~ 3.4 /m). Absorption, scattering and the body colour follow
  // from it (marea/water_optics.hpp).
  float water_turbidity = 1.0f;  // 0..10
  // Dispersion of light: refraction per RGB channel with Quan & Fry's
  // n(650/550/450 nm, 20 C, fresh water) about `ior` (marea/water_ior.hpp):
  // the coloured rim of Snell's window seen from under the water.
  bool dispersion = false;
  bool caustics = true;          // sunlight focused by the ripples on the bed (marea/gl/caustics.hpp)
  // Reflection.
  ReflectionMode reflection = ReflectionMode::dynamic_cubemap;
  int reflection_update_every = 1;  // 1..1000 frames between dynamic cube map updates
  bool draw_sky = true;             // false: no sky; what the caller drew (or cleared) stays behind the scene
};

// Scene construction (fixed for the renderer's life).
struct LakeSceneDesc {
  uint32_t seed = 7;               // terrain noise
  int sky_face_size = 128;         // 16..1024, RGBA16F sky cube map
  int reflection_face_size = 256;  // 16..2048, RGBA16F dynamic reflection cube map
  int terrain_resolution = 192;    // 16..1024 vertices per side of the heightfield
  float terrain_size_m = 900.0f;   // side of the square terrain
  float lake_radius_m = 75.0f;     // shoreline radius of the basin
  float lake_depth_m = 6.0f;       // deepest point
  bool objects = true;             // posts, rock and buoy
  // Caustics (marea/gl/caustics.hpp): the square of bed ahead of the camera
  // they cover, the surface grid and the texture; the ripples shorter than
  // ~3 grid cells (side / grid) focus no light.
  float caustics_extent_m = 6.0f;  // 0.5..200 (the grid's cell: 2.6 cm, ripples from ~10 cm on focus light)
  int caustics_grid = 256;         // 2..2048 vertices per side
  int caustics_texture = 512;      // 16..4096 texels per side
};

struct FrameStats {
  double cpu_ms = 0;                // time spent in render() on the CPU (submission, not GPU time)
  bool sky_updated = false;         // the sky cube map was re-rendered (sun or turbidity changed)
  bool reflection_updated = false;  // the reflection technique re-rendered its maps this frame
  int surface_layers = 0;           // extra displacement layers drawn
  bool caustics = false;            // the caustics texture was drawn this frame
  uint64_t frame = 0;               // frames rendered so far, this one included
  // The frame's passes, GPU milliseconds (GpuStageTimers: the most recent
  // result, frames late on real GPUs; on software rasterisers glFinish and
  // the CPU clock, exact and blocking); -1 until one is known, 0 for a
  // pass not drawn that frame.
  double caustics_ms = -1;          // the caustics texture
  double reflection_ms = -1;        // the reflection technique's captures (cube map or planar)
  double scene_ms = -1;             // the main view's sky, terrain, objects and scene hook
  double water_ms = -1;             // the water surface
  double edge_ms = -1;              // the own objects' depth for their soft waterline (lake/object_edge.glsl)
};

namespace detail {
struct LakeRendererState;  // src/gl/renderer.cpp
}  // namespace detail

class LakeRenderer {
 public:
  // Builds programs, sky, terrain, objects and the lake. Never fails: bad
  // shaders give visible fallbacks (logged).
  LakeRenderer(const ShaderLibrary& shaders, const Logger& log, const LakeSceneDesc& desc = {});
  ~LakeRenderer();
  LakeRenderer(LakeRenderer&&) noexcept;
  LakeRenderer& operator=(LakeRenderer&&) noexcept;

  // Replaces the procedural sky with a user environment cube map (takes
  // ownership). A texture with fallback() true, or not a cube map, is
  // rejected: logged "lake.env_rejected" naming the reason, procedural sky
  // kept, returns false.
  bool set_environment(Texture environment);
  void clear_environment();  // back to the procedural sky
  bool has_user_environment() const;

  // Draws one frame into the currently bound draw framebuffer, which needs
  // a depth buffer, inside target.viewport (or the bound GL_VIEWPORT), with
  // the caller's view, projection, eye and depth convention: sky on the far
  // plane where nothing is drawn, terrain, objects and water depth-tested
  // against (and writing) the caller's depth. Clears only as target.clear
  // says (default: nothing). time_s drives the ripples.
  // @errors an empty viewport logs "lake.bad_viewport", a non-finite view
  // "lake.bad_view"; nothing is drawn. Settings are clamped (see above).
  // @thread_safety GL thread, context current.
  FrameStats render(const FrameView& view, const LakeSettings& settings, double time_s,
                    const FrameTarget& target = {});
  // Convenience: the Camera's view and projection (GL -1..1, finite far
  // plane) for the viewport's aspect, then render(FrameView) as above.
  FrameStats render(const Camera& camera, const LakeSettings& settings, double time_s,
                    const FrameTarget& target = {});
  // The FrameView render(Camera) uses: camera.view(), the camera's
  // perspective in `depth`'s convention, eye = camera.position: the GL-free
  // Camera::frame_view (marea/camera.hpp), wrapped.
  static FrameView frame_view(const Camera& camera, float aspect, const DepthConvention& depth = {});

  // The caller's scene in the lake's reflection and refraction captures
  // (ReflectionMode::dynamic_cubemap): called for every capture face after
  // the lake's own terrain and objects, which are drawn through a built-in
  // hook of the same type (marea/gl/scene_hook.hpp). An empty function
  // removes it. The captures are redone on the next frame.
  // @thread_safety GL thread.
  void set_scene_hook(SceneHook hook, SceneHookPasses passes = SceneHookPasses::captures);

  // Forces the dynamic reflection to update on the next frame.
  void invalidate_reflection();

  // An injected reflection technique (marea/gl/reflection.hpp) replaces the
  // built-in one LakeSettings::reflection picks, until reset with nullptr.
  // Its update() is called every frame with the lake's captures (sky,
  // terrain, objects, then the scene hook) behind draw_scene; its module is
  // linked into the water program the first time it is seen.
  // @thread_safety GL thread.
  void set_reflection_technique(std::shared_ptr<ReflectionTechnique> technique);
  // The technique the last render() used (nullptr before the first).
  const ReflectionTechnique* reflection_technique() const;

  // Extra displacement layers on the water (marea/gl/surface_inputs.hpp:
  // dynamic waves, a deformer), drawn from the next render() on until
  // replaced; {} removes them. Textures are not owned: keep them alive.
  // Invalid layers are skipped and logged once ("surface.bad_layer").
  void set_surface_layers(std::vector<SurfaceLayer> layers);
  // Wind gusts on the water (marea/gl/gust_layer.hpp) from the next
  // render() on: inside the patches the ripples' slope variance (drawn and
  // unresolved) grows by Cox & Munk's mss(U F) / mss(U); a mirror lake
  // (ripple_strength 0) stays one. Default and an empty texture: none
  // (renders unchanged). The texture is not owned: keep it alive. Invalid
  // ones are dropped and logged once ("surface.bad_gusts").
  void set_gusts(const SurfaceGusts& gusts);
  // Hot reload of every program; true when at least one was rebuilt.
  bool reload_shaders_if_changed();
  // True when every program built without falling back.
  bool shaders_ok() const;

  // The sun direction (unit, toward the sun) for an elevation and azimuth.
  static glm::vec3 sun_direction(float elevation_deg, float azimuth_deg);

 private:
  std::unique_ptr<detail::LakeRendererState> impl_;
};

}  // namespace marea::gl
