// A shallow sea's flat bed (OceanRenderSettings::bed_depth_m) for the
// OceanRenderer: the caustics texture of the sea's surface over the bed
// ahead of the camera (marea/gl/caustics.hpp, update_ocean), the bed's
// uniforms for the ocean's program (shaders/ocean/bed_light.glsl: the bed
// seen through the water from above), and the bed itself drawn for an eye
// under or near the water (shaders/ocean/bed.vert/.frag). Its two passes
// are timed (OceanFrameStats::caustics_ms, bed_ms).
//
// What it does NOT do: a sloping or textured floor, a shore, shadows of the
// waves' own crests on the bed; the bed is flat sand at one depth.
//
// Thread safety: GL thread only.
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "marea/gl/caustics.hpp"
#include "marea/gl/gpu_timer.hpp"
#include "marea/gl/ocean_renderer.hpp"
#include "marea/gl/program.hpp"

namespace marea::gl::detail {

// Beyond this depth no bed is drawn (OceanRenderSettings::bed_depth_m's range).
inline constexpr float kMaxBedDepthM = 30.0f;

class OceanBed {
 public:
  OceanBed(const ShaderLibrary& shaders, const Logger& log, const OceanSceneDesc& desc);

  // Before the main pass: re-renders the caustics texture over the square of
  // bed ahead of the eye when there is a bed, the caustics are on and the
  // sun is up; records stats.caustics and the pass's time.
  void update(const FrameView& view, const OceanRenderSettings& st, const glm::vec3& sun_dir,
              const SurfaceCascades& sim, const std::vector<SurfaceLayer>& layers, OceanFrameStats& stats);
  // Sets bed_light.glsl's uniforms of `program` (the ocean's or the bed's),
  // the caustics texture at `unit`.
  void bind(const Program& program, int unit, const OceanRenderSettings& st) const;
  // In the main pass, after the sky and before the sea (depth-tested, LEQUAL
  // in the view's convention): the bed for an eye under the water or less
  // than 0.5 m above it (higher, the sea hides it entirely). Needs the
  // OceanFrame, ScenePass, Display and Underwater blocks uploaded. Uses
  // texture units 1 and 2 and the depth state; binds no vertex buffer.
  void draw(const FrameView& view, const OceanRenderSettings& st, TextureRef sky);
  // Collects the timers into stats (call once a frame, after draw).
  void end_frame(OceanFrameStats& stats);

  bool reload_if_changed();
  bool ok() const;

 private:
  OceanSceneDesc desc_;
  Caustics caustics_;
  Program program_;
  GlObject vao_;
  bool caustics_valid_ = false;  // the texture holds this frame's caustics
  enum Stage { stage_caustics, stage_bed, stage_count };
  GpuStageTimers timers_;
};

}  // namespace marea::gl::detail
