// PlanarReflection (marea/gl/planar_reflection.hpp), measured: Lengyel's
// oblique near plane lies in the water plane; the capture keeps nothing
// under the water even from a scene that ignores the clip plane; on a flat
// lake the capture is the image of an independent camera at the mirrored
// eye (a proper camera, a user clip plane instead of the oblique one),
// flipped; the lake shows the buoy's mirror image through it; renders are
// deterministic, free of GL errors, and match a golden image; the ocean
// takes it too.
#include <epoxy/gl.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/lake_render_support.hpp"
#include "gl/ocean_render_support.hpp"
#include "marea/gl/planar_reflection.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/view.hpp"

namespace marea::test {
namespace {

class PlanarReflectionGLTest : public GLTest {
 protected:
  static void save(const std::string& name, const Rgba8Image& img) {
    write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/" + name + ".png", img);
  }
};

// Texel values of a float 2D texture, rows bottom to top (GL's order).
std::vector<glm::vec4> read_texture(unsigned id, glm::ivec2 size) {
  std::vector<glm::vec4> px(static_cast<size_t>(size.x) * static_cast<size_t>(size.y));
  glGetTextureImage(id, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(px.size() * sizeof(glm::vec4)), px.data());
  return px;
}

TEST_F(PlanarReflectionGLTest, TheObliqueNearPlaneIsTheWaterPlane) {
  // A camera 3 m above the water y = 0.5, looking down 20 degrees.
  Camera cam;
  cam.position = {2.0f, 3.5f, 10.0f};
  cam.pitch_deg = -20.0f;
  cam.yaw_deg = 30.0f;
  const glm::mat4 view = cam.view() * gl::mirror_matrix(0.5f);  // the mirrored camera
  const glm::mat4 proj = glm::perspective(glm::radians(55.0f), 16.0f / 9.0f, 0.05f, 3000.0f);
  const glm::vec4 plane_world(0.0f, 1.0f, 0.0f, -0.5f);
  const glm::mat4 obl = gl::oblique_near_plane(proj, glm::transpose(glm::inverse(view)) * plane_world);
  auto ndc = [&](const glm::mat4& p, const glm::vec3& x) {
    const glm::vec4 c = p * view * glm::vec4(x, 1.0f);
    return glm::vec3(c) / c.w;
  };
  // Points of the water plane in front of the mirrored camera: z = -1 (the near plane).
  for (const glm::vec3 x : {glm::vec3(2.0f, 0.5f, 0.0f), glm::vec3(-5.0f, 0.5f, -20.0f), glm::vec3(9.0f, 0.5f, -60.0f)}) {
    EXPECT_NEAR(ndc(obl, x).z, -1.0f, 1e-3f) << x.x << "," << x.z;
    // x and y (the pixel) are those of the unmodified projection.
    EXPECT_NEAR(ndc(obl, x).x, ndc(proj, x).x, 1e-5f);
    EXPECT_NEAR(ndc(obl, x).y, ndc(proj, x).y, 1e-5f);
  }
  // Above the water: inside (z > -1); just below it: clipped (z < -1).
  EXPECT_GT(ndc(obl, {0.0f, 1.5f, -20.0f}).z, -1.0f);
  EXPECT_LT(ndc(obl, {0.0f, 1.5f, -20.0f}).z, 1.0f);
  EXPECT_LT(ndc(obl, {0.0f, -0.5f, -20.0f}).z, -1.0f);
  // The mirror: (x, y, z) -> (x, 2 level - y, z), an involution.
  EXPECT_EQ(gl::mirror_matrix(0.5f) * glm::vec4(1, 2, 3, 1), glm::vec4(1, -1, 3, 1));
  EXPECT_EQ(gl::mirror_matrix(0.5f) * gl::mirror_matrix(0.5f), glm::mat4(1.0f));
}

// A scene of two horizontal quads that ignores the request's clip plane:
// green at y = +1 (above the water), magenta at y = -1 (under it).
class TwoQuads {
 public:
  TwoQuads() {
    const char* vs =
        "#version 450\n"
        "out gl_PerVertex { vec4 gl_Position; };\n"
        "uniform mat4 u_vp; uniform float u_y;\n"
        "void main() { vec2 c = vec2(gl_VertexID & 1, gl_VertexID >> 1) * 200.0 - 100.0;\n"
        "  gl_Position = u_vp * vec4(c.x, u_y, c.y - 100.0, 1.0); }\n";
    const char* fs =
        "#version 450\n"
        "uniform vec3 u_colour; layout(location = 0) out vec4 o;\n"
        "void main() { o = vec4(u_colour, 1.0); }\n";
    vs_ = glCreateShaderProgramv(GL_VERTEX_SHADER, 1, &vs);
    fs_ = glCreateShaderProgramv(GL_FRAGMENT_SHADER, 1, &fs);
    glCreateProgramPipelines(1, &pipe_);
    glUseProgramStages(pipe_, GL_VERTEX_SHADER_BIT, vs_);
    glUseProgramStages(pipe_, GL_FRAGMENT_SHADER_BIT, fs_);
    glCreateVertexArrays(1, &vao_);
  }
  ~TwoQuads() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgramPipelines(1, &pipe_);
    glDeleteProgram(vs_);
    glDeleteProgram(fs_);
  }
  TwoQuads(const TwoQuads&) = delete;
  TwoQuads& operator=(const TwoQuads&) = delete;
  void draw(const gl::ScenePassRequest& r) const {
    glUseProgram(0);
    glBindProgramPipeline(pipe_);
    glBindVertexArray(vao_);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    const glm::mat4 vp = r.projection * r.view;
    glProgramUniformMatrix4fv(vs_, glGetUniformLocation(vs_, "u_vp"), 1, GL_FALSE, &vp[0][0]);
    for (const float y : {1.0f, -1.0f}) {
      glProgramUniform1f(vs_, glGetUniformLocation(vs_, "u_y"), y);
      const glm::vec3 c = y > 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 1);
      glProgramUniform3f(fs_, glGetUniformLocation(fs_, "u_colour"), c.x, c.y, c.z);
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glBindProgramPipeline(0);
    glBindVertexArray(0);
  }

 private:
  GLuint vs_ = 0, fs_ = 0, pipe_ = 0, vao_ = 0;
};

TEST_F(PlanarReflectionGLTest, TheCaptureKeepsNothingUnderTheWater) {
  const TwoQuads quads;
  std::vector<gl::ScenePassRequest> passes;
  gl::ReflectionContext ctx;
  const glm::vec3 eye(0.0f, 4.0f, 0.0f);
  ctx.view = Camera::look_at(eye, {0.0f, 0.0f, -30.0f}).frame_view(2.0f);
  ctx.viewport = {0, 0, 128, 64};
  ctx.water_level_m = 0.0f;
  ctx.draw_scene = [&](const gl::ScenePassRequest& r) {
    passes.push_back(r);
    quads.draw(r);
  };
  gl::PlanarReflection planar({.resolution_scale = 0.5f, .refraction = true});
  ASSERT_TRUE(planar.update(ctx));
  EXPECT_EQ(planar.size(), glm::ivec2(64, 32));  // half the viewport per side
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0].kind, gl::ScenePassKind::reflection);
  EXPECT_EQ(passes[0].eye, glm::vec3(0.0f, -4.0f, 0.0f));  // the mirrored eye
  EXPECT_EQ(passes[0].clip_plane, glm::vec4(0, 1, 0, 0));
  EXPECT_EQ(passes[1].kind, gl::ScenePassKind::refraction);
  EXPECT_EQ(passes[1].eye, eye);
  EXPECT_EQ(passes[1].clip_plane, glm::vec4(0, -1, 0, 0));
  // Count the colours: the reflection sees only the green quad (mirrored,
  // the magenta one under the water is behind the oblique near plane); the
  // refraction only the magenta one.
  auto count = [](const std::vector<glm::vec4>& px, glm::vec3 c) {
    return std::count_if(px.begin(), px.end(), [c](const glm::vec4& p) { return glm::distance(glm::vec3(p), c) < 0.01f; });
  };
  const auto refl = read_texture(planar.reflection_texture().id, planar.size());
  const auto refr = read_texture(planar.refraction_texture().id, planar.size());
  const long n = 64 * 32;
  std::printf("[ measure  ] reflection capture: green %ld, magenta %ld; refraction: green %ld, magenta %ld of %ld\n",
              static_cast<long>(count(refl, {0, 1, 0})), static_cast<long>(count(refl, {1, 0, 1})),
              static_cast<long>(count(refr, {0, 1, 0})), static_cast<long>(count(refr, {1, 0, 1})), n);
  EXPECT_GT(count(refl, {0, 1, 0}), n / 4);
  EXPECT_EQ(count(refl, {1, 0, 1}), 0);
  EXPECT_GT(count(refr, {1, 0, 1}), n / 4);
  EXPECT_EQ(count(refr, {0, 1, 0}), 0);
  // From under the water the halves swap.
  passes.clear();
  ctx.view = Camera::look_at({0.0f, -4.0f, 0.0f}, {0.0f, 0.0f, -30.0f}).frame_view(2.0f);
  ASSERT_TRUE(planar.update(ctx));
  EXPECT_EQ(passes[0].clip_plane, glm::vec4(0, -1, 0, 0));
  EXPECT_EQ(passes[1].clip_plane, glm::vec4(0, 1, 0, 0));
  const auto refl_under = read_texture(planar.reflection_texture().id, planar.size());
  EXPECT_GT(count(refl_under, {1, 0, 1}), n / 4);
  EXPECT_EQ(count(refl_under, {0, 1, 0}), 0);
  MAREA_VERIFY_NO_GL_ERROR();
}

// planar_update_every: with update_every = 3 the captures are redone on
// the 1st, 4th, 7th ... update() only (two scene passes each); in between
// update() returns false and the captures keep the camera they were taken
// from, while the camera moves. A new viewport size captures at once.
TEST_F(PlanarReflectionGLTest, UpdateEveryNFramesKeepsTheLastCaptures) {
  const TwoQuads quads;
  int passes = 0;
  gl::ReflectionContext ctx;
  ctx.viewport = {0, 0, 128, 64};
  ctx.draw_scene = [&](const gl::ScenePassRequest& r) {
    ++passes;
    quads.draw(r);
  };
  gl::PlanarReflection planar({.resolution_scale = 0.5f, .refraction = true, .update_every = 3});
  std::vector<bool> captured_at;
  glm::mat4 first_view(0.0f);
  for (int frame = 0; frame < 7; ++frame) {
    ctx.view = Camera::look_at({0.1f * static_cast<float>(frame), 4.0f, 0.0f}, {0.0f, 0.0f, -30.0f}).frame_view(2.0f);
    captured_at.push_back(planar.update(ctx));
    if (frame == 0) first_view = planar.reflection_view();
    if (frame == 2) {
      EXPECT_EQ(planar.reflection_view(), first_view) << "the capture keeps its camera";
    }
  }
  EXPECT_EQ(captured_at, (std::vector<bool>{true, false, false, true, false, false, true}));
  EXPECT_EQ(passes, 6);
  EXPECT_NE(planar.reflection_view(), first_view);
  ctx.viewport = {0, 0, 96, 64};
  EXPECT_TRUE(planar.update(ctx)) << "a new size captures at once";
  EXPECT_EQ(planar.size(), glm::ivec2(48, 32));
  planar.set_update_every(1);
  EXPECT_TRUE(planar.update(ctx));
  MAREA_VERIFY_NO_GL_ERROR();
}


// A wall 30 m away, white up to 6 m and black above, seen in the planar
// reflection of a flat water plane through reflection/planar.frag's own
// lookup, with a given unresolved roughness alpha. The blur's model
// (planar.frag): sigma = sqrt(2) alpha d / (d + L) rad along the view's
// vertical, d the distance past the surface point to the wall, L the eye's
// to the surface point; read as a box of sqrt(12) sigma. A step blurred by
// it rises from 10% to 90% over 0.8 of the box. Measured: the mirrored top
// edge's 10-90% width at alpha 0.015 and 0.03 minus the calm one's, against
// that prediction (within 30%).
class BlurWall {
 public:
  BlurWall() {
    const char* vs =
        "#version 450\n"
        "out gl_PerVertex { vec4 gl_Position; };\n"
        "uniform mat4 u_vp; uniform float u_y0, u_y1;\n"
        "void main() { vec2 c = vec2(gl_VertexID & 1, gl_VertexID >> 1);\n"
        "  gl_Position = u_vp * vec4(c.x * 400.0 - 200.0, mix(u_y0, u_y1, c.y), -30.0, 1.0); }\n";
    const char* fs =
        "#version 450\n"
        "uniform vec3 u_colour; layout(location = 0) out vec4 o;\n"
        "void main() { o = vec4(u_colour, 1.0); }\n";
    vs_ = glCreateShaderProgramv(GL_VERTEX_SHADER, 1, &vs);
    fs_ = glCreateShaderProgramv(GL_FRAGMENT_SHADER, 1, &fs);
    glCreateProgramPipelines(1, &pipe_);
    glUseProgramStages(pipe_, GL_VERTEX_SHADER_BIT, vs_);
    glUseProgramStages(pipe_, GL_FRAGMENT_SHADER_BIT, fs_);
    glCreateVertexArrays(1, &vao_);
  }
  ~BlurWall() {
    glDeleteVertexArrays(1, &vao_);
    glDeleteProgramPipelines(1, &pipe_);
    glDeleteProgram(vs_);
    glDeleteProgram(fs_);
  }
  BlurWall(const BlurWall&) = delete;
  BlurWall& operator=(const BlurWall&) = delete;
  void draw(const gl::ScenePassRequest& r) const {
    glUseProgram(0);
    glBindProgramPipeline(pipe_);
    glBindVertexArray(vao_);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    const glm::mat4 vp = r.projection * r.view;
    glProgramUniformMatrix4fv(vs_, glGetUniformLocation(vs_, "u_vp"), 1, GL_FALSE, &vp[0][0]);
    for (int part = 0; part < 2; ++part) {
      glProgramUniform1f(vs_, glGetUniformLocation(vs_, "u_y0"), part == 0 ? 0.0f : 6.0f);
      glProgramUniform1f(vs_, glGetUniformLocation(vs_, "u_y1"), part == 0 ? 6.0f : 60.0f);
      const float c = part == 0 ? 1.0f : 0.0f;
      glProgramUniform3f(fs_, glGetUniformLocation(fs_, "u_colour"), c, c, c);
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glBindProgramPipeline(0);
    glBindVertexArray(0);
  }

 private:
  GLuint vs_ = 0, fs_ = 0, pipe_ = 0, vao_ = 0;
};

TEST_F(PlanarReflectionGLTest, RoughnessBlursTheReflectionByThePredictedWidth) {
  constexpr int kW = 32, kH = 256;
  constexpr float kFov = 60.0f;
  const glm::vec3 eye(0.0f, 2.0f, 0.0f);
  // The lookup's test program: each pixel's ray meets the water plane y = 0
  // at p and reads reflection_radiance(p, reflect(ray, up), u_alpha).
  const std::filesystem::path dir = std::filesystem::path(MAREA_TEST_OUTPUT_DIR) / "planar_blur_shaders";
  std::filesystem::create_directories(dir / "test");
  std::ofstream(dir / "test" / "blur.vert")
      << "void main() { vec2 c = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2); gl_Position = vec4(c * 2.0 - 1.0, 0.0, 1.0); }\n";
  std::ofstream(dir / "test" / "blur.frag")
      << "vec3 reflection_radiance(vec3 p, vec3 r, float alpha);\n"
         "uniform mat4 u_inv_vp; uniform vec3 u_eye_test; uniform vec2 u_size; uniform float u_alpha;\n"
         "layout(location = 0) out vec4 o;\n"
         "void main() {\n"
         "  vec4 w = u_inv_vp * vec4(gl_FragCoord.xy / u_size * 2.0 - 1.0, 1.0, 1.0);\n"
         "  vec3 ray = normalize(w.xyz / w.w - u_eye_test);\n"
         "  if (ray.y > -1e-4) { o = vec4(0.0, 0.0, 0.0, 1.0); return; }\n"
         "  vec3 p = u_eye_test + ray * (u_eye_test.y / -ray.y);\n"
         "  o = vec4(reflection_radiance(p, reflect(ray, vec3(0.0, 1.0, 0.0)), u_alpha), 1.0);\n"
         "}\n";
  gl::ShaderLibrary lib(logger());
  lib.set_override_dir(dir);
  const gl::Program prog = gl::Program::build({.name = "planar blur", .stages = {"test/blur.vert", "test/blur.frag"}, .defines = {}},
                                              {gl::PlanarReflection::module_path()}, lib, logger());
  ASSERT_TRUE(prog.ok()) << captured.dump();
  const BlurWall wall;
  gl::ReflectionContext ctx;
  ctx.view = Camera::look_at(eye, {0.0f, 2.0f, -30.0f}, kFov).frame_view(static_cast<float>(kW) / kH);
  ctx.viewport = {0, 0, kW, kH};
  ctx.draw_scene = [&](const gl::ScenePassRequest& r) { wall.draw(r); };
  gl::PlanarReflection planar({.resolution_scale = 1.0f, .refraction = false});
  ASSERT_TRUE(planar.update(ctx));
  auto rt = gl::RenderTarget::create(kW, kH, logger());
  ASSERT_TRUE(static_cast<bool>(rt));
  const glm::mat4 inv_vp = glm::inverse(ctx.view.projection * ctx.view.view);
  // The centre column's luminance from the top, for alpha.
  const auto column = [&](float alpha) {
    rt->bind();
    glViewport(0, 0, kW, kH);
    glDisable(GL_DEPTH_TEST);
    prog.use();
    planar.bind(prog, 0);
    prog.set("u_inv_vp", inv_vp);
    prog.set("u_eye_test", eye);
    prog.set("u_size", glm::vec2(kW, kH));
    prog.set("u_alpha", alpha);
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glUseProgram(0);  // the program dies with the test: later tests must not find it current
    const Rgba8Image img = read_render_target(*rt);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::vector<double> v(kH);
    for (int y = 0; y < kH; ++y) v[static_cast<size_t>(y)] = img.pixels[(static_cast<size_t>(y) * kW + kW / 2) * 4 + 1];
    return v;
  };
  // Rows (from the top, interpolated) where the profile, going down from the
  // mirrored wall into the black above it, falls through `level`.
  const auto crossing = [&](const std::vector<double>& v, double level) {
    for (int y = kH / 2 + 4; y + 1 < kH; ++y)
      if (v[static_cast<size_t>(y)] >= level && v[static_cast<size_t>(y + 1)] < level)
        return y + (v[static_cast<size_t>(y)] - level) / (v[static_cast<size_t>(y)] - v[static_cast<size_t>(y + 1)]);
    return -1.0;
  };
  const std::vector<double> calm = column(0.0f);
  const double white = calm[static_cast<size_t>(kH / 2 + 32)];  // the mirrored wall spans rows ~143..187

  ASSERT_GT(white, 200.0);
  const auto width = [&](const std::vector<double>& v) { return crossing(v, 0.1 * white) - crossing(v, 0.9 * white); };
  const double w_calm = width(calm);
  // The mirrored top edge: the ray to (0, -6, -30) meets the water at
  // p = (0, 0, -7.5): L = |p - eye|, d = |(0, 6, -30) - p|.
  const double L = std::sqrt(7.5 * 7.5 + 4.0), d = std::sqrt(22.5 * 22.5 + 36.0);
  const double texel = 2.0 * std::tan(glm::radians(static_cast<double>(kFov)) / 2.0) / kH;
  for (float alpha : {0.015f, 0.03f}) {
    const std::vector<double> rough = column(alpha);
    const double sigma = std::sqrt(2.0) * static_cast<double>(alpha) * d / (d + L);
    const double predicted = 0.8 * std::sqrt(12.0) * sigma / texel;
    const double extra = width(rough) - w_calm;
    std::printf("[ measure  ] planar blur, alpha %.3f: 10-90%% width %.1f px (calm %.1f): %.1f px more, predicted %.1f\n",
                static_cast<double>(alpha), width(rough), w_calm, extra, predicted);
    EXPECT_NEAR(extra, predicted, 0.3 * predicted) << "alpha " << alpha;
  }
  EXPECT_LT(w_calm, 2.5) << "a calm mirror keeps the edge sharp";
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(PlanarReflectionGLTest, DescriptionIsClamped) {
  EXPECT_EQ(gl::PlanarReflection({.update_every = 0}).desc().update_every, 1);
  EXPECT_EQ(gl::PlanarReflection({.update_every = 5000}).desc().update_every, 1000);
  gl::PlanarReflection p({.resolution_scale = 7.0f, .near_m = -1.0f, .far_m = std::nanf("")});
  EXPECT_EQ(p.desc().resolution_scale, 1.0f);
  EXPECT_EQ(p.desc().near_m, 0.001f);
  EXPECT_EQ(p.desc().far_m, gl::PlanarReflectionDesc{}.far_m);
  p.set_resolution_scale(0.0f);
  EXPECT_EQ(p.desc().resolution_scale, 0.25f);
  EXPECT_STREQ(p.name(), "planar");
  EXPECT_EQ(p.fragment_module(), "reflection/planar.frag");
}

// The planar technique, plus an independent reference rendered in the same
// frame through the same draw_scene: a proper camera at the mirrored eye
// (pitch negated, no mirror matrix), a standard projection and the clip
// plane in gl_ClipDistance instead of the oblique near plane.
class WithMirroredReference final : public gl::ReflectionTechnique {
 public:
  WithMirroredReference(std::shared_ptr<gl::PlanarReflection> planar, Camera mirrored, float fov_deg)
      : planar_(std::move(planar)), mirrored_(mirrored), fov_deg_(fov_deg) {}
  const char* name() const override { return "planar+reference"; }
  std::string fragment_module() const override { return planar_->fragment_module(); }
  bool update(const gl::ReflectionContext& ctx) override {
    planar_->update(ctx);
    const glm::ivec2 size = planar_->size();
    GLint fbo_was = 0, vp_was[4];
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo_was);
    glGetIntegerv(GL_VIEWPORT, vp_was);
    GLuint fbo = 0, colour = 0, depth = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &colour);
    glTextureStorage2D(colour, 1, GL_RGBA32F, size.x, size.y);
    glCreateRenderbuffers(1, &depth);
    glNamedRenderbufferStorage(depth, GL_DEPTH_COMPONENT32F, size.x, size.y);
    glCreateFramebuffers(1, &fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, colour, 0);
    glNamedFramebufferRenderbuffer(fbo, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, size.x, size.y);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl::ScenePassRequest r;
    r.kind = gl::ScenePassKind::reflection;
    r.view = mirrored_.view();
    r.projection = glm::perspective(glm::radians(fov_deg_), static_cast<float>(ctx.viewport.z) / ctx.viewport.w,
                                    planar_->desc().near_m, planar_->desc().far_m);
    r.eye = mirrored_.position;
    r.clip_plane = glm::vec4(0.0f, 1.0f, 0.0f, -ctx.water_level_m);
    r.exposure = ctx.exposure;
    ctx.draw_scene(r);
    reference = read_texture(colour, size);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(fbo_was));
    glViewport(vp_was[0], vp_was[1], vp_was[2], vp_was[3]);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &colour);
    glDeleteRenderbuffers(1, &depth);
    return true;
  }
  int bind(const gl::Program& program, int first_unit) const override { return planar_->bind(program, first_unit); }
  std::vector<glm::vec4> reference;  // rows bottom to top

 private:
  std::shared_ptr<gl::PlanarReflection> planar_;
  Camera mirrored_;
  float fov_deg_;
};

// A float radiance texture (rows bottom to top) as an image for a look:
// x exposure, clamped; `flip` turns it upside down.
Rgba8Image radiance_image(const std::vector<glm::vec4>& px, glm::ivec2 size, float exposure, bool flip) {
  Rgba8Image img{size.x, size.y, std::vector<uint8_t>(px.size() * 4)};
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const int src_row = flip ? y : size.y - 1 - y;  // image rows top to bottom
      const glm::vec4 p = px[static_cast<size_t>(src_row) * size.x + x];
      for (int c = 0; c < 3; ++c)
        img.pixels[(static_cast<size_t>(y) * size.x + x) * 4 + c] =
            static_cast<uint8_t>(std::clamp(p[c] * exposure, 0.0f, 1.0f) * 255.0f + 0.5f);
      img.pixels[(static_cast<size_t>(y) * size.x + x) * 4 + 3] = 255;
    }
  return img;
}

double luminance(const glm::vec4& p) { return 0.2126 * double(p.r) + 0.7152 * double(p.g) + 0.0722 * double(p.b); }

TEST_F(PlanarReflectionGLTest, OnAFlatLakeTheCaptureIsTheMirroredCamerasImage) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  // Over the south shallows toward the rock, posts and buoy, 2.5 m up.
  Camera cam = Camera::look_at({6.0f, 2.5f, 60.0f}, {0.0f, 1.0f, 20.0f}, 55.0f);
  Camera mirrored = cam;
  mirrored.position.y = -cam.position.y;  // water level 0
  mirrored.pitch_deg = -cam.pitch_deg;
  auto planar = std::make_shared<gl::PlanarReflection>(gl::PlanarReflectionDesc{.resolution_scale = 1.0f});
  auto tech = std::make_shared<WithMirroredReference>(planar, mirrored, cam.fov_y_deg);
  lake.set_reflection_technique(tech);
  gl::LakeSettings s;
  s.ripple_strength = 0.0f;
  const int w = 320, h = 180;
  auto rt = gl::RenderTarget::create(w, h, logger());
  ASSERT_TRUE(rt);
  rt->bind();
  lake.render(cam, s, 0.0, {.viewport = {0, 0, w, h}, .clear = gl::ClearMode::all});
  save("planar_flat_lake", read_render_target(*rt));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  EXPECT_TRUE(lake.shaders_ok()) << captured.dump();
  ASSERT_EQ(planar->size(), glm::ivec2(w, h));
  const std::vector<glm::vec4> capture = read_texture(planar->reflection_texture().id, planar->size());
  ASSERT_EQ(tech->reference.size(), capture.size());
  save("planar_capture", radiance_image(capture, planar->size(), 0.08f, false));
  save("planar_mirrored_reference_flipped", radiance_image(tech->reference, planar->size(), 0.08f, true));
  // The proper mirrored camera sees the capture upside down (V M = diag(1, -1, 1) V').
  double sum_diff = 0, sum_ref = 0;
  long off = 0;
  std::vector<double> rel;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double a = luminance(capture[static_cast<size_t>(y) * w + x]);
      const double b = luminance(tech->reference[static_cast<size_t>(h - 1 - y) * w + x]);
      sum_diff += std::abs(a - b);
      sum_ref += b;
      if (std::abs(a - b) > 0.02 * b + 1e-3) ++off;
    }
  const double mean_rel = sum_diff / sum_ref;
  const double off_frac = static_cast<double>(off) / (w * h);
  std::printf("[ measure  ] planar capture vs flipped mirrored camera: mean |dL| / mean L = %.5f, "
              "pixels off by > 2%%: %.4f%%\n",
              mean_rel, 100.0 * off_frac);
  // Tolerance: the two differ only by the clipping mechanism (the oblique
  // near plane vs gl_ClipDistance) and float rounding (measured: 2.6e-4 and
  // no pixel off by 2%): mean 0.2%, at most 0.2% of the pixels off by 2%.
  EXPECT_LT(mean_rel, 0.002);
  EXPECT_LT(off_frac, 0.002);
  MAREA_VERIFY_NO_GL_ERROR();
}

// The lake scene with the planar technique injected, into an image.
Rgba8Image render_lake(gl::LakeRenderer& lake, const Camera& cam, const gl::LakeSettings& s, double t, int w, int h,
                       const Logger& log) {
  auto rt = gl::RenderTarget::create(w, h, log);
  if (!rt) return {};
  rt->bind();
  lake.render(cam, s, t, {.viewport = {0, 0, w, h}, .clear = gl::ClearMode::all});
  Rgba8Image img = read_render_target(*rt);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return img;
}

bool is_red(const uint8_t* p) { return p[0] > 50 && p[0] > 2 * p[1] && p[0] > 2 * p[2]; }
int count_red(const Rgba8Image& img, int y0, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x) n += is_red(&img.pixels[(static_cast<size_t>(y) * img.width + x) * 4]);
  return n;
}

TEST_F(PlanarReflectionGLTest, TheLakeShowsTheSceneDeterministicallyAndMatchesItsGolden) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer lake(shaders, logger(), small_lake_scene());
  lake.set_reflection_technique(std::make_shared<gl::PlanarReflection>(gl::PlanarReflectionDesc{.resolution_scale = 0.5f}));
  // The buoy across calm water (as lake_gl_test's dynamic check).
  const Camera buoy_cam = Camera::look_at({4.0f, 1.2f, 52.0f}, {4.0f, 0.0f, 42.0f}, 40.0f);
  gl::LakeSettings calm;
  calm.ripple_strength = 0.0f;
  const int w = 160, h = 90;
  const Rgba8Image buoy = render_lake(lake, buoy_cam, calm, 0.0, w, h, logger());
  save("planar_buoy", buoy);
  EXPECT_STREQ(lake.reflection_technique()->name(), "planar");
  const glm::vec4 clip = buoy_cam.projection(160.0f / 90.0f) * buoy_cam.view() * glm::vec4(4.0f, 0.0f, 42.0f, 1.0f);
  const int waterline = static_cast<int>((1.0f - (clip.y / clip.w * 0.5f + 0.5f)) * 90.0f);
  const int above = count_red(buoy, 0, waterline), below = count_red(buoy, waterline + 1, h);
  std::printf("[ measure  ] planar: red pixels above/below the waterline (row %d): %d/%d\n", waterline, above, below);
  EXPECT_GT(above, 20);
  EXPECT_GT(below, above / 3);  // the mirror image (Fresnel-weighted, darker)
  // Ripples move the reflection but keep it: the water's mean luma stays
  // within 15% of the mirror's (no holes, no garbage at the screen's edges).
  gl::LakeSettings rippled;
  rippled.sun_elevation_deg = 10.0f;
  rippled.sun_azimuth_deg = 20.0f;
  const Rgba8Image a = render_lake(lake, Camera{}, rippled, 1.5, 320, 180, logger());
  const Rgba8Image b = render_lake(lake, Camera{}, rippled, 1.5, 320, 180, logger());
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_TRUE(a.pixels == b.pixels) << "two renders of the same frame differ";
  save("planar_lake_320x180", a);
  const ImageDiff d = compare_to_golden(a, "lake_planar_320x180", 64.0, 2.0);
  std::printf("[ measure  ] golden lake_planar_320x180: max delta %.0f, mean delta %.3f\n", d.max_delta, d.mean_delta);
  EXPECT_TRUE(d.ok) << d.message;
  rippled.ripple_strength = 0.0f;
  const Rgba8Image flat = render_lake(lake, Camera{}, rippled, 1.5, 320, 180, logger());
  const double water_rippled = mean_luma(a, [](int, int y) { return y > 120; });
  const double water_flat = mean_luma(flat, [](int, int y) { return y > 120; });
  std::printf("[ measure  ] planar: water luma rippled %.1f, flat %.1f\n", water_rippled, water_flat);
  EXPECT_NEAR(water_rippled, water_flat, 0.15 * water_flat);
  double changed = 0;
  for (size_t i = a.pixels.size() * 2 / 3; i < a.pixels.size(); ++i) changed += std::abs(a.pixels[i] - flat.pixels[i]);
  EXPECT_GT(changed / static_cast<double>(a.pixels.size() / 3), 1.0) << "the ripples do not distort the reflection";
  EXPECT_TRUE(lake.shaders_ok()) << captured.dump();
  EXPECT_EQ(captured.count_level(LogLevel::warning), 0u) << captured.dump();
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(PlanarReflectionGLTest, TheOceanTakesItToo) {
  gl::ShaderLibrary shaders(logger());
  gl::OceanRenderer ocean(shaders, logger(), small_ocean_scene());
  gl::OceanSimulation sim = preset_simulation(sea_preset(SeaPresetId::calm), shaders, logger());
  gl::OceanRenderSettings s;
  s.foam = false;
  Camera cam;
  cam.position = {0, 8, 0};
  cam.pitch_deg = -20;
  const int w = 96, h = 64;
  const Rgba8Image sky_only = render_ocean_image(ocean, cam, s, sim, 20.0, w, h, logger());
  ocean.set_reflection_technique(std::make_shared<gl::PlanarReflection>(
      gl::PlanarReflectionDesc{.resolution_scale = 0.5f, .refraction = false, .far_m = 20000.0f}));
  const Rgba8Image planar = render_ocean_image(ocean, cam, s, sim, 20.0, w, h, logger());
  save("planar_ocean", planar);
  EXPECT_TRUE(ocean.shaders_ok()) << captured.dump();
  EXPECT_STREQ(ocean.reflection_technique()->name(), "planar");
  // With nothing but the sky to reflect, the planar lookups read the sky
  // (the capture where it is sharp, the cube map where it leaves the
  // screen): the sea looks as with the sky alone, within 10% of its luma.
  const double a = mean_luma(sky_only, [h](int, int y) { return y > h / 2; });
  const double b = mean_luma(planar, [h](int, int y) { return y > h / 2; });
  std::printf("[ measure  ] ocean water luma: static sky %.1f, planar %.1f\n", a, b);
  EXPECT_NEAR(b, a, 0.1 * a);
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
