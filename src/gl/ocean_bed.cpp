// OceanBed (ocean_bed.hpp): the caustics of the sea over a flat bed, the
// bed's uniforms and the bed drawn from under the water.
#include "ocean_bed.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

#include "gl_state.hpp"
#include "gl_util.hpp"
#include "ocean_simulation_impl.hpp"

namespace marea::gl::detail {
namespace {

// The sand's tint (a light quartz sand, redder than grey), times the albedo.
constexpr glm::vec3 kSandTint{1.0f, 0.92f, 0.75f};
// Half the side of the bed's square under the eye: the fog of even the
// clearest water (c ~ 0.06 /m in the blue) has taken all but e^-60 of it
// by then.
constexpr float kBedExtentM = 1000.0f;

OceanSceneDesc sanitized(OceanSceneDesc d) {
  if (!std::isfinite(d.caustics_extent_m)) d.caustics_extent_m = 16.0f;
  d.caustics_extent_m = std::clamp(d.caustics_extent_m, 1.0f, 500.0f);
  d.caustics_grid = std::clamp(d.caustics_grid, 2, 2048);
  d.caustics_texture = std::clamp(d.caustics_texture, 16, 4096);
  return d;
}

bool has_bed(const OceanRenderSettings& st) { return st.bed_depth_m > 0.0f && st.bed_depth_m <= kMaxBedDepthM; }

}  // namespace

OceanBed::OceanBed(const ShaderLibrary& shaders, const Logger& log, const OceanSceneDesc& desc)
    : desc_(sanitized(desc)),
      caustics_(shaders, log, {.grid = desc_.caustics_grid, .texture_size = desc_.caustics_texture}),
      program_(Program::build({.name = "ocean bed", .stages = {"ocean/bed.vert", "ocean/bed.frag"}, .defines = {}},
                              shaders, log)),
      vao_(make_vertex_array()),
      timers_(stage_count, 4, is_software_renderer(reinterpret_cast<const char*>(glGetString(GL_RENDERER)))) {}

void OceanBed::update(const FrameView& view, const OceanRenderSettings& st, const glm::vec3& sun_dir,
                      const SurfaceCascades& sim, const std::vector<SurfaceLayer>& layers, OceanFrameStats& stats) {
  caustics_valid_ = false;
  timers_.begin(stage_caustics);
  if (has_bed(st) && st.caustics) {
    OceanCausticsParams cp;
    cp.rect = Caustics::region_for_view(view, desc_.caustics_extent_m, caustics_.texture_size());
    cp.bed_depth_m = st.bed_depth_m;
    cp.ior = st.ior;
    cp.sun_dir = sun_dir;
    cp.cascades = sim;
    cp.layers = layers;
    caustics_valid_ = caustics_.update_ocean(cp);
    set_internal_pass_state();
  }
  timers_.end();
  stats.caustics = caustics_valid_;
}

void OceanBed::bind(const Program& program, int unit, const OceanRenderSettings& st) const {
  program.set("u_bed_on", has_bed(st) ? 1 : 0);
  program.set("u_bed_depth", st.bed_depth_m);
  program.set("u_bed_albedo", kSandTint * st.bed_albedo);
  program.set("u_bed_caustics_on", caustics_valid_ ? 1 : 0);
  program.set("u_bed_caustics_rect", caustics_.rect());
  program.set_texture("u_bed_caustics", unit, GL_TEXTURE_2D, caustics_.texture().id);
}

void OceanBed::draw(const FrameView& view, const OceanRenderSettings& st, TextureRef sky) {
  timers_.begin(stage_bed);
  if (has_bed(st) && view.eye.y < 0.5f && view.eye.y > -st.bed_depth_m) {
    program_.use();
    program_.set("u_bed_extent", kBedExtentM);
    program_.set_texture("u_sky", 2, sky);
    bind(program_, 1, st);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(depth_lequal(view.depth));
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(vao_.id());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
  }
  timers_.end();
}

void OceanBed::end_frame(OceanFrameStats& stats) {
  timers_.end_frame();
  stats.caustics_ms = timers_.ms(stage_caustics);
  stats.bed_ms = timers_.ms(stage_bed);
}

bool OceanBed::reload_if_changed() {
  const bool a = caustics_.reload_if_changed();
  return program_.reload_if_changed() || a;
}
bool OceanBed::ok() const { return caustics_.ok() && program_.ok(); }

}  // namespace marea::gl::detail
