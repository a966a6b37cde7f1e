// marea/gl/ocean_renderer.hpp -- the open ocean on screen: a camera-centred
// LOD mesh to the horizon (marea/ocean_mesh.hpp) displaced by every cascade
// of an OceanSimulation, shaded with sky reflection, the sun as a specular
// lobe whose width follows the sea's slope statistics, exact or Schlick
// Fresnel, a body colour from the water's scattering, light through thin
// crests, foam from the simulation's Jacobian, and aerial perspective; the
// sky (Preetham, or overcast) behind it. Drawn as a guest into the caller's
// frame: the bound framebuffer (a window or an offscreen target), the
// caller's viewport, view, projection and depth convention
// (marea/view.hpp), after its opaque pass and depth-tested against it, in
// display sRGB or linear HDR (marea/gl/frame.hpp).
//
// What it does NOT do: it never updates the simulation (call
// OceanSimulation::update(t) first), never creates a window or context,
// never reads input, never prints, never clears unless asked. No objects
// of its own: a caller's scene (set_scene_hook and the frame's colour and
// depth) appears in the reflection, through the water and, for an eye below
// the surface, in the mirror of total internal reflection. No shore: a
// shallow sea has only a flat bed (OceanRenderSettings::bed_depth_m). It owns GL
// objects: construct and destroy it with the context current.
//
// Distance handling (docs/ocean_rendering.md):
//   * geometry: each cascade is sampled in the vertex shader at the
//     texture LOD of the local cell and faded out where its longest
//     wavelength is under 4 cells (gone at 2);
//   * normals: the fragment shader sums the slopes of all cascades with
//     mip-mapped lookups (per-pixel detail the mesh cannot carry);
//   * roughness: what a mip level averages away, per cascade
//     sigma_c^2 * saturate(lod ln 2 / ln(k_hi / k_lo)) (equal slope variance
//     per octave, a k^-4 saturation range), plus the Cox & Munk (1954)
//     mean-square slope the cascades do not hold, widens a Beckmann lobe
//     for the sun and the sky reflection's mip: the glitter keeps its width
//     and the horizon does not shimmer.
//
// Usage (a viewer's frame loop):
//   marea::gl::ShaderLibrary shaders(log);
//   auto sim = marea::gl::OceanSimulation::create({.ocean = preset.ocean_desc()}, shaders, log);
//   marea::gl::OceanRenderer ocean(shaders, log);             // {} = default mesh and sky
//   marea::gl::OceanRenderSettings s;                         // defaults documented below
//   s.sun_elevation_deg = 8; s.fresnel = marea::gl::FresnelModel::exact;
//   each frame:
//     sim.update(t);
//     glBindFramebuffer(GL_FRAMEBUFFER, 0);                   // needs a depth buffer
//     marea::gl::OceanFrameStats st = ocean.render(camera, s, sim, t, {.viewport = {0, 0, w, h},
//                                                                      .clear = marea::gl::ClearMode::all});
//     ocean.reload_shaders_if_changed();                       // hot reload
//   in an engine's frame (its FBO, viewport and opaque pass, reversed-Z 0..1, HDR):
//     marea::DepthConvention dc{.range = marea::DepthRange::zero_to_one, .reversed = true};
//     ocean.render(marea::FrameView{.view = V, .projection = P, .eye = eye, .depth = dc}, s, sim, t,
//                  {.output = marea::gl::OutputEncoding::linear_hdr});
//
// GL state contract of render(): as written in marea/gl/frame.hpp -- every
// piece of state it sets (GL_TEXTURE_CUBE_MAP_SEAMLESS on for the draw
// included) is restored as found.
//
// Errors: shader failures fall back to visible programs (program.hpp) and
// are logged; settings out of range (NaN, ior <= 0, ...) are clamped to the
// documented ranges and logged once per field as "ocean.setting_clamped";
// an empty viewport is "ocean.bad_viewport" (nothing drawn); a simulation
// without textures (default-constructed) draws a flat sea.
// Thread safety: GL thread only.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>

#include "marea/camera.hpp"
#include "marea/gl/frame.hpp"
#include "marea/gl/gust_layer.hpp"
#include "marea/gl/ocean_simulation.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/reflection.hpp"
#include "marea/gl/scene_hook.hpp"
#include "marea/gl/surface_inputs.hpp"
#include "marea/gl/renderer.hpp"  // FresnelModel
#include "marea/log.hpp"
#include "marea/ocean_mesh.hpp"
#include "marea/view.hpp"

namespace marea::gl {

// Render outputs for compositing (arbitrary output values) written instead
// of radiance, into a float target (RenderTargetFormat::rgba32f): the sea's
// pixels hold the values, the sky and the scene hook are not drawn (the
// target keeps its clear), the output encoding is ignored. docs/outputs.md.
enum class OceanAov {
  none,               // radiance (the image)
  foam_height_depth,  // r = foam coverage of the pixel's sea surface 0..1 (as drawn), g = displaced height y, m,
                      // b = distance from the eye to the surface point along the view ray, m, a = 1
  normal,             // rgb = unit shading normal in world space (y up; all cascades and layers), a = 1
};
const char* to_string(OceanAov a);

// Everything a viewer may change from frame to frame. Every field has a
// default; ranges in the comments (values outside are clamped and logged).
struct OceanRenderSettings {
  // Sun and sky: the physical atmosphere (marea/atmosphere_sky.hpp) or
  // Preetham et al. 1999; CIE overcast sky, Moon & Spencer 1942.
  SkyKind sky = SkyKind::physical;
  float sun_elevation_deg = 62.0f;  // -10..90, above the horizon
  float sun_azimuth_deg = 180.0f;   // -720..720 (a turn repeats), clockwise from north (-Z) seen from above; 90 = east (+X)
  float turbidity = 2.5f;           // 1.7..10
  float overcast = 0.0f;            // 0..1: 0 clear, 1 closed cloud deck (sun hidden, grey diffuse sky)
  float exposure = 1.0f;            // 0.01..100, multiplier of the base exposure (0.08 per kcd/m^2)
  float visibility_m = 0.0f;        // 0 = the sky's atmosphere's (Preetham: 75 km / T); else 100..1e6 m (Koschmieder)
  // Water optics.
  float ior = 1.333f;  // 1.0..3.0, refractive index (air n1 = 1)
  FresnelModel fresnel = FresnelModel::schlick;
  // Dispersion of light: refraction per RGB channel with Quan & Fry's
  // n(650/550/450 nm, 20 C, 35 psu) about `ior` (marea/water_ior.hpp).
  bool dispersion = false;
  // What the water holds besides itself (dissolved matter, particles): 0 =
  // pure water, 10 = murky; the body colour, the Beer-Lambert attenuation
  // of what is seen through the water and of the light through crests
  // follow from it (marea/water_optics.hpp). 0.1: clear open ocean
  // (above-surface Rrs ~ 0.0067 /sr in the blue, 0.001 in the green).
  float water_turbidity = 0.1f;  // 0..10
  float subsurface = 1.0f;       // 0..4, strength of the light through thin crests
  // A shallow sea's bed: a flat sand floor this far below the mean level,
  // seen through the water from above and drawn under it for an eye below
  // the surface, its sunlight focused by the sea's own surface (caustics,
  // marea/gl/caustics.hpp). 0 = no bed (deep water: the body colour).
  // Deeper than 30 m the water hides a bed (at turbidity 0.1 its green is
  // down to exp(-0.09 * 60) ~ 0.5 % down and up), so none is drawn.
  float bed_depth_m = 0.0f;   // 0..30 m (the CLI: --depth when <= 30)
  float bed_albedo = 0.35f;   // 0..1, the sand's Lambertian albedo (tinted 1, 0.92, 0.75)
  bool caustics = true;       // the bed's caustics (with a bed)
  // Foam: the simulation's one foam state (marea/foam.hpp; it builds and
  // decays per its FoamDesc), drawn by shaders/ocean/foam_look.glsl.
  float foam_intensity = 1.0f;  // 0..4, multiplies the foam coverage
  // Lambertian albedo of fresh, dense whitewater: 0.55, the visible
  // reflectance of fresh sea foam (Whitlock, Bartlett & Gurganus 1982);
  // aging foam is drawn at 0.4 of it (foam_look.glsl), 0.22, Koepke's (1984)
  // effective reflectance of whitecaps over their life.
  float foam_albedo = 0.55f;    // 0..1
  // Where the Jacobian of the summed displacement (to first order 1 + sum
  // over cascades of (J_c - 1)) falls below the threshold (ramping over
  // `softness`) the whitecap is fresh: drawn dense and opaque. It adds no
  // coverage (the foam state has it); defaults: the foam rule's constants.
  float foam_jacobian_threshold = static_cast<float>(kWhitecapJacobianThreshold);  // -1..1
  float foam_softness = 0.3f;                                                       // 0.01..2
  // Toggles (all on = the full model; each one off shows its contribution).
  bool draw_sky = true;
  bool sun_specular = true;  // the sun's lobe (glitter)
  bool sky_reflection = true;
  bool body_colour = true;
  bool subsurface_scattering = true;
  bool foam = true;
  bool aerial_perspective = true;
  bool pixel_normals = true;         // false: geometry normals only (the mesh's detail)
  bool unresolved_roughness = true;  // false: no slope variance moved into the lobe (shows the shimmer)
  bool wireframe = false;            // lines over the shaded surface (debug)
  OceanAov aov = OceanAov::none;     // render outputs instead of radiance (see OceanAov)
};

// Fixed for the renderer's life.
struct OceanSceneDesc {
  OceanMeshDesc mesh = {};  // invalid fields are replaced by defaults ("ocean.bad_parameter" logged)
  int sky_face_size = 128;  // 16..1024, RGBA16F cube maps (Preetham and the ocean's sky)
  // Caustics on the bed (OceanRenderSettings::bed_depth_m): the square of
  // bed ahead of the camera they cover, the surface grid and the texture.
  float caustics_extent_m = 16.0f;  // 1..500 (the grid's cell: ~8 cm at 10 m depth)
  int caustics_grid = 256;          // 2..2048 vertices per side
  int caustics_texture = 512;       // 16..4096 texels per side
};

struct OceanFrameStats {
  double cpu_ms = 0;      // time in render() on the CPU (submission)
  uint64_t vertices = 0;  // distinct mesh vertices submitted (levels + skirt)
  uint64_t triangles = 0;
  int levels = 0;        // LOD levels drawn
  int finest_level = 0;  // l of the finest (altitude hand-over)
  double finest_cell_m = 0;
  double outer_extent_m = 0;   // half-size of the outermost ring
  double sub_cascade_mss = 0;  // slope variance not held by the cascades (the spectrum's, else Cox & Munk's)
  double resolved_mss = 0;     // sum of the cascades' slope variance
  bool sky_updated = false;    // sky cube maps re-rendered (sun, air or overcast changed)
  int surface_layers = 0;      // extra displacement layers drawn
  uint64_t frame = 0;
  bool caustics = false;       // the bed's caustics texture was drawn this frame
  // The passes a bed adds, GPU milliseconds (GpuStageTimers: the most
  // recent result; on software rasterisers glFinish and the CPU clock); -1
  // until one is known, 0 for a pass not drawn that frame.
  double caustics_ms = -1;  // the caustics texture
  double bed_ms = -1;       // the bed itself (drawn for an eye under or near the water)
};

namespace detail {
struct OceanRendererState;  // src/gl/ocean_renderer.cpp
}  // namespace detail

class OceanRenderer {
 public:
  // Builds programs, sky and mesh. Never fails: bad shaders give visible
  // fallbacks (logged), a bad mesh desc the default mesh.
  OceanRenderer(const ShaderLibrary& shaders, const Logger& log, const OceanSceneDesc& desc = {});
  ~OceanRenderer();
  OceanRenderer(OceanRenderer&&) noexcept;
  OceanRenderer& operator=(OceanRenderer&&) noexcept;

  // Draws one frame into the bound draw framebuffer, which needs a depth
  // buffer, inside target.viewport (or the bound GL_VIEWPORT), with the
  // caller's view, projection (an infinite far plane suits the horizon),
  // eye and depth convention: the sky on the far plane where nothing is
  // drawn, the sea depth-tested against (and writing) the caller's depth.
  // Clears only as target.clear says (default: nothing). Samples the
  // simulation's textures as they are (call sim.update(t) before). time_s
  // animates the foam's texture.
  // @errors an empty viewport logs "ocean.bad_viewport", a non-finite view
  // "ocean.bad_view"; nothing is drawn. Settings are clamped (see above).
  // @thread_safety GL thread, context current.
  // `surface` is what shapes the sea (marea/gl/surface_inputs.hpp): an
  // OceanSimulation's cascades, plus any extra displacement layers (e.g. a
  // LayeredSurface over the simulation); up to kMaxSurfaceLayers layers,
  // invalid ones skipped and logged once ("surface.bad_layer").
  OceanFrameStats render(const FrameView& view, const OceanRenderSettings& settings, const SurfaceInputs& surface,
                         double time_s, const FrameTarget& target = {});
  // Convenience: frame_view(camera, viewport aspect), then render(FrameView).
  OceanFrameStats render(const Camera& camera, const OceanRenderSettings& settings, const SurfaceInputs& surface,
                         double time_s, const FrameTarget& target = {});

  // The FrameView render(Camera) uses: the eye where the camera is, under
  // the sea too (Snell's window, docs/optics.md), kept above -11 km (a
  // non-finite position becomes (0, 10, 0)), the camera's field of
  // view and near plane with an infinite far plane (camera.far_m unused), in
  // `depth`'s convention.
  static FrameView frame_view(const Camera& camera, float aspect, const DepthConvention& depth = {});
  // The projection of frame_view() (infinite far plane). Both are thin
  // wrappers of the GL-free Camera::infinite_frame_view(aspect, -11000,
  // depth) and Camera::infinite_projection (marea/camera.hpp).
  static glm::mat4 projection(const Camera& camera, float aspect, const DepthConvention& depth = {});

  // The caller's scene in the sea's reflection: while a hook is set, each
  // render() captures a cube map (sky face size) from the eye mirrored in
  // the mean level -- the sky, then six ScenePassKind::reflection requests
  // (clip plane y >= 0) -- and reflects it instead of the sky alone (exact
  // for a flat sea; blurred by roughness as the sky is). An empty function
  // removes it; renders without a hook are unchanged.
  // @thread_safety GL thread.
  void set_scene_hook(SceneHook hook, SceneHookPasses passes = SceneHookPasses::captures);

  // Wind gusts (marea/gl/gust_layer.hpp) for the next renders: inside the
  // patches the unresolved slope variance gains Cox & Munk's excess
  // mss(U F) - mss(U), widening the glitter and blurring the sky's
  // reflection. Default and an empty texture: none (renders unchanged).
  // Invalid ones are dropped and logged once ("surface.bad_gusts").
  // @thread_safety GL thread.
  void set_gusts(const SurfaceGusts& gusts);

  // An injected reflection technique (marea/gl/reflection.hpp) replaces the
  // built-in ones (the sky; the mirrored capture while a hook is set) until
  // reset with nullptr. Its update() is called every frame; draw_scene
  // draws the ocean's sky (no sun disc: the sun is the water's lobe) and
  // the scene hook. Its module is linked into the ocean's program the first
  // time it is seen; its textures take units 11.. (src/gl/gust_binding.hpp has the table).
  // @thread_safety GL thread.
  void set_reflection_technique(std::shared_ptr<ReflectionTechnique> technique);
  // The technique the last render() used (nullptr before the first).
  const ReflectionTechnique* reflection_technique() const;

  const OceanSceneDesc& desc() const;
  bool reload_shaders_if_changed();  // true when a program was rebuilt
  bool shaders_ok() const;           // every program built without falling back

 private:
  std::unique_ptr<detail::OceanRendererState> impl_;
};

}  // namespace marea::gl
