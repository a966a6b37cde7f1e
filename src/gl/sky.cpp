// The Preetham sky rendered into a float cube map, and the skybox pass.
#include "marea/gl/sky.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "gl_state.hpp"
#include "gl_util.hpp"
#include "marea/gl/cube_capture.hpp"
#include "sky_blocks.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl {

struct detail::SkyState {
  Logger log;
  int face_size = 128;
  int levels = 1;
  GlObject cubemap, vao;
  CubeCapture capture;
  Program cube_program, skybox_program;
  PreethamSky model;
  std::optional<SkyModelDesc> rendered;  // what the cube map currently shows
  detail::UniformBuffer<detail::PreethamSkyBlock> model_block{detail::kPreethamSkyBinding};
  detail::UniformBuffer<detail::SkyViewBlock> view_block{detail::kSkyViewBinding};
  detail::UniformBuffer<detail::SkyboxBlock> skybox_block{detail::kSkyboxBinding};
  detail::UniformBuffer<detail::DisplayBlock> display_block{detail::kDisplayBinding};
};

namespace {

bool same(const SkyModelDesc& a, const SkyModelDesc& b) {
  return a.sun_elevation_deg == b.sun_elevation_deg && a.sun_azimuth_deg == b.sun_azimuth_deg &&
         a.turbidity == b.turbidity && a.ground_albedo == b.ground_albedo;
}

}  // namespace

Sky::Sky(const ShaderLibrary& shaders, const Logger& log, int face_size) : impl_(std::make_unique<detail::SkyState>()) {
  detail::SkyState& s = *impl_;
  s.log = log;
  s.face_size = std::clamp(face_size, 16, 1024);
  s.levels = 1 + static_cast<int>(std::floor(std::log2(static_cast<double>(s.face_size))));
  s.cubemap = detail::make_float_cubemap(s.face_size, s.levels);
  s.vao = detail::make_vertex_array();
  s.cube_program = Program::build(
      {.name = "sky_cube", .stages = {"sky/fullscreen.vert", "sky/sky_cube.frag"}, .defines = {}}, shaders, log);
  s.skybox_program = Program::build(
      {.name = "skybox", .stages = {"sky/fullscreen.vert", "sky/skybox.frag"}, .defines = {}}, shaders, log);
}

Sky::~Sky() = default;
Sky::Sky(Sky&&) noexcept = default;
Sky& Sky::operator=(Sky&&) noexcept = default;

const PreethamSky& Sky::model() const { return impl_->model; }
TextureRef Sky::cubemap() const { return {impl_->cubemap.id(), GL_TEXTURE_CUBE_MAP}; }
int Sky::face_size() const { return impl_->face_size; }
int Sky::mip_levels() const { return impl_->levels; }
bool Sky::ok() const { return impl_->cube_program.ok() && impl_->skybox_program.ok(); }

bool Sky::update(const SkyModelDesc& desc) {
  detail::SkyState& s = *impl_;
  if (s.rendered && same(*s.rendered, desc)) return false;
  s.model = PreethamSky(desc);
  s.rendered = desc;
  // Render the six faces: one full-screen triangle each, the direction of a
  // pixel from the inverse of the face's rotation-only view-projection.
  GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
  glDisable(GL_DEPTH_TEST);
  const detail::BlockBindingScope keep_model(detail::kPreethamSkyBinding), keep_view(detail::kSkyViewBinding);
  s.cube_program.use();
  s.model_block.upload(detail::preetham_sky_block(s.model));
  glBindVertexArray(s.vao.id());
  s.capture.render({.cubemap = {s.cubemap.id(), GL_TEXTURE_CUBE_MAP}, .face_size = s.face_size, .mip_levels = s.levels},
                   [&](const CubeFace& face) {
                     s.view_block.upload(detail::sky_view_block(face.projection * face.view));
                     glDrawArrays(GL_TRIANGLES, 0, 3);
                   });
  glBindVertexArray(0);
  if (depth) glEnable(GL_DEPTH_TEST);
  return true;
}

void Sky::draw(const glm::mat4& view, const glm::mat4& projection, const SkyDrawParams& p) const {
  const detail::SkyState& s = *impl_;
  glm::mat4 rot = view;
  rot[3] = glm::vec4(0, 0, 0, 1);  // rotation only: the sky is at infinity
  GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
  GLboolean depth_mask = GL_TRUE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
  GLint depth_func = GL_LESS;
  glGetIntegerv(GL_DEPTH_FUNC, &depth_func);
  // On the far plane, behind whatever the caller (or the scene) drew.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(detail::depth_lequal(p.depth));
  glDepthMask(GL_FALSE);
  // The view, the disc and the output encoding as the SkyView, Skybox and
  // Display blocks (sky_blocks.hpp); the caller's bindings come back after.
  const detail::BlockBindingScope keep_view(detail::kSkyViewBinding), keep_skybox(detail::kSkyboxBinding),
      keep_display(detail::kDisplayBinding);
  s.view_block.upload(detail::sky_view_block(projection * rot, p.depth));
  s.skybox_block.upload(detail::skybox_block(s.model, p));
  s.display_block.upload(detail::display_block(p.display, p.output, p.exposure));
  s.skybox_program.use();
  s.skybox_program.set_texture("u_environment", 0, GL_TEXTURE_CUBE_MAP, p.environment ? p.environment.id : s.cubemap.id());
  glBindVertexArray(s.vao.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(depth_mask);
  glDepthFunc(static_cast<GLenum>(depth_func));
  if (!depth) glDisable(GL_DEPTH_TEST);
}

bool Sky::reload_if_changed() {
  bool a = impl_->cube_program.reload_if_changed();
  bool b = impl_->skybox_program.reload_if_changed();
  if (a) impl_->rendered.reset();  // re-render with the new shader
  return a || b;
}

}  // namespace marea::gl
