// Reflection techniques behind their interface: what each captures, from
// where, how often -- checked with a scene drawer that records its passes
// and paints each capture a known colour.
#include <epoxy/gl.h>

#include <vector>

#include "gl/gl_test_support.hpp"
#include "marea/gl/reflection.hpp"

namespace marea::test {
namespace {

class ReflectionGLTest : public GLTest {};

struct Recorder {
  std::vector<gl::ScenePass> passes;
  // Paints the face: red for passes keeping what is above the water, blue below.
  void operator()(const gl::ScenePass& p, const glm::mat4&, const glm::mat4&) {
    passes.push_back(p);
    const bool keeps_above = p.clip_plane.y > 0;
    glClearColor(keeps_above ? 1.0f : 0.0f, 0.0f, keeps_above ? 0.0f : 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
};

glm::vec4 texel(unsigned cubemap, int size, int face) {
  std::vector<float> px(static_cast<size_t>(size) * size * 4 * 6);
  glGetTextureImage(cubemap, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(float)), px.data());
  const float* p = &px[(static_cast<size_t>(face) * size * size + static_cast<size_t>(size / 2) * size + size / 2) * 4];
  return {p[0], p[1], p[2], p[3]};
}

TEST_F(ReflectionGLTest, DynamicCubemapCapturesFromTheMirroredCamera) {
  gl::DynamicCubemap dyn(32, 2);
  gl::ReflectionTechnique& tech = dyn;  // the lake's view of it
  Recorder rec;
  gl::ReflectionUpdate up;
  up.eye = {3.0f, 2.5f, -4.0f};
  up.water_level_m = 0.5f;
  up.frame = 1;
  up.draw_scene = [&rec](const gl::ScenePass& p, const glm::mat4& v, const glm::mat4& pr) { rec(p, v, pr); };
  ASSERT_TRUE(tech.update(up));
  ASSERT_EQ(rec.passes.size(), 12u);  // six faces of reflection, six of refraction
  // Reflection: from the camera mirrored in y = 0.5, keeping what is above the water, linear radiance.
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(rec.passes[i].eye, glm::vec3(3.0f, -1.5f, -4.0f));
    EXPECT_EQ(rec.passes[i].clip_plane, glm::vec4(0, 1, 0, -0.5f));
    EXPECT_FALSE(rec.passes[i].display);
  }
  // Refraction: just under the surface below the camera, keeping what is under the water.
  for (int i = 6; i < 12; ++i) {
    EXPECT_NEAR(rec.passes[i].eye.y, 0.45f, 1e-6f);
    EXPECT_EQ(rec.passes[i].clip_plane, glm::vec4(0, -1, 0, 0.5f));
  }
  ASSERT_TRUE(tech.refraction_origin().has_value());
  EXPECT_EQ(dyn.reflection_origin(), glm::vec3(3.0f, -1.5f, -4.0f));
  // Each capture landed in its own map, on every face.
  for (int face = 0; face < 6; ++face) {
    EXPECT_EQ(texel(tech.cubemap(), 32, face), glm::vec4(1, 0, 0, 1)) << face;
    EXPECT_EQ(texel(tech.refraction_cubemap(), 16, face), glm::vec4(0, 0, 1, 1)) << face;
  }
  // Every 2 frames; invalidate() forces one.
  up.frame = 2;
  EXPECT_FALSE(tech.update(up));
  up.frame = 3;
  EXPECT_TRUE(tech.update(up));
  tech.invalidate();
  up.frame = 4;
  EXPECT_TRUE(tech.update(up));
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(ReflectionGLTest, CameraUnderWaterSwapsTheHalves) {
  gl::DynamicCubemap dyn(16, 1);
  Recorder rec;
  gl::ReflectionUpdate up;
  up.eye = {0.0f, -2.0f, 0.0f};
  up.frame = 1;
  up.draw_scene = [&rec](const gl::ScenePass& p, const glm::mat4& v, const glm::mat4& pr) { rec(p, v, pr); };
  ASSERT_TRUE(dyn.update(up));
  EXPECT_EQ(rec.passes[0].eye, glm::vec3(0.0f, 2.0f, 0.0f));
  EXPECT_EQ(rec.passes[0].clip_plane, glm::vec4(0, -1, 0, 0));  // the underwater side is reflected
  EXPECT_EQ(rec.passes[6].clip_plane, glm::vec4(0, 1, 0, 0));   // the world above is refracted
}

TEST_F(ReflectionGLTest, StaticEnvironmentIsTheSameMapForBothAndNeverRenders) {
  gl::StaticEnvironment env(42u, 10.0f);
  gl::ReflectionTechnique& tech = env;
  int calls = 0;
  gl::ReflectionUpdate up;
  up.draw_scene = [&calls](const gl::ScenePass&, const glm::mat4&, const glm::mat4&) { ++calls; };
  EXPECT_FALSE(tech.update(up));
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(tech.cubemap(), 42u);
  EXPECT_EQ(tech.refraction_cubemap(), 42u);
  EXPECT_EQ(tech.radiance_scale(), 10.0f);
  EXPECT_FALSE(tech.refraction_origin().has_value());
  EXPECT_STREQ(tech.name(), "static");
}

}  // namespace
}  // namespace marea::test
