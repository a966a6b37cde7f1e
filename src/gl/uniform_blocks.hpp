// The std140 uniform blocks of the renderers' programs, the C++ twins of
// their one GLSL declaration each (internal to marea::gl; GL-free: glm
// only). Every member has the offset std140 gives it (OpenGL 4.5 core
// spec, 7.6.2.2 "Standard Uniform Block Layout": a scalar aligns to 4, a
// vec3/vec4 to 16, a mat4 is four vec4 columns, an array element or a
// struct to 16), asserted below; tests/gl/uniform_blocks_gl_test.cpp
// checks each offset, array stride, type and size against what the linked
// programs report, and the binding points.
//
//   block        binding  GLSL                             filled by
//   ScenePass    8        shaders/common/scene.glsl        every pass of terrain, objects, ocean
//   OceanFrame   9        shaders/ocean/ocean_frame.glsl   OceanRenderer, once a frame
//   LakeWater    10       shaders/lake/lake_water.glsl     LakeSurface, each draw
//   Display      11       shaders/common/tonemap.glsl      every draw that encodes output (scene, lake, ocean, skybox)
//   SkyView      12       shaders/sky/fullscreen.vert      sky passes, each draw or cube face
//   PreethamSky  13       shaders/sky/preetham.glsl        Sky::update, once per sky change
//   AtmosphereSky 13      shaders/sky/atmosphere.glsl      Sky::update (the physical sky; never bound with PreethamSky)
//   Skybox       14       shaders/sky/skybox.frag          Sky::draw
//   OceanSkyCapture 15    shaders/ocean/sky_capture.frag   OceanSky::update
//   OceanSim     16       shaders/ocean_sim/sim_frame.glsl OceanSimulation (gpu_compute), once a frame
//   SceneRefraction 17    shaders/common/scene_refraction.glsl  LakeSurface and OceanRenderer, each water draw
//   SurfaceLayers 18      shaders/common/surface_layers.glsl    LakeSurface and OceanRenderer, each water draw
//   Underwater   22       shaders/common/underwater.glsl   LakeRenderer and OceanRenderer, per frame (captures off, main pass on)
//
// A vec3 member is followed by a scalar that fills its fourth slot, as
// std140 allows; names are the GLSL names, so a member is found by grep in
// both languages.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace marea::gl::detail {

// Binding points of marea's blocks (GL_UNIFORM_BUFFER indexed bindings).
// render() saves and restores what the caller had bound there.
inline constexpr unsigned kScenePassBinding = 8;
inline constexpr unsigned kOceanFrameBinding = 9;
inline constexpr unsigned kLakeWaterBinding = 10;
inline constexpr unsigned kDisplayBinding = 11;
inline constexpr unsigned kSkyViewBinding = 12;
inline constexpr unsigned kPreethamSkyBinding = 13;
inline constexpr unsigned kAtmosphereSkyBinding = 13;  // the alternative to PreethamSky's cube program
inline constexpr unsigned kSkyboxBinding = 14;
inline constexpr unsigned kOceanSkyCaptureBinding = 15;
inline constexpr unsigned kOceanSimBinding = 16;
inline constexpr unsigned kSceneRefractionBinding = 17;
inline constexpr unsigned kSurfaceLayersBinding = 18;
// 19..21 left free for blocks of other water optics (merges pick their own).
inline constexpr unsigned kUnderwaterBinding = 22;
inline constexpr unsigned kFirstBlockBinding = 8, kLastBlockBinding = 22;

// What a member is in GLSL (for the layout test's type check).
enum class Std140Type { float_, int_, vec2, vec3, vec4, mat4 };

struct Std140Member {
  std::string name;  // as glGetProgramResourceName reports it, e.g. "u_cascade[2].log_band", "u_dk[0]"
  size_t offset;
  Std140Type type;
  int array_size = 1;  // > 1: an array of scalars or vectors, stride 16 (std140 rounds each element up to a vec4)
};

// One element of a std140 scalar or vec2 array: the value, padded to 16 bytes.
struct alignas(16) Std140ArrayFloat {
  float value = 0.0f;
};
struct alignas(16) Std140ArrayInt {
  int value = 0;
};
struct alignas(16) Std140ArrayVec2 {
  glm::vec2 value{0.0f};
};
static_assert(sizeof(Std140ArrayFloat) == 16 && sizeof(Std140ArrayInt) == 16 && sizeof(Std140ArrayVec2) == 16);

// Per-pass constants of every scene program: the camera (or capture face)
// transform, the clip plane of reflection/refraction captures, the eye,
// and the sun and sky light (common/lighting.glsl).
struct ScenePassBlock {
  glm::mat4 u_view_proj{1.0f};                     // world -> clip
  glm::vec4 u_clip_plane{0.0f, 0.0f, 0.0f, 1.0f};  // kept where dot(plane, (p, 1)) >= 0
  glm::vec3 u_eye{0.0f};                           // camera or capture point, world m
  float u_sky_ambient_lod = 5.0f;                  // mip of u_sky sampled for ambient light
  glm::vec3 u_sun_dir{0.0f, 1.0f, 0.0f};           // unit, toward the sun
  float u_visibility_m = 25000.0f;                 // meteorological visibility (Koschmieder haze)
  glm::vec3 u_sun_irradiance{0.0f};                // klux, linear sRGB, at normal incidence
  float pad0 = 0.0f;
};

inline constexpr int kMaxCascades = 8;  // MAX_CASCADES in shaders/ocean/ocean_frame.glsl

// One cascade's band constants (a std140 struct: 16-byte aligned, 32 bytes).
struct alignas(16) OceanCascadeStd140 {
  float inv_patch = 0.0f;  // 1 / L_c, 1/m
  float texel_m = 0.0f;    // L_c / n, m
  float longest_m = 0.0f;  // 2 pi / k_lo, the band's longest wave, m
  float slope_var = 0.0f;  // mean-square slope of the band (both axes)
  float log_band = 0.0f;   // ln(k_hi / k_lo)
};

// The ocean program's per-frame constants (shaders/ocean/*).
struct OceanFrameBlock {
  glm::mat4 u_view_proj_rel{1.0f};   // projection * view with the camera at the origin
  glm::vec3 u_sky_irradiance{0.0f};  // klux, on a horizontal surface
  float u_sub_mss = 0.0f;            // Cox & Munk slope variance below the finest cascade
  glm::vec3 u_body_radiance{0.0f};   // deep body's r_rs E_d(0-) / n^2, before (1 - F), kcd/m^2
  float u_hs = 1.0f;                 // significant wave height of the cascades, m
  glm::vec3 u_absorption{0.0f};      // 1/m, beam attenuation c = a + b (marea/water_optics.hpp)
  float u_ior = 1.333f;
  float u_half2 = 0.0f;         // 2M: lattice coordinate of a level's centre
  float u_skirt_scale = 1.0f;   // the skirt's far ring, in lattice half-extents
  float u_resolution = 256.0f;  // n texels per cascade side
  float u_max_lod = 8.0f;       // log2(n), the last mip
  int u_cascades = 0;           // layers in use, 0 = flat sea
  int u_fresnel_exact = 0;      // 0 Schlick, 1 exact
  int u_flags = 255;            // 1 sun, 2 sky, 4 body, 8 subsurface, 16 foam, 32 haze, 64 pixel normals, 128 roughness
  float u_time = 0.0f;          // s, modulo an hour
  float u_subsurface = 1.0f;    // strength of the light through crests
  float u_foam_intensity = 1.0f;
  float u_foam_albedo = 0.55f;
  float u_foam_threshold = 0.52f;  // summed Jacobian below which whitecaps are fresh (kWhitecapJacobianThreshold)
  float u_foam_softness = 0.3f;
  float u_down_transmission = 1.0f;  // E_d(0-) / E_d(0+), the light that enters the water
  float pad1 = 0.0f, pad2 = 0.0f;    // u_cascade starts on a 16-byte boundary
  OceanCascadeStd140 u_cascade[kMaxCascades];
};

// The lake's water surface (shaders/lake/*); its camera and sun are the
// ScenePass block's.
struct LakeWaterBlock {
  glm::vec4 u_heightmap_rect{0.0f};   // terrain heights: uv = (xz - rect.xy) * rect.zw
  glm::vec3 u_extinction{0.0f};       // 1/m, per channel: beam attenuation c = a + b (marea/water_optics.hpp)
  float u_water_level = 0.0f;         // m
  glm::vec3 u_water_radiance{0.0f};   // deep body's radiance through the surface before (1 - F), kcd/m^2
  float u_ior = 1.333f;               // n of water
  glm::vec2 u_wind_dir{0.6f, -0.8f};  // unit, direction the ripples travel
  float u_ripple_strength = 1.0f;     // 0 = a mirror, 1 = RMS slope 0.1
  float u_time = 0.0f;                // s, modulo an hour
  int u_fresnel_exact = 0;            // 0 Schlick, 1 exact
  float u_sun_visible = 1.0f;         // 0 with a user environment (no known sun)
  float u_down_transmission = 1.0f;   // E_d(0-) / E_d(0+): Fresnel transmittance of the light reaching the bed
  float pad1 = 0.0f;
};

// How a draw encodes its output (common/tonemap.glsl, encode_output).
struct DisplayBlock {
  int u_display = 1;         // 0 linear radiance, 1 display sRGB, 2 linear HDR times exposure
  float u_exposure = 1.0f;   // display value per kcd/m^2 before the tone curve (set by every draw)
  float pad0 = 0.0f, pad1 = 0.0f;
};

// The direction through each pixel of a full-screen sky pass
// (sky/fullscreen.vert): the inverse of a rotation-only view-projection,
// and the NDC z of the far and near planes of the depth convention.
struct SkyViewBlock {
  glm::mat4 u_inv_view_proj{1.0f};
  float u_far_z = 1.0f;
  float u_near_z = -1.0f;
  float pad0 = 0.0f, pad1 = 0.0f;
};

// The Preetham model's coefficients (sky/preetham.glsl): channel .x = Y,
// .y = x, .z = y of CIE xyY, from PreethamSky::coefficients().
struct PreethamSkyBlock {
  glm::vec3 u_perez_a{0.0f};
  float u_dim = 1.0f;  // dusk dimming
  glm::vec3 u_perez_b{0.0f};
  float pad0 = 0.0f;
  glm::vec3 u_perez_c{0.0f};
  float pad1 = 0.0f;
  glm::vec3 u_perez_d{0.0f};
  float pad2 = 0.0f;
  glm::vec3 u_perez_e{0.0f};
  float pad3 = 0.0f;
  glm::vec3 u_zenith{0.0f};  // Y_z (kcd/m^2), x_z, y_z
  float pad4 = 0.0f;
  glm::vec3 u_inv_norm{0.0f};  // 1 / F(0, theta_s)
  float pad5 = 0.0f;
  glm::vec3 u_sky_sun_dir{0.0f, 1.0f, 0.0f};  // the sun held on or above the horizon
  float pad6 = 0.0f;
  glm::vec3 u_ground{0.0f};  // ground radiance below the horizon, kcd/m^2
  float pad7 = 0.0f;
};

// The physical sky's cube program (sky/atmosphere.glsl); the sky-view LUT
// is a texture beside it.
struct AtmosphereSkyBlock {
  glm::vec3 u_atmo_sun_dir{0.0f, 1.0f, 0.0f};
  float pad0 = 0.0f;
  glm::vec3 u_atmo_ground{0.0f};  // kcd/m^2
  float pad1 = 0.0f;
};

// The skybox's environment scale and sun disc (sky/skybox.frag).
struct SkyboxBlock {
  glm::vec3 u_sun_dir{0.0f, 1.0f, 0.0f};  // unit, toward the sun
  float u_sun_cos_radius = 1.0f;          // cos of the disc's angular radius
  glm::vec3 u_sun_radiance{0.0f};         // disc centre radiance, kcd/m^2
  float u_env_scale = 1.0f;               // kcd/m^2 per unit of a user environment
  int u_draw_sun = 1;
  float u_limb_u = 0.6f;                  // limb darkening 1 - u (1 - mu^alpha) (marea::SunDisc)
  float pad0 = 0.0f, pad1 = 0.0f;
  glm::vec3 u_limb_alpha{1.0f};
  float pad2 = 0.0f;
};

// The ocean's sky capture: Preetham toward CIE overcast (ocean/sky_capture.frag).
struct OceanSkyCaptureBlock {
  glm::vec3 u_overcast_tint{1.0f};  // linear sRGB, luminance 1
  float u_overcast = 0.0f;          // cloud cover 0..1
  float u_overcast_zenith = 0.0f;   // Lz, kcd/m^2
  // The sea below the horizon (ocean/sea_below_horizon.glsl).
  float u_sea_mss = 0.0f;       // the sea's total mean-square slope (both axes)
  float u_sea_ior = 1.333f;     // refractive index of the water
  int u_sea_fresnel_exact = 0;  // 0 Schlick, 1 exact
  glm::vec3 u_sea_body{0.0f};   // the water body's radiance before (1 - F), kcd/m^2
  float pad0 = 0.0f;
};

// The GPU simulation's per-frame constants (ocean_sim/sim_frame.glsl),
// read by the evolve, foam and pack passes.
struct OceanSimBlock {
  int u_n = 0;                // resolution
  int u_cascades = 0;         // layers in use
  float u_dt_ref_s = 0.0f;    // t - t_ref, seconds, small
  float u_lambda = 0.0f;      // choppiness
  float u_decay = 1.0f;       // foam: exp(-dt / tau)
  float u_gain = 0.0f;        // foam: rate * dt
  float u_threshold = 0.0f;   // J_sum below which foam forms
  float u_softness = 0.0f;    // width of the coverage ramp in J
  Std140ArrayFloat u_dk[kMaxCascades] = {};       // 2 pi / L_c, rad/m
  Std140ArrayFloat u_patch_m[kMaxCascades] = {};  // L_c, m
  int u_foam_cascade = 0;                         // the layer holding the one foam state
  // The foam window (marea::FoamWindow): its corner modulo n now (r0) and
  // at the previous update (p0), and the corner's move since then, clamped
  // to [-(n + 1), n + 1] (texels; foam.comp clears the texels that moved).
  int u_foam_r0x = 0, u_foam_r0z = 0, u_foam_p0x = 0, u_foam_p0z = 0;
  int u_foam_shift_x = 0, u_foam_shift_z = 0, pad0 = 0;
  // Per cascade: the window's corner in that cascade's texel coordinates
  // modulo n (reduced in double on the CPU).
  Std140ArrayVec2 u_foam_base[kMaxCascades] = {};
};

// The caller's scene seen through the water (common/scene_refraction.glsl);
// the matrices are read only while u_scene_refraction is 1.
struct SceneRefractionBlock {
  glm::mat4 u_scene_view_proj_rel{1.0f};      // projection * view * translate(eye)
  glm::mat4 u_scene_inv_view_proj_rel{1.0f};  // its inverse
  glm::vec2 u_scene_inv_size{0.0f};           // 1 / texture size, px
  int u_scene_refraction = 0;                 // 1: the scene textures are bound
  int u_scene_depth_zero_to_one = 0;          // the frame's depth range is 0..1
  float u_scene_far_depth = 1.0f;             // the window depth of "nothing there" (0 with reversed Z)
  float pad0 = 0.0f, pad1 = 0.0f, pad2 = 0.0f;
};

inline constexpr int kMaxLayers = 2;  // MAX_SURFACE_LAYERS in shaders/common/surface_layers.glsl, = kMaxSurfaceLayers

// The extra displacement layers of a water draw (common/surface_layers.glsl);
// slots at and past u_layer_count are zero.
struct SurfaceLayersBlock {
  int u_layer_count = 0;
  float pad0 = 0.0f, pad1 = 0.0f, pad2 = 0.0f;
  glm::vec4 u_layer_rect[kMaxLayers] = {};            // x0, z0, 1/size_x, 1/size_z
  Std140ArrayVec2 u_layer_fade[kMaxLayers] = {};      // fade width in (u, v)
  Std140ArrayFloat u_layer_weight[kMaxLayers] = {};
  Std140ArrayInt u_layer_has_slopes[kMaxLayers] = {};
};

// The view from under the water and the dispersion of light
// (common/underwater.glsl, src/gl/underwater.hpp): the water the main
// pass's view crosses, the same coefficients as the surface's own path.
struct UnderwaterBlock {
  glm::vec3 u_uw_extinction{0.0f};   // 1/m per channel: the lake's u_extinction, the ocean's u_absorption
  float u_uw_level = 0.0f;           // water level, m
  glm::vec3 u_uw_radiance{0.0f};     // in-scattered radiance of deep water, kcd/m^2 (the body colour)
  int u_uw_on = 0;                   // 1: fog what the view sees through water (the main pass); 0: captures
  glm::vec3 u_uw_ior_rgb{1.333f};    // n of water per channel (R, G, B); all equal without dispersion
  float u_uw_sun_cos_t = 1.0f;       // cos of the refracted sun's angle from the nadir under the surface
  glm::vec3 u_uw_eye{0.0f};          // the main view's eye, world m
  int u_uw_dispersion = 0;           // 1: refraction per channel (u_uw_ior_rgb differ)
};

// The std140 offsets, by hand (the GL test checks them against the driver).
static_assert(std::is_standard_layout_v<UnderwaterBlock> && offsetof(UnderwaterBlock, u_uw_level) == 12 &&
              offsetof(UnderwaterBlock, u_uw_radiance) == 16 && offsetof(UnderwaterBlock, u_uw_on) == 28 &&
              offsetof(UnderwaterBlock, u_uw_ior_rgb) == 32 && offsetof(UnderwaterBlock, u_uw_sun_cos_t) == 44 &&
              offsetof(UnderwaterBlock, u_uw_eye) == 48 && offsetof(UnderwaterBlock, u_uw_dispersion) == 60 &&
              sizeof(UnderwaterBlock) == 64);
static_assert(std::is_standard_layout_v<ScenePassBlock> && std::is_standard_layout_v<OceanFrameBlock>);
static_assert(offsetof(ScenePassBlock, u_clip_plane) == 64 && offsetof(ScenePassBlock, u_eye) == 80 &&
              offsetof(ScenePassBlock, u_sky_ambient_lod) == 92 && offsetof(ScenePassBlock, u_sun_dir) == 96 &&
              offsetof(ScenePassBlock, u_visibility_m) == 108 && offsetof(ScenePassBlock, u_sun_irradiance) == 112 &&
              sizeof(ScenePassBlock) == 128);
static_assert(sizeof(OceanCascadeStd140) == 32 && offsetof(OceanCascadeStd140, log_band) == 16);
static_assert(offsetof(OceanFrameBlock, u_sky_irradiance) == 64 && offsetof(OceanFrameBlock, u_sub_mss) == 76 &&
              offsetof(OceanFrameBlock, u_body_radiance) == 80 && offsetof(OceanFrameBlock, u_hs) == 92 &&
              offsetof(OceanFrameBlock, u_absorption) == 96 && offsetof(OceanFrameBlock, u_ior) == 108 &&
              offsetof(OceanFrameBlock, u_half2) == 112 && offsetof(OceanFrameBlock, u_max_lod) == 124 &&
              offsetof(OceanFrameBlock, u_cascades) == 128 && offsetof(OceanFrameBlock, u_time) == 140 &&
              offsetof(OceanFrameBlock, u_subsurface) == 144 && offsetof(OceanFrameBlock, u_foam_intensity) == 148 &&
              offsetof(OceanFrameBlock, u_foam_softness) == 160 &&
              offsetof(OceanFrameBlock, u_down_transmission) == 164 && offsetof(OceanFrameBlock, u_cascade) == 176 &&
              sizeof(OceanFrameBlock) == 176 + 32 * kMaxCascades);

static_assert(std::is_standard_layout_v<LakeWaterBlock>);
static_assert(offsetof(LakeWaterBlock, u_extinction) == 16 && offsetof(LakeWaterBlock, u_water_level) == 28 &&
              offsetof(LakeWaterBlock, u_water_radiance) == 32 && offsetof(LakeWaterBlock, u_ior) == 44 &&
              offsetof(LakeWaterBlock, u_wind_dir) == 48 && offsetof(LakeWaterBlock, u_ripple_strength) == 56 &&
              offsetof(LakeWaterBlock, u_time) == 60 && offsetof(LakeWaterBlock, u_fresnel_exact) == 64 &&
              offsetof(LakeWaterBlock, u_sun_visible) == 68 && offsetof(LakeWaterBlock, u_down_transmission) == 72 &&
              sizeof(LakeWaterBlock) == 80);

static_assert(sizeof(DisplayBlock) == 16 && offsetof(DisplayBlock, u_exposure) == 4);
static_assert(offsetof(SkyViewBlock, u_far_z) == 64 && offsetof(SkyViewBlock, u_near_z) == 68 &&
              sizeof(SkyViewBlock) == 80);
static_assert(std::is_standard_layout_v<PreethamSkyBlock> && offsetof(PreethamSkyBlock, u_dim) == 12 &&
              offsetof(PreethamSkyBlock, u_perez_b) == 16 && offsetof(PreethamSkyBlock, u_zenith) == 80 &&
              offsetof(PreethamSkyBlock, u_ground) == 128 && sizeof(PreethamSkyBlock) == 144);
static_assert(offsetof(SkyboxBlock, u_sun_cos_radius) == 12 && offsetof(SkyboxBlock, u_sun_radiance) == 16 &&
              offsetof(SkyboxBlock, u_env_scale) == 28 && offsetof(SkyboxBlock, u_draw_sun) == 32 &&
              offsetof(SkyboxBlock, u_limb_u) == 36 && offsetof(SkyboxBlock, u_limb_alpha) == 48 &&
              sizeof(SkyboxBlock) == 64);
static_assert(offsetof(AtmosphereSkyBlock, u_atmo_ground) == 16 && sizeof(AtmosphereSkyBlock) == 32);
static_assert(offsetof(OceanSkyCaptureBlock, u_overcast) == 12 && offsetof(OceanSkyCaptureBlock, u_sea_mss) == 20 &&
              offsetof(OceanSkyCaptureBlock, u_sea_body) == 32 && sizeof(OceanSkyCaptureBlock) == 48);
static_assert(std::is_standard_layout_v<OceanSimBlock> && offsetof(OceanSimBlock, u_softness) == 28 &&
              offsetof(OceanSimBlock, u_dk) == 32 && offsetof(OceanSimBlock, u_patch_m) == 32 + 16 * kMaxCascades &&
              offsetof(OceanSimBlock, u_foam_cascade) == 32 + 32 * kMaxCascades &&
              offsetof(OceanSimBlock, u_foam_shift_z) == 56 + 32 * kMaxCascades &&
              offsetof(OceanSimBlock, u_foam_base) == 64 + 32 * kMaxCascades &&
              sizeof(OceanSimBlock) == 64 + 48 * kMaxCascades);

static_assert(offsetof(SceneRefractionBlock, u_scene_inv_view_proj_rel) == 64 &&
              offsetof(SceneRefractionBlock, u_scene_inv_size) == 128 &&
              offsetof(SceneRefractionBlock, u_scene_refraction) == 136 &&
              offsetof(SceneRefractionBlock, u_scene_far_depth) == 144 && sizeof(SceneRefractionBlock) == 160);

static_assert(std::is_standard_layout_v<SurfaceLayersBlock> && offsetof(SurfaceLayersBlock, u_layer_rect) == 16 &&
              offsetof(SurfaceLayersBlock, u_layer_fade) == 16 + 16 * kMaxLayers &&
              offsetof(SurfaceLayersBlock, u_layer_weight) == 16 + 32 * kMaxLayers &&
              offsetof(SurfaceLayersBlock, u_layer_has_slopes) == 16 + 48 * kMaxLayers &&
              sizeof(SurfaceLayersBlock) == 16 + 64 * kMaxLayers);

// Every member of a block with its offset and type, in declaration order
// (padding left out): what the layout test compares with the driver's view.
std::vector<Std140Member> std140_members(const ScenePassBlock*);
std::vector<Std140Member> std140_members(const OceanFrameBlock*);
std::vector<Std140Member> std140_members(const LakeWaterBlock*);
std::vector<Std140Member> std140_members(const DisplayBlock*);
std::vector<Std140Member> std140_members(const SkyViewBlock*);
std::vector<Std140Member> std140_members(const PreethamSkyBlock*);
std::vector<Std140Member> std140_members(const SkyboxBlock*);
std::vector<Std140Member> std140_members(const AtmosphereSkyBlock*);
std::vector<Std140Member> std140_members(const OceanSkyCaptureBlock*);
std::vector<Std140Member> std140_members(const OceanSimBlock*);
std::vector<Std140Member> std140_members(const SceneRefractionBlock*);
std::vector<Std140Member> std140_members(const SurfaceLayersBlock*);
std::vector<Std140Member> std140_members(const UnderwaterBlock*);

}  // namespace marea::gl::detail
