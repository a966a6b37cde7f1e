// The Preetham sky rendered into a float cube map, and the skybox pass.
#include "marea/gl/sky.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "gl_state.hpp"
#include "gl_util.hpp"
#include "marea/gl/cube_capture.hpp"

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
};

namespace {

bool same(const SkyModelDesc& a, const SkyModelDesc& b) {
  return a.sun_elevation_deg == b.sun_elevation_deg && a.sun_azimuth_deg == b.sun_azimuth_deg &&
         a.turbidity == b.turbidity && a.ground_albedo == b.ground_albedo;
}

void set_model_uniforms(const Program& p, const PreethamSky& m) {
  const auto& k = m.coefficients();
  p.set("u_perez_a", glm::vec3(k.A));
  p.set("u_perez_b", glm::vec3(k.B));
  p.set("u_perez_c", glm::vec3(k.C));
  p.set("u_perez_d", glm::vec3(k.D));
  p.set("u_perez_e", glm::vec3(k.E));
  p.set("u_zenith", glm::vec3(k.zenith));
  p.set("u_inv_norm", glm::vec3(k.inv_norm));
  p.set("u_dim", static_cast<float>(k.dim));
  glm::dvec3 s = m.sun_direction();
  if (s.y < 0) s = glm::normalize(glm::dvec3(s.x, 0.0, s.z));  // held on the horizon, as in the CPU model
  p.set("u_sky_sun_dir", glm::vec3(s));
  p.set("u_ground", glm::vec3(m.ground_radiance()));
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
  s.cube_program.use();
  set_model_uniforms(s.cube_program, s.model);
  glBindVertexArray(s.vao.id());
  s.capture.render({.cubemap = {s.cubemap.id(), GL_TEXTURE_CUBE_MAP}, .face_size = s.face_size, .mip_levels = s.levels},
                   [&](const CubeFace& face) {
                     s.cube_program.set("u_inv_view_proj", glm::inverse(face.projection * face.view));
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
  s.skybox_program.use();
  s.skybox_program.set("u_inv_view_proj", glm::inverse(projection * rot));
  s.skybox_program.set("u_far_z", ndc_far_z(p.depth));
  s.skybox_program.set("u_near_z", ndc_near_z(p.depth));
  s.skybox_program.set_texture("u_environment", 0, GL_TEXTURE_CUBE_MAP, p.environment ? p.environment.id : s.cubemap.id());
  s.skybox_program.set("u_env_scale", p.environment ? p.environment_scale : 1.0f);
  s.skybox_program.set("u_draw_sun", p.sun_disc && s.model.sun_direction().y > -0.02 ? 1 : 0);
  s.skybox_program.set("u_sun_dir", glm::vec3(s.model.sun_direction()));
  // Disc radiance = irradiance / solid angle of the drawn disc, capped below
  // the half-float maximum so captures stay finite.
  const double r = glm::radians(static_cast<double>(std::max(p.sun_disc_radius_deg, 0.05f)));
  const double omega = 2.0 * 3.14159265358979 * (1.0 - std::cos(r));
  const glm::dvec3 l_sun = glm::min(s.model.sun_irradiance() / omega, glm::dvec3(6.0e4));
  s.skybox_program.set("u_sun_radiance", glm::vec3(l_sun));
  s.skybox_program.set("u_sun_cos_radius", static_cast<float>(std::cos(r)));
  s.skybox_program.set("u_display", detail::display_mode(p.display, p.output));
  s.skybox_program.set("u_exposure", p.exposure);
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
