// PlanarReflection: the mirrored-camera capture with an oblique near plane
// (marea/gl/planar_reflection.hpp).
#include "marea/gl/planar_reflection.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

#include "gl_util.hpp"

namespace marea::gl {
namespace {

float finite_clamp(float v, float lo, float hi, float fallback) { return std::isfinite(v) ? std::clamp(v, lo, hi) : fallback; }

GlObject make_texture_2d(GLenum format, glm::ivec2 size, bool mipmaps = false) {
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  int levels = 1;
  while (mipmaps && (std::max(size.x, size.y) >> levels) > 0) ++levels;
  glTextureStorage2D(id, levels, format, size.x, size.y);
  // Linear for the colour (distorted lookups land between texels); the
  // depth is read at the pixel's own position, nearest is what it means.
  // The reflection's mips blur it by the surface's roughness (planar.frag).
  const GLint filter = format == GL_DEPTH_COMPONENT32F ? GL_NEAREST : GL_LINEAR;
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, mipmaps ? GL_LINEAR_MIPMAP_LINEAR : filter);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, filter);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return GlObject(id, GlObjectKind::texture);
}

// The main projection as GL -1..1 with finite planes: its x, y and w rows
// (and so the pixels' rays: jitter, off-axis shifts) as they are, clip z
// from near_m and far_m; Lengyel's construction then replaces that row.
glm::mat4 gl_projection(const glm::mat4& main, float near_m, float far_m) {
  glm::mat4 p = main;
  // Row 2 (glm: [column][row]) of the standard perspective.
  p[0][2] = 0.0f;
  p[1][2] = 0.0f;
  p[2][2] = -(far_m + near_m) / (far_m - near_m);
  p[3][2] = -2.0f * far_m * near_m / (far_m - near_m);
  return p;
}

}  // namespace

glm::mat4 mirror_matrix(float level_m) {
  glm::mat4 m(1.0f);
  m[1][1] = -1.0f;
  m[3][1] = 2.0f * level_m;
  return m;
}

glm::mat4 oblique_near_plane(const glm::mat4& projection, const glm::vec4& plane_view) {
  // Lengyel 2005, Eq. for the modified third row M'_3 = 2 M_4 . Q / (C . Q) C - M_4:
  // Q is the clip-space corner of the frustum opposite the plane,
  // (sgn C_x, sgn C_y, 1, 1), taken back to eye space.
  auto sgn = [](float v) { return v > 0.0f ? 1.0f : (v < 0.0f ? -1.0f : 0.0f); };
  const glm::vec4 c_clip = glm::transpose(glm::inverse(projection)) * plane_view;  // the plane in clip space
  const glm::vec4 q = glm::inverse(projection) * glm::vec4(sgn(c_clip.x), sgn(c_clip.y), 1.0f, 1.0f);
  const glm::vec4 row3(projection[0][3], projection[1][3], projection[2][3], projection[3][3]);
  const glm::vec4 c = plane_view * (2.0f * glm::dot(row3, q) / glm::dot(plane_view, q));
  glm::mat4 p = projection;
  p[0][2] = c.x - row3.x;
  p[1][2] = c.y - row3.y;
  p[2][2] = c.z - row3.z;
  p[3][2] = c.w - row3.w;
  return p;
}

PlanarReflection::PlanarReflection(const PlanarReflectionDesc& desc) : desc_(desc) {
  const PlanarReflectionDesc d;
  set_resolution_scale(desc.resolution_scale);
  desc_.near_m = finite_clamp(desc.near_m, 0.001f, 10.0f, d.near_m);
  desc_.far_m = finite_clamp(desc.far_m, 10.0f, 1e6f, d.far_m);
  desc_.far_m = std::max(desc_.far_m, 2.0f * desc_.near_m);
  set_update_every(desc.update_every);
}

void PlanarReflection::set_update_every(int every) { desc_.update_every = std::clamp(every, 1, 1000); }

void PlanarReflection::set_resolution_scale(float scale) {
  desc_.resolution_scale = finite_clamp(scale, 0.25f, 1.0f, PlanarReflectionDesc{}.resolution_scale);
}

void PlanarReflection::allocate(glm::ivec2 size) {
  size_ = size;
  reflection_ = make_texture_2d(GL_RGBA16F, size, true);
  reflection_depth_ = make_texture_2d(GL_DEPTH_COMPONENT32F, size);
  if (desc_.refraction) {
    refraction_ = make_texture_2d(GL_RGBA16F, size);
    refraction_depth_ = make_texture_2d(GL_DEPTH_COMPONENT32F, size);
  }
  if (!fbo_) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    fbo_ = GlObject(id, GlObjectKind::framebuffer);
  }
}

bool PlanarReflection::update(const ReflectionContext& ctx) {
  // The capture covers the main viewport at resolution_scale per side.
  const glm::ivec2 want(std::max(16, static_cast<int>(std::lround(ctx.viewport.z * desc_.resolution_scale))),
                        std::max(16, static_cast<int>(std::lround(ctx.viewport.w * desc_.resolution_scale))));
  // Between captures (update_every) the last ones stand, with the camera and
  // plane they were taken with; a new size always captures.
  environment_ = ctx.environment;  // the sky fallback is always the current one
  environment_scale_ = ctx.environment_scale;
  const bool fresh = want != size_ || !reflection_;
  if (!fresh && ++updates_ < desc_.update_every) return false;
  updates_ = 0;
  if (fresh) allocate(want);
  level_ = ctx.water_level_m;
  eye_ = ctx.view.eye;
  side_ = eye_.y >= level_ ? 1 : -1;
  const float s = static_cast<float>(side_);
  // Keep the camera's side of the water (and, for the refraction, the far side).
  const glm::vec4 keep_near_side(0.0f, s, 0.0f, -s * level_), keep_far_side(0.0f, -s, 0.0f, s * level_);
  const glm::mat4 proj = gl_projection(ctx.view.projection, desc_.near_m, desc_.far_m);
  main_view_proj_ = proj * ctx.view.view;

  // A plane's eye-space coefficients: C_eye = inverse(view)^T C_world.
  auto plane_in_view = [](const glm::mat4& view, const glm::vec4& plane) {
    return glm::transpose(glm::inverse(view)) * plane;
  };
  auto capture = [&](const GlObject& colour, const GlObject& depth, const glm::mat4& view, const glm::mat4& projection,
                     const glm::vec3& eye, const glm::vec4& clip, ScenePassKind kind) {
    glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, colour.id(), 0);
    glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, depth.id(), 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glViewport(0, 0, size_.x, size_.y);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ScenePassRequest r;
    r.kind = kind;
    r.view = view;
    r.projection = projection;
    r.eye = eye;
    // The oblique near plane clips at the water already; the clip plane too,
    // for hooks that test it (and so that a hook's own projection, should it
    // rebuild one, still clips).
    r.clip_plane = clip;
    r.exposure = ctx.exposure;
    if (ctx.draw_scene) ctx.draw_scene(r);
  };
  const detail::FramebufferScope keep;
  // Reflection: the main view composed with the mirror, V M. Its eye is the
  // mirrored eye; a world point Q lands where the main camera sees M Q, so
  // the capture lies under the main view's pixels (the mirror flips the
  // triangles' winding: draw_scene culls nothing).
  const glm::mat4 mirror = mirror_matrix(level_);
  reflection_view_ = ctx.view.view * mirror;
  reflection_projection_ = oblique_near_plane(proj, plane_in_view(reflection_view_, keep_near_side));
  capture(reflection_, reflection_depth_, reflection_view_, reflection_projection_,
          glm::vec3(eye_.x, 2.0f * level_ - eye_.y, eye_.z), keep_near_side, ScenePassKind::reflection);
  // Refraction: the main camera, keeping what lies beyond the water plane.
  if (desc_.refraction) {
    const glm::mat4 refr_proj = oblique_near_plane(proj, plane_in_view(ctx.view.view, keep_far_side));
    capture(refraction_, refraction_depth_, ctx.view.view, refr_proj, eye_, keep_far_side, ScenePassKind::refraction);
  }
  glNamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, 0, 0);
  glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, 0, 0);
  glGenerateTextureMipmap(reflection_.id());
  // The angle one capture texel spans at the view's centre, rad: the blur's
  // unit (a perspective projection's P[1][1] = 1 / tan(fov_y / 2)).
  texel_angle_ = 2.0f / (std::max(std::abs(proj[1][1]), 1e-6f) * static_cast<float>(size_.y));
  return true;
}

int PlanarReflection::bind(const Program& program, int unit) const {
  program.set_texture("u_planar_colour", unit, GL_TEXTURE_2D, reflection_.id());
  program.set_texture("u_planar_depth", unit + 1, GL_TEXTURE_2D, reflection_depth_.id());
  program.set_texture("u_planar_sky", unit + 2, GL_TEXTURE_CUBE_MAP, environment_.id);
  program.set("u_planar_sky_scale", environment_scale_);
  program.set("u_planar_has_sky", environment_ ? 1 : 0);
  program.set("u_planar_view_proj", main_view_proj_);
  program.set("u_planar_inv_reflection", glm::inverse(reflection_projection_ * reflection_view_));
  program.set("u_planar_level", level_);
  program.set("u_planar_side", static_cast<float>(side_));
  program.set("u_planar_texel_angle", texel_angle_);
  program.set("u_planar_eye", eye_);
  // The lake gives its ripples' unresolved roughness to a technique that
  // blurs by it (lake.frag; the ocean always does).
  if (program.has_uniform("u_reflection_roughness")) program.set("u_reflection_roughness", 1);
  if (!program.has_uniform("u_planar_refraction")) return 3;
  program.set_texture("u_planar_refraction", unit + 3, GL_TEXTURE_2D, refraction_.id());
  program.set("u_planar_has_refraction", refraction_ ? 1 : 0);
  return 4;
}

}  // namespace marea::gl
