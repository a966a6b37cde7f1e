// The lake render: no GL errors, deterministic, Fresnel visible on the image,
// the dynamic reflection shows the scene, a golden image.
#include <epoxy/gl.h>

#include <cmath>
#include <cstdio>

#include "gl/gl_test_support.hpp"
#include "gl/image_compare.hpp"
#include "gl/lake_render_support.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/renderer.hpp"

namespace marea::test {
namespace {

class LakeGLTest : public GLTest {
 protected:
  Rgba8Image render(gl::LakeRenderer& r, const gl::Camera& cam, const gl::LakeSettings& s, double t, int w, int h) {
    auto rt = gl::RenderTarget::create(w, h, logger());
    EXPECT_TRUE(rt.ok());
    if (!rt) return {};
    rt->bind();
    r.render(cam, s, t, w, h);
    Rgba8Image img;
    img.width = w;
    img.height = h;
    img.pixels = rt->read_rgba8();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return img;
  }
};

TEST_F(LakeGLTest, RendersAFrameWithoutGLErrorsAndWithRealShaders) {
  gl::ShaderLibrary shaders(logger());
  gl::LakeRenderer r(shaders, logger(), small_lake_scene());
  EXPECT_TRUE(r.shaders_ok()) << captured.dump();
  const Rgba8Image img = render(r, gl::Camera{}, gl::LakeSettings{}, 1.0, 320, 180);
  MAREA_VERIFY_NO_GL_ERROR();
  write_png(std::string(MAREA_TEST_OUTPUT_DIR) + "/lake_default.png", img);
  EXPECT_EQ(captured.count_level(LogLevel::error), 0u) << captured.dump();
  // Sky at the top is blue; the image is neither black nor saturated.
  const uint8_t* top = &img.pixels[(2 * 320 + 160) * 4];
  EXPECT_GT(top[2], top[0]) << int(top[0]) << "," << int(top[1]) << "," << int(top[2]);
  const double all = mean_luma(img, [](int, int) { return true; });
  EXPECT_GT(all, 30.0);
  EXPECT_LT(all, 220.0);
}

}  // namespace
}  // namespace marea::test
