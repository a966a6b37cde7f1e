// Reflection techniques: a static environment, and the dynamic scene capture.
#include "marea/gl/reflection.hpp"

#include <epoxy/gl.h>

#include <algorithm>

#include "gl_util.hpp"

namespace marea::gl {

StaticEnvironment::StaticEnvironment(unsigned cubemap, float radiance_scale)
    : cubemap_(cubemap), scale_(radiance_scale) {}

void StaticEnvironment::set(unsigned cubemap, float radiance_scale) {
  cubemap_ = cubemap;
  scale_ = radiance_scale;
}

namespace {
GlObject make_depth(int size) {
  GLuint id = 0;
  glCreateRenderbuffers(1, &id);
  glNamedRenderbufferStorage(id, GL_DEPTH_COMPONENT24, size, size);
  return GlObject(id, GlObjectKind::renderbuffer);
}
}  // namespace

DynamicCubemap::DynamicCubemap(int face_size, int update_every) {
  face_size_ = std::clamp(face_size, 16, 2048);
  // The refraction map is seen through a darkening, rippled surface: half
  // the resolution is enough.
  refraction_size_ = std::max(16, face_size_ / 2);
  set_update_every(update_every);
  reflection_ = detail::make_float_cubemap(face_size_, 1);
  refraction_ = detail::make_float_cubemap(refraction_size_, 1);
  GLuint id = 0;
  glCreateFramebuffers(1, &id);
  fbo_ = GlObject(id, GlObjectKind::framebuffer);
  depth_ = make_depth(face_size_);
  depth_small_ = make_depth(refraction_size_);
}

void DynamicCubemap::set_update_every(int frames) { update_every_ = std::clamp(frames, 1, 1000); }

bool DynamicCubemap::update(const ReflectionUpdate& ctx) {
  // Every N frames, or when forced (first frame, invalidate()).
  if (!stale_ && ctx.frame - last_frame_ < static_cast<uint64_t>(update_every_)) return false;
  stale_ = false;
  last_frame_ = ctx.frame;
  const float w = ctx.water_level_m;
  // Reflection: the scene above the water seen from the camera mirrored in
  // the plane y = w. From there, the direction to a surface point P is the
  // reflected view vector at P, so a lookup along R needs no correction.
  const bool above = ctx.eye.y >= w;
  const float mirror_y = 2.0f * w - ctx.eye.y;
  reflection_origin_ = glm::vec3(ctx.eye.x, mirror_y, ctx.eye.z);
  // Keep what is on the camera's side of the water.
  const glm::vec4 keep_above(0.0f, 1.0f, 0.0f, -w), keep_below(0.0f, -1.0f, 0.0f, w);
  capture(reflection_.id(), face_size_, reflection_origin_, above ? keep_above : keep_below, ctx);
  // Refraction: what lies under the water, from just below the surface under
  // the camera (the lake shader re-aims each lookup at the bed it hits).
  refraction_origin_ = glm::vec3(ctx.eye.x, w + (above ? -0.05f : 0.05f), ctx.eye.z);
  capture(refraction_.id(), refraction_size_, refraction_origin_, above ? keep_below : keep_above, ctx);
  return true;
}

void DynamicCubemap::capture(unsigned cubemap, int size, const glm::vec3& origin, const glm::vec4& clip,
                             const ReflectionUpdate& ctx) {
  detail::FramebufferScope keep;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glNamedFramebufferRenderbuffer(fbo_.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                 size == face_size_ ? depth_.id() : depth_small_.id());
  glViewport(0, 0, size, size);
  const auto views = detail::cube_face_views(origin);
  const glm::mat4 proj = detail::cube_face_projection(0.05f, 3000.0f);
  ScenePass pass = ctx.lighting;
  pass.eye = origin;
  pass.clip_plane = clip;
  pass.display = false;  // linear radiance into the float map
  for (int face = 0; face < 6; ++face) {
    glNamedFramebufferTextureLayer(fbo_.id(), GL_COLOR_ATTACHMENT0, cubemap, 0, face);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    pass.view_proj = proj * views[static_cast<size_t>(face)];
    if (ctx.draw_scene) ctx.draw_scene(pass, views[static_cast<size_t>(face)], proj);
  }
}

}  // namespace marea::gl
