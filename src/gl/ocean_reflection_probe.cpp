// The ocean's mirrored-eye reflection capture with the caller's scene
// (ocean_reflection_probe.hpp).
#include "ocean_reflection_probe.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>

#include "gl_state.hpp"
#include "gl_util.hpp"

namespace marea::gl {

void OceanReflectionProbe::capture(const Sky& sky, unsigned sky_cubemap, int face_size, const glm::vec3& eye,
                                   float exposure, const SceneHook& hook) {
  if (face_size != face_size_ || cubemap_.id() == 0) {
    face_size_ = face_size;
    levels_ = 1 + static_cast<int>(std::floor(std::log2(static_cast<double>(face_size_))));
    cubemap_ = detail::make_float_cubemap(face_size_, levels_);
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    fbo_ = GlObject(id, GlObjectKind::framebuffer);
    glCreateRenderbuffers(1, &id);
    depth_ = GlObject(id, GlObjectKind::renderbuffer);
    glNamedRenderbufferStorage(id, GL_DEPTH_COMPONENT24, face_size_, face_size_);
    glNamedFramebufferRenderbuffer(fbo_.id(), GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  }
  detail::FramebufferScope keep;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, face_size_, face_size_);
  // From the eye mirrored in the mean level, the direction to a surface
  // point is the reflected view vector there: lookups along R need no
  // correction on a flat sea. Keep what is above the water.
  const glm::vec3 origin(eye.x, -eye.y, eye.z);
  const glm::vec4 keep_above(0.0f, 1.0f, 0.0f, 0.0f);
  const auto views = detail::cube_face_views(origin);
  const glm::mat4 proj = detail::cube_face_projection(0.05f, 20000.0f);
  for (int face = 0; face < 6; ++face) {
    const glm::mat4& view = views[static_cast<size_t>(face)];
    glNamedFramebufferTextureLayer(fbo_.id(), GL_COLOR_ATTACHMENT0, cubemap_.id(), 0, face);
    detail::set_internal_pass_state();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // The ocean's sky (linear radiance, no disc: the sun is the shader's lobe).
    sky.draw(view, proj,
             {.environment = sky_cubemap, .environment_scale = 1.0f, .sun_disc = false, .display = false,
              .exposure = exposure});
    ScenePassRequest r;
    r.kind = ScenePassKind::reflection;
    r.view = view;
    r.projection = proj;
    r.eye = origin;
    r.clip_plane = keep_above;
    r.exposure = exposure;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CLIP_DISTANCE0);
    hook(r);
    glDisable(GL_CLIP_DISTANCE0);
  }
  detail::set_internal_pass_state();
  glGenerateTextureMipmap(cubemap_.id());
}

}  // namespace marea::gl
