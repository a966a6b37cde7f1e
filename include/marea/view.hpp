// marea/view.hpp -- the caller's view of the scene as plain matrices, and
// the depth conventions a host engine may use: GL's -1..1 clip depth or
// 0..1 (glClipControl), each with normal or reversed Z. GL-free maths, so
// an engine (and the tests) can build and check projections without a
// context.
//
// What it is for: the renderers draw as guests in an engine's frame
// (marea/gl/frame.hpp); they take that engine's view, projection, eye and
// depth convention as they are -- jittered (TAA), off-axis (VR), oblique,
// rolled, infinite -- and test against the depth the engine already drew.
//
// What it does NOT do: no camera control (marea/camera.hpp is the
// yaw/pitch convenience), no orthographic helper, no GL calls: setting
// glClipControl is the renderers' business (and they restore it).
//
// Usage:
//   marea::DepthConvention dc{.range = marea::DepthRange::zero_to_one, .reversed = true};
//   glm::mat4 proj = marea::perspective(glm::radians(55.f), 16.f / 9.f, 0.1f, marea::kInfiniteFar, dc);
//   marea::FrameView v{.view = engine_view, .projection = proj, .eye = engine_eye, .depth = dc};
//   float clear = marea::far_window_depth(dc);   // 0 for reversed Z: glClearDepth(clear)
//   bool greater = marea::depth_test_greater(dc); // GL_GREATER / GL_GEQUAL instead of LESS / LEQUAL
//
// Errors: programmer errors (aspect <= 0, near <= 0, far <= near) assert.
// Thread safety: pure functions and value types.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <limits>

namespace marea {

// Clip-space depth range of the projection (and of glClipControl's depth mode).
enum class DepthRange {
  negative_one_to_one,  // GL's default: z_ndc in [-1, 1], window depth = z_ndc / 2 + 1/2 (glDepthRange 0..1)
  zero_to_one,          // glClipControl(..., GL_ZERO_TO_ONE): z_ndc in [0, 1] = window depth (D3D, Vulkan)
};
const char* to_string(DepthRange r);

// How the host engine's depth buffer is laid out. Normal: near = small
// depth, depth test LESS, cleared to 1. Reversed: near = large depth, depth
// test GREATER, cleared to 0 (best precision with 0..1 and a float buffer).
struct DepthConvention {
  DepthRange range = DepthRange::negative_one_to_one;
  bool reversed = false;
};
bool operator==(const DepthConvention& a, const DepthConvention& b);

// The caller's view for one frame. `view` maps world (metres, +Y up) to eye
// space (right-handed, looking down -Z); `projection` maps eye space to clip
// space in `depth`'s convention; `eye` is the camera position in world space
// (the translation of inverse(view)) -- the renderers use it for lighting,
// LOD and camera-relative precision, so it must agree with `view`.
struct FrameView {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 eye{0.0f};
  DepthConvention depth{};
};

inline constexpr float kInfiniteFar = std::numeric_limits<float>::infinity();

// A GL (-1..1, normal Z) projection rewritten for `to`: row 2 (clip z) is
// replaced by a combination of rows 2 and 3, so near -> 0 / far -> 1 for
// zero_to_one and near -> 1 / far -> 0 (or -1) when reversed. x, y and w
// (and so jitter, off-axis shifts, oblique planes) are untouched.
glm::mat4 convert_projection(const glm::mat4& gl_projection, const DepthConvention& to);

// Symmetric perspective, vertical field of view `fov_y_rad`, aspect = w/h,
// planes at `near_m` and `far_m` (kInfiniteFar for an infinite far plane),
// in convention `dc`.
glm::mat4 perspective(float fov_y_rad, float aspect, float near_m, float far_m, const DepthConvention& dc = {});

// Normalised-device z of the near and far planes in `dc` (far: also the
// limit at infinity). Normal -1..1: -1, 1; normal 0..1: 0, 1; reversed
// -1..1: 1, -1; reversed 0..1: 1, 0.
float ndc_near_z(const DepthConvention& dc);
float ndc_far_z(const DepthConvention& dc);
// Window depth (glDepthRange 0..1) of the far plane: the depth clear value.
float far_window_depth(const DepthConvention& dc);
// True when nearer fragments have greater depth (GL_GREATER / GL_GEQUAL).
bool depth_test_greater(const DepthConvention& dc);
// Window depth (0..1) of a world point seen through `v`, for tests and
// CPU-side occlusion: clip -> ndc -> window with glDepthRange 0..1.
float window_depth(const FrameView& v, const glm::vec3& world);
// The eye position of a view matrix (translation of its inverse).
glm::vec3 eye_of_view(const glm::mat4& view);

}  // namespace marea
