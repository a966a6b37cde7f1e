// The typed handles of the public headers (marea/gl/gl_object.hpp) name
// objects of their kind: RenderTarget::framebuffer() is a complete
// framebuffer whose colour attachment is colour_texture(), whose target is
// the texture's own; OceanMeshBuffers::vertex_array() is a vertex array;
// Program::ref() is the program in use; Texture::ref() carries the target
// the driver reports.
#include <epoxy/gl.h>

#include "gl/gl_test_support.hpp"
#include "marea/gl/ocean_mesh.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/texture.hpp"

namespace marea::test {
namespace {

class TypedHandlesGLTest : public GLTest {};

GLint texture_target(unsigned id) {
  GLint target = 0;
  glGetTextureParameteriv(id, GL_TEXTURE_TARGET, &target);
  return target;
}

TEST_F(TypedHandlesGLTest, RenderTargetFramebufferHoldsItsColourTexture) {
  auto rt = gl::RenderTarget::create(32, 16, logger());
  ASSERT_TRUE(rt) << rt.error().message;
  const gl::FramebufferRef fbo = rt->framebuffer();
  const gl::TextureRef colour = rt->colour_texture();
  ASSERT_TRUE(fbo);
  ASSERT_TRUE(colour);
  EXPECT_TRUE(glIsFramebuffer(fbo.id));
  EXPECT_EQ(glCheckNamedFramebufferStatus(fbo.id, GL_DRAW_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  GLint attached = 0;
  glGetNamedFramebufferAttachmentParameteriv(fbo.id, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME,
                                             &attached);
  EXPECT_EQ(static_cast<unsigned>(attached), colour.id);
  EXPECT_EQ(static_cast<GLenum>(texture_target(colour.id)), colour.target);
  EXPECT_EQ(colour.target, static_cast<unsigned>(GL_TEXTURE_2D));
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(TypedHandlesGLTest, OceanMeshVertexArrayIsAVertexArray) {
  const gl::OceanMeshBuffers mesh(OceanMeshDesc{});
  const gl::VertexArrayRef vao = mesh.vertex_array();
  ASSERT_TRUE(vao);
  EXPECT_TRUE(glIsVertexArray(vao.id));
  GLint enabled = 0;
  glGetVertexArrayIndexediv(vao.id, 0, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
  EXPECT_EQ(enabled, GL_TRUE) << "attribute 0: (i, j, far)";
  EXPECT_FALSE(gl::OceanMeshBuffers().vertex_array()) << "an empty one is a null handle";
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(TypedHandlesGLTest, ProgramAndTextureRefsAreTheirObjects) {
  gl::ShaderLibrary shaders(logger());
  const gl::Program p = gl::Program::build(
      {.name = "skybox", .stages = {"sky/fullscreen.vert", "sky/skybox.frag"}, .defines = {}}, shaders, logger());
  ASSERT_TRUE(p.ok()) << captured.dump();
  EXPECT_EQ(p.ref().id, p.id());
  EXPECT_TRUE(glIsProgram(p.ref().id));
  const gl::Texture cube = gl::Texture::fallback_cubemap();
  EXPECT_EQ(cube.ref().id, cube.id());
  EXPECT_EQ(static_cast<GLenum>(texture_target(cube.ref().id)), cube.ref().target);
  EXPECT_EQ(cube.ref().target, static_cast<unsigned>(GL_TEXTURE_CUBE_MAP));
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
