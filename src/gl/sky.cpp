// The sky model (physical or Preetham) rendered into a float cube map, and
// the skybox pass.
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
  GlObject sky_view;  // the physical sky's sky-view LUT, RGBA32F
  int sky_view_w = 0, sky_view_h = 0;
  CubeCapture capture;
  Program cube_program, atmosphere_program, skybox_program;
  // Until the first update a Preetham sky (free to build); update() makes
  // the model desc.kind names.
  std::unique_ptr<SkyModel> model = std::make_unique<PreethamSky>();
  std::optional<SkyModelDesc> rendered;  // what the cube map currently shows
  detail::UniformBuffer<detail::PreethamSkyBlock> model_block{detail::kPreethamSkyBinding};
  detail::UniformBuffer<detail::AtmosphereSkyBlock> atmosphere_block{detail::kAtmosphereSkyBinding};
  detail::UniformBuffer<detail::SkyViewBlock> view_block{detail::kSkyViewBinding};
  detail::UniformBuffer<detail::SkyboxBlock> skybox_block{detail::kSkyboxBinding};
  detail::UniformBuffer<detail::DisplayBlock> display_block{detail::kDisplayBinding};
};

namespace {

bool same(const SkyModelDesc& a, const SkyModelDesc& b) {
  return a.sun_elevation_deg == b.sun_elevation_deg && a.sun_azimuth_deg == b.sun_azimuth_deg &&
         a.turbidity == b.turbidity && a.ground_albedo == b.ground_albedo && a.kind == b.kind;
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
  s.atmosphere_program = Program::build(
      {.name = "atmosphere_cube", .stages = {"sky/fullscreen.vert", "sky/atmosphere_cube.frag"}, .defines = {}},
      shaders, log);
  s.skybox_program = Program::build(
      {.name = "skybox", .stages = {"sky/fullscreen.vert", "sky/skybox.frag"}, .defines = {}}, shaders, log);
}

Sky::~Sky() = default;
Sky::Sky(Sky&&) noexcept = default;
Sky& Sky::operator=(Sky&&) noexcept = default;

const SkyModel& Sky::model() const { return *impl_->model; }
TextureRef Sky::cubemap() const { return {impl_->cubemap.id(), GL_TEXTURE_CUBE_MAP}; }
int Sky::face_size() const { return impl_->face_size; }
int Sky::mip_levels() const { return impl_->levels; }
bool Sky::ok() const {
  return impl_->cube_program.ok() && impl_->atmosphere_program.ok() && impl_->skybox_program.ok();
}

bool Sky::update(const SkyModelDesc& desc) {
  detail::SkyState& s = *impl_;
  if (s.rendered && same(*s.rendered, desc)) return false;
  s.model = make_sky_model(desc, s.model.get());
  s.rendered = desc;
  const auto* atmosphere = dynamic_cast<const AtmosphereSky*>(s.model.get());
  if (atmosphere) {
    // The sky-view LUT as a float texture (clamped, bilinear: the CPU lookup's filter).
    const SkyViewLut& lut = atmosphere->sky_view_lut();
    if (!s.sky_view || s.sky_view_w != lut.width || s.sky_view_h != lut.height) {
      GLuint id = 0;
      glCreateTextures(GL_TEXTURE_2D, 1, &id);
      glTextureStorage2D(id, 1, GL_RGBA32F, lut.width, lut.height);
      glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      s.sky_view = GlObject(id, GlObjectKind::texture);
      s.sky_view_w = lut.width;
      s.sky_view_h = lut.height;
    }
    // Tightly packed rows of vec4: the caller's unpack state must not apply.
    GLint alignment = 4, row_length = 0;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
    GLint unpack_buffer = 0;
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING, &unpack_buffer);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTextureSubImage2D(s.sky_view.id(), 0, 0, 0, lut.width, lut.height, GL_RGBA, GL_FLOAT, lut.texels.data());
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, row_length);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, static_cast<GLuint>(unpack_buffer));
  }
  // Render the six faces: one full-screen triangle each, the direction of a
  // pixel from the inverse of the face's rotation-only view-projection.
  GLboolean depth = glIsEnabled(GL_DEPTH_TEST);
  glDisable(GL_DEPTH_TEST);
  const detail::BlockBindingScope keep_model(detail::kPreethamSkyBinding), keep_view(detail::kSkyViewBinding);
  if (atmosphere) {
    s.atmosphere_program.use();
    s.atmosphere_program.set_texture("u_sky_view", 0, GL_TEXTURE_2D, s.sky_view.id());
    s.atmosphere_block.upload(detail::atmosphere_sky_block(*atmosphere));
  } else {
    s.cube_program.use();
    s.model_block.upload(detail::preetham_sky_block(static_cast<const PreethamSky&>(*s.model)));
  }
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
  s.skybox_block.upload(detail::skybox_block(*s.model, p));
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
  a = impl_->atmosphere_program.reload_if_changed() || a;
  bool b = impl_->skybox_program.reload_if_changed();
  if (a) impl_->rendered.reset();  // re-render with the new shader
  return a || b;
}

}  // namespace marea::gl
