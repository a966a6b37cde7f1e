// Depth conventions and projections (see marea/view.hpp).
#include "marea/view.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cassert>
#include <cmath>

namespace marea {

const char* to_string(DepthRange r) { return r == DepthRange::zero_to_one ? "0..1" : "-1..1"; }

bool operator==(const DepthConvention& a, const DepthConvention& b) {
  return a.range == b.range && a.reversed == b.reversed;
}

glm::mat4 convert_projection(const glm::mat4& m, const DepthConvention& to) {
  // glm is column-major: m[c][r]. Clip z is row 2, clip w row 3.
  glm::mat4 out = m;
  for (int c = 0; c < 4; ++c) {
    const float z = m[c][2], w = m[c][3];
    float zo = z;
    if (to.range == DepthRange::zero_to_one) {
      // z' = (z + w) / 2 maps [-w, w] onto [0, w]; reversed: z'' = w - z'.
      zo = 0.5f * (z + w);
      if (to.reversed) zo = w - zo;
    } else if (to.reversed) {
      zo = -z;  // [-w, w] mirrored: near -> +1, far -> -1
    }
    out[c][2] = zo;
  }
  return out;
}

glm::mat4 perspective(float fov_y_rad, float aspect, float near_m, float far_m, const DepthConvention& dc) {
  assert(aspect > 0 && near_m > 0 && far_m > near_m && "marea::perspective: bad aspect or clip planes");
  // Build GL's -1..1 matrix, then rewrite clip z. For reversed Z with a
  // zero_to_one range the rewritten row 2 of the infinite matrix is exactly
  // (0, 0, 0, near): z_ndc = near / -z_eye, no cancellation.
  const glm::mat4 gl = std::isinf(far_m) ? glm::infinitePerspective(fov_y_rad, aspect, near_m)
                                         : glm::perspective(fov_y_rad, aspect, near_m, far_m);
  return convert_projection(gl, dc);
}

float ndc_near_z(const DepthConvention& dc) {
  if (dc.reversed) return 1.0f;
  return dc.range == DepthRange::zero_to_one ? 0.0f : -1.0f;
}

float ndc_far_z(const DepthConvention& dc) {
  if (!dc.reversed) return 1.0f;
  return dc.range == DepthRange::zero_to_one ? 0.0f : -1.0f;
}

float far_window_depth(const DepthConvention& dc) { return dc.reversed ? 0.0f : 1.0f; }

bool depth_test_greater(const DepthConvention& dc) { return dc.reversed; }

float window_depth(const FrameView& v, const glm::vec3& world) {
  const glm::vec4 clip = v.projection * v.view * glm::vec4(world, 1.0f);
  const float ndc = clip.z / clip.w;
  return v.depth.range == DepthRange::zero_to_one ? ndc : 0.5f * ndc + 0.5f;
}

glm::vec3 eye_of_view(const glm::mat4& view) { return glm::vec3(glm::inverse(view)[3]); }

}  // namespace marea
