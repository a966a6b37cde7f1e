// Caustics: the surface grid, the R32F texture over the bed and the pass
// that adds each refracted beam's irradiance ratio into it.
#include "marea/gl/caustics.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "frame_constants.hpp"
#include "gl_util.hpp"
#include "gust_binding.hpp"
#include "marea/gl/lake.hpp"
#include "surface_layers.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl {

struct detail::CausticsState {
  GlObject vbo, ibo, vao, texture, fbo;
  GLsizei indices = 0;
  int grid = 0, size = 0, levels = 1;
  glm::vec4 rect{0.0f};
  Program program;
  // The sea's program (update_ocean), built on its first use.
  ShaderLibrary shaders;
  Logger log;
  std::optional<Program> ocean_program;
  std::optional<Program> rgb_program;  // dispersion (CausticsParams::ior_rgb), built on first use
  detail::UniformBuffer<detail::LakeWaterBlock> water_block{detail::kLakeWaterBinding};
  detail::UniformBuffer<detail::SurfaceLayersBlock> layers_block{detail::kSurfaceLayersBinding};
};

namespace {
// Texture units of the caustics program: the height map, the layers, the gusts.
constexpr int kHeightmapUnit = 0;
constexpr int kLayersUnit = 1;
constexpr int kGustsUnit = kLayersUnit + detail::kSurfaceLayerUnits;

// Clears the texture, runs `bind` (the program and its inputs), draws the
// grid additively into the texture and rebuilds its mips. Restores the
// framebuffers, the viewport and the blend equation and factors.
template <class Bind>
void accumulate(detail::CausticsState& s, const Bind& bind) {
  const detail::FramebufferScope keep_target;  // the caller's framebuffer and viewport come back
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s.fbo.id());
  glViewport(0, 0, s.size, s.size);
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearBufferfv(GL_COLOR, 0, zero);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  // Additive blending; the caller's blend equation and factors come back
  // after (the renderers' GlStateScope keeps only GL_BLEND's enable).
  GLint blend[6] = {};
  glGetIntegerv(GL_BLEND_EQUATION_RGB, &blend[0]);
  glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blend[1]);
  glGetIntegerv(GL_BLEND_SRC_RGB, &blend[2]);
  glGetIntegerv(GL_BLEND_DST_RGB, &blend[3]);
  glGetIntegerv(GL_BLEND_SRC_ALPHA, &blend[4]);
  glGetIntegerv(GL_BLEND_DST_ALPHA, &blend[5]);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE);
  bind();
  glBindVertexArray(s.vao.id());
  glDrawElements(GL_TRIANGLES, s.indices, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glBlendEquationSeparate(static_cast<GLenum>(blend[0]), static_cast<GLenum>(blend[1]));
  glBlendFuncSeparate(static_cast<GLenum>(blend[2]), static_cast<GLenum>(blend[3]), static_cast<GLenum>(blend[4]),
                      static_cast<GLenum>(blend[5]));
  glDepthMask(GL_TRUE);
  glGenerateTextureMipmap(s.texture.id());
}

// The flat surface's refracted sun ray (Snell): the surface grid sits
// up-sun of the bed's square by the ray's drift over the depth there, and
// reaches past it on every side by a margin for the beams' spread, so that
// the square receives every beam that lands on it. Returns (x0, z0, sx, sz).
glm::vec4 surface_grid_rect(const glm::vec4& rect, const glm::vec3& sun, float ior, float depth_m, float margin_m) {
  const float sin_i = std::sqrt(std::max(0.0f, 1.0f - sun.y * sun.y));
  const float sin_t = sin_i / ior, cos_t = std::sqrt(1.0f - sin_t * sin_t);
  const float drift_m = std::max(depth_m, 0.0f) * sin_t / cos_t;
  const glm::vec2 sun_h = sin_i > 1e-6f ? glm::vec2(sun.x, sun.z) / sin_i : glm::vec2(0.0f);
  const glm::vec2 surface0 = glm::vec2(rect.x, rect.y) + sun_h * drift_m - glm::vec2(margin_m);
  const glm::vec2 surface_size = glm::vec2(rect.z, rect.w) + glm::vec2(2.0f * margin_m);
  return {surface0, surface_size};
}
}  // namespace

Caustics::Caustics(const ShaderLibrary& shaders, const Logger& log, const CausticsDesc& desc)
    : impl_(std::make_unique<detail::CausticsState>()) {
  detail::CausticsState& s = *impl_;
  s.shaders = shaders;
  s.log = log;
  s.grid = std::clamp(desc.grid, 2, 2048);
  s.size = std::clamp(desc.texture_size, 16, 4096);
  // Grid vertices at (i, j) / (n - 1) over the unit square; the shader
  // places them on the surface's rectangle.
  const int n = s.grid;
  std::vector<glm::vec2> vertices;
  vertices.reserve(static_cast<size_t>(n) * static_cast<size_t>(n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      vertices.emplace_back(static_cast<float>(i) / static_cast<float>(n - 1),
                            static_cast<float>(j) / static_cast<float>(n - 1));
  const std::vector<uint32_t> idx = detail::grid_triangle_indices(n);
  s.indices = static_cast<GLsizei>(idx.size());
  s.vbo = detail::make_buffer(vertices);
  s.ibo = detail::make_buffer(idx);
  s.vao = detail::make_vertex_array();
  glVertexArrayVertexBuffer(s.vao.id(), 0, s.vbo.id(), 0, sizeof(glm::vec2));
  glVertexArrayElementBuffer(s.vao.id(), s.ibo.id());
  detail::vertex_attribute(s.vao.id(), 0, 2, 0);
  // The texture: R32F (additive blending of large ratios in float),
  // trilinear (a mip level is the mean irradiance over its texels, so a
  // pixel that sees the bed from afar gets the mean of what it covers, not
  // an aliased line), clamped; starts at 1 (a flat surface's light).
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  s.texture = GlObject(id, GlObjectKind::texture);
  s.levels = 1;
  while ((s.size >> s.levels) > 0) ++s.levels;
  glTextureStorage2D(id, s.levels, GL_RGBA32F, s.size, s.size);
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  for (int level = 0; level < s.levels; ++level) glClearTexImage(id, level, GL_RGBA, GL_FLOAT, one);
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  s.fbo = GlObject(fbo, GlObjectKind::framebuffer);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, id, 0);
  s.program = Program::build(
      {.name = "caustics", .stages = {"caustics/caustics.vert", "caustics/caustics.frag"}, .defines = {}}, shaders,
      log);
}

Caustics::~Caustics() = default;
Caustics::Caustics(Caustics&&) noexcept = default;
Caustics& Caustics::operator=(Caustics&&) noexcept = default;

bool Caustics::update(const CausticsParams& p) {
  detail::CausticsState& s = *impl_;
  if (!(p.sun_dir.y > 1e-3f) || !(p.rect.z > 0.0f) || !(p.rect.w > 0.0f) || !std::isfinite(p.rect.x) ||
      !std::isfinite(p.rect.y))
    return false;
  const float ior = std::isfinite(p.ior) && p.ior >= 1.0f ? p.ior : 1.333f;
  const glm::vec3 sun = glm::normalize(p.sun_dir);
  const glm::vec4 grid_rect =
      surface_grid_rect(p.rect, sun, ior, p.bed_depth_hint_m, 0.06f * std::max(p.rect.z, p.rect.w));
  const glm::vec2 surface0(grid_rect.x, grid_rect.y), surface_size(grid_rect.z, grid_rect.w);
  s.rect = {p.rect.x, p.rect.y, 1.0f / p.rect.z, 1.0f / p.rect.w};

  // The ripples' constants as the lake's water gets them (LakeWater block).
  LakeDrawParams lp;
  lp.water_level_m = p.water_level_m;
  lp.ior = ior;
  lp.ripple_strength = p.ripple_strength;
  lp.wind_dir = p.wind_dir;
  lp.time_s = p.time_s;
  lp.heightmap_rect = p.heightmap_rect;
  s.water_block.upload(detail::lake_water_block(lp));

  // Dispersion: the RGB program refracts with each channel's n and emits
  // each triangle once per channel (caustics_rgb.geom), built on first use.
  const bool rgb = p.ior_rgb.x >= 1.0f && p.ior_rgb.y >= 1.0f && p.ior_rgb.z >= 1.0f &&
                   std::isfinite(p.ior_rgb.x + p.ior_rgb.y + p.ior_rgb.z);
  if (rgb && !s.rgb_program)
    s.rgb_program = Program::build({.name = "caustics rgb",
                                    .stages = {"caustics/caustics.vert", "caustics/caustics_rgb.geom",
                                               "caustics/caustics.frag"},
                                    .defines = {"CAUSTICS_RGB"}},
                                   s.shaders, s.log);
  accumulate(s, [&] {
    const Program& prog = rgb ? *s.rgb_program : s.program;
    prog.use();
    prog.set("u_surface_rect", glm::vec4(surface0, surface_size));
    prog.set("u_bed_rect", s.rect);
    prog.set("u_cell_m", std::max(surface_size.x, surface_size.y) / static_cast<float>(s.grid - 1));
    prog.set("u_caustics_sun", sun);
    if (rgb) prog.set("u_ior_rgb", p.ior_rgb);
    prog.set_texture("u_heightmap", kHeightmapUnit, GL_TEXTURE_2D, p.heightmap.id);
    detail::bind_surface_layers(prog, p.layers, kLayersUnit, s.layers_block);
    detail::bind_gusts(prog, p.gusts, kGustsUnit);
  });
  return true;
}

bool Caustics::update_ocean(const OceanCausticsParams& p) {
  detail::CausticsState& s = *impl_;
  if (!(p.sun_dir.y > 1e-3f) || !(p.rect.z > 0.0f) || !(p.rect.w > 0.0f) || !std::isfinite(p.rect.x) ||
      !std::isfinite(p.rect.y) || !(p.bed_depth_m > 0.0f) || !std::isfinite(p.bed_depth_m))
    return false;
  if (!s.ocean_program)
    s.ocean_program = Program::build(
        {.name = "ocean caustics", .stages = {"caustics/ocean_caustics.vert", "caustics/caustics.frag"}, .defines = {}},
        s.shaders, s.log);
  const float ior = std::isfinite(p.ior) && p.ior >= 1.0f ? p.ior : 1.333f;
  const glm::vec3 sun = glm::normalize(p.sun_dir);
  // The margin holds the beams' spread (slopes of ~0.15 bend the refracted
  // ray by ~0.04 rad: 0.15 of the depth is generous) and the choppy
  // displacement, about the waves' amplitude (Hs / 2 = 2 sigma_h).
  const bool have_textures = p.cascades.displacement && p.cascades.slope_foam;
  const int cascades =
      have_textures ? std::min(static_cast<int>(p.cascades.cascades.size()), detail::kMaxCascades) : 0;
  double height_var = 0;
  for (int c = 0; c < cascades; ++c) height_var += p.cascades.cascades[static_cast<size_t>(c)].height_variance_m2;
  const float margin = 0.06f * std::max(p.rect.z, p.rect.w) + 0.15f * p.bed_depth_m +
                       2.0f * static_cast<float>(std::sqrt(std::max(height_var, 0.0)));
  const glm::vec4 grid_rect = surface_grid_rect(p.rect, sun, ior, p.bed_depth_m, margin);
  s.rect = {p.rect.x, p.rect.y, 1.0f / p.rect.z, 1.0f / p.rect.w};
  accumulate(s, [&] {
    const Program& prog = *s.ocean_program;
    prog.use();
    prog.set("u_surface_rect", grid_rect);
    prog.set("u_bed_rect", s.rect);
    prog.set("u_cell_m", std::max(grid_rect.z, grid_rect.w) / static_cast<float>(s.grid - 1));
    prog.set("u_caustics_sun", sun);
    prog.set("u_bed_depth", p.bed_depth_m);
    prog.set("u_ocean_ior", ior);
    prog.set("u_cascade_count", cascades);
    prog.set("u_resolution", static_cast<float>(std::max(p.cascades.resolution, 1)));
    for (int c = 0; c < cascades; ++c)
      prog.set("u_inv_patch[" + std::to_string(c) + "]",
               static_cast<float>(1.0 / p.cascades.cascades[static_cast<size_t>(c)].patch_size_m));
    prog.set_texture("u_displacement", 0, GL_TEXTURE_2D_ARRAY, p.cascades.displacement.id);
    prog.set_texture("u_slope_foam", 1, GL_TEXTURE_2D_ARRAY, p.cascades.slope_foam.id);
    detail::bind_surface_layers(prog, p.layers, 2, s.layers_block);
  });
  return true;
}

TextureRef Caustics::texture() const { return {impl_->texture.id(), GL_TEXTURE_2D}; }
glm::vec4 Caustics::rect() const { return impl_->rect; }
int Caustics::texture_size() const { return impl_->size; }
int Caustics::grid() const { return impl_->grid; }

glm::vec4 Caustics::region_for_view(const FrameView& view, float side_m, int texture_size) {
  const float side = std::isfinite(side_m) && side_m > 0.0f ? side_m : 8.0f;
  // The camera looks along -z of its view: the third row of the rotation.
  const glm::vec3 fwd = -glm::vec3(view.view[0][2], view.view[1][2], view.view[2][2]);
  glm::vec2 ahead(fwd.x, fwd.z);
  const float len = glm::length(ahead);
  ahead = len > 1e-4f ? ahead / len * (0.5f * side * std::min(len * 2.0f, 1.0f)) : glm::vec2(0.0f);
  glm::vec2 centre = glm::vec2(view.eye.x, view.eye.z) + ahead;
  const float texel = side / static_cast<float>(std::max(texture_size, 1));
  centre = glm::round(centre / texel) * texel;
  return {centre.x - 0.5f * side, centre.y - 0.5f * side, side, side};
}

bool Caustics::reload_if_changed() {
  bool any = impl_->program.reload_if_changed();
  if (impl_->ocean_program) any = impl_->ocean_program->reload_if_changed() || any;
  if (impl_->rgb_program) any = impl_->rgb_program->reload_if_changed() || any;
  return any;
}
bool Caustics::ok() const {
  return impl_->program.ok() && (!impl_->ocean_program || impl_->ocean_program->ok()) &&
         (!impl_->rgb_program || impl_->rgb_program->ok());
}

}  // namespace marea::gl
