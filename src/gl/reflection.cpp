// Reflection techniques: a static environment, and the dynamic scene capture.
#include "marea/gl/reflection.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

#include "gl_util.hpp"

namespace marea::gl {
namespace {

int mip_count(int face_size) { return 1 + static_cast<int>(std::floor(std::log2(static_cast<double>(face_size)))); }

}  // namespace

StaticEnvironment::StaticEnvironment(TextureRef cubemap, float radiance_scale, int face_size, int mip_levels) {
  set(cubemap, radiance_scale, face_size, mip_levels);
}

void StaticEnvironment::set(TextureRef cubemap, float radiance_scale, int face_size, int mip_levels) {
  cubemap_ = cubemap;
  scale_ = radiance_scale;
  face_size_ = std::max(face_size, 0);
  mip_levels_ = std::max(mip_levels, 1);
}

int StaticEnvironment::bind(const Program& program, int unit) const {
  program.set_texture("u_env_cube", unit, GL_TEXTURE_CUBE_MAP, cubemap_.id);
  program.set("u_env_scale", scale_);
  if (program.has_uniform("u_env_face")) program.set("u_env_face", static_cast<float>(face_size_));
  if (program.has_uniform("u_env_lods")) program.set("u_env_lods", static_cast<float>(mip_levels_ - 1));
  return 1;
}

DynamicCubemap::DynamicCubemap(int face_size, int update_every)
    : DynamicCubemap(DynamicCubemapDesc{.face_size = face_size, .update_every = update_every}) {}

DynamicCubemap::DynamicCubemap(const DynamicCubemapDesc& desc) : desc_(desc) {
  desc_.face_size = std::clamp(desc.face_size, 16, 2048);
  desc_.far_m = std::isfinite(desc.far_m) ? std::clamp(desc.far_m, 10.0f, 1e6f) : DynamicCubemapDesc{}.far_m;
  set_update_every(desc.update_every);
  reflection_ = detail::make_float_cubemap(desc_.face_size, desc_.mipmaps ? mip_count(desc_.face_size) : 1);
  // The refraction map is seen through a darkening, rippled surface: half
  // the resolution is enough.
  refraction_size_ = std::max(16, desc_.face_size / 2);
  if (desc_.refraction) refraction_ = detail::make_float_cubemap(refraction_size_, 1);
}

void DynamicCubemap::set_update_every(int frames) { desc_.update_every = std::clamp(frames, 1, 1000); }

std::optional<glm::vec3> DynamicCubemap::refraction_origin() const {
  if (!desc_.refraction) return std::nullopt;
  return refraction_origin_;
}

bool DynamicCubemap::update(const ReflectionContext& ctx) {
  // Every N frames, or when forced (first frame, invalidate()).
  if (!stale_ && ctx.frame - last_frame_ < static_cast<uint64_t>(desc_.update_every)) return false;
  stale_ = false;
  last_frame_ = ctx.frame;
  const float w = ctx.water_level_m;
  const glm::vec3 eye = ctx.view.eye;
  // Reflection: the world above the water seen from the eye mirrored in the
  // plane y = w. From there, the direction to a surface point P is the
  // reflected view vector at P, so a lookup along R needs no correction.
  const bool above = eye.y >= w;
  reflection_origin_ = glm::vec3(eye.x, 2.0f * w - eye.y, eye.z);
  // Keep what is on the camera's side of the water.
  const glm::vec4 keep_above(0.0f, 1.0f, 0.0f, -w), keep_below(0.0f, -1.0f, 0.0f, w);
  auto capture = [&](CubeCapture& cap, TextureRef cube, int size, int levels, const glm::vec3& origin,
                     const glm::vec4& clip, ScenePassKind kind) {
    cap.render({.cubemap = cube,
                .face_size = size,
                .mip_levels = levels,
                .origin = origin,
                .near_m = 0.05f,
                .far_m = desc_.far_m,
                .depth = true},
               [&](const CubeFace& face) {
                 glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                 ScenePassRequest r;
                 r.kind = kind;
                 r.view = face.view;
                 r.projection = face.projection;
                 r.eye = origin;
                 r.clip_plane = clip;
                 r.exposure = ctx.exposure;
                 if (ctx.draw_scene) ctx.draw_scene(r);
               });
  };
  capture(reflection_capture_, cubemap(), desc_.face_size, desc_.mipmaps ? mip_count(desc_.face_size) : 1,
          reflection_origin_, above ? keep_above : keep_below, ScenePassKind::reflection);
  // Refraction: what lies under the water, from just below the surface under
  // the eye (the lake's lookup re-aims each ray at the bed it hits).
  if (desc_.refraction) {
    refraction_origin_ = glm::vec3(eye.x, w + (above ? -0.05f : 0.05f), eye.z);
    capture(refraction_capture_, refraction_cubemap(), refraction_size_, 1, refraction_origin_,
            above ? keep_below : keep_above, ScenePassKind::refraction);
  }
  return true;
}

int DynamicCubemap::bind(const Program& program, int unit) const {
  program.set_texture("u_dyn_reflection", unit, GL_TEXTURE_CUBE_MAP, reflection_.id());
  if (program.has_uniform("u_dyn_face")) program.set("u_dyn_face", static_cast<float>(desc_.face_size));
  if (program.has_uniform("u_dyn_lods"))
    program.set("u_dyn_lods", static_cast<float>(desc_.mipmaps ? mip_count(desc_.face_size) - 1 : 0));
  if (!program.has_uniform("u_dyn_refraction")) return 1;
  // Without a refraction capture, what is under the water is the reflection
  // map's lower half as seen from the mirrored eye: better than nothing.
  program.set_texture("u_dyn_refraction", unit + 1, GL_TEXTURE_CUBE_MAP,
                      desc_.refraction ? refraction_.id() : reflection_.id());
  program.set("u_dyn_refraction_origin", desc_.refraction ? refraction_origin_ : reflection_origin_);
  return 2;
}

}  // namespace marea::gl
