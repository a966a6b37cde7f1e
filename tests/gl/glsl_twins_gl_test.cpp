// The GLSL twins of C++ formulas, evaluated on the GPU and compared number
// by number with the C++ functions: shaders/common/optics.glsl against
// marea/optics.hpp (Fresnel f0, Schlick, exact dielectric, Schlick with TIR,
// the renderer's selector, GLSL refract against optics::refract) and
// shaders/sky/preetham.glsl against marea::PreethamSky::radiance. A compute
// shader includes the EMBEDDED shader file (what the library ships) and
// writes each function's value on a grid of inputs into an SSBO.
#include <epoxy/gl.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "gl/gl_test_support.hpp"
#include "gl/sky_blocks.hpp"
#include "gl/uniform_buffer.hpp"
#include "marea/gl/program.hpp"
#include "marea/optics.hpp"
#include "marea/sky_model.hpp"

namespace marea::test {
namespace {

namespace fs = std::filesystem;

class GlslTwinsGLTest : public GLTest {
 protected:
  // Builds `body` as twins/<name>.comp in a scratch override directory; its
  // includes resolve to the embedded shaders.
  gl::Program compute(const std::string& name, const std::string& body) {
    const fs::path dir = fs::path(MAREA_TEST_OUTPUT_DIR) / "glsl_twins";
    fs::create_directories(dir / "twins");
    std::ofstream(dir / "twins" / (name + ".comp")) << body;
    gl::ShaderLibrary lib(logger());
    lib.set_override_dir(dir);
    gl::Program p = gl::Program::build({.name = name, .stages = {"twins/" + name + ".comp"}, .defines = {}}, lib, logger());
    EXPECT_TRUE(p.ok()) << captured.dump();
    return p;
  }

  // Runs `p` over `in` (one vec4 per item) and returns `out_per_item` vec4s per item.
  std::vector<glm::vec4> run(const gl::Program& p, const std::vector<glm::vec4>& in, int out_per_item) {
    GLuint buf[2];
    glCreateBuffers(2, buf);
    glNamedBufferData(buf[0], static_cast<GLsizeiptr>(in.size() * sizeof(glm::vec4)), in.data(), GL_STATIC_DRAW);
    std::vector<glm::vec4> out(in.size() * static_cast<size_t>(out_per_item), glm::vec4(-12345.0f));
    const auto out_bytes = static_cast<GLsizeiptr>(out.size() * sizeof(glm::vec4));
    glNamedBufferData(buf[1], out_bytes, out.data(), GL_DYNAMIC_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buf[0]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buf[1]);
    p.use();
    p.set("u_count", static_cast<int>(in.size()));
    glDispatchCompute(static_cast<GLuint>((in.size() + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glGetNamedBufferSubData(buf[1], 0, out_bytes, out.data());
    glUseProgram(0);
    glDeleteBuffers(2, buf);
    return out;
  }
};

constexpr const char* kOpticsShader = R"(
#include "../common/optics.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer In { vec4 inputs[]; };   // (cos_i, n1, n2, 0)
layout(std430, binding = 1) writeonly buffer Out { vec4 outputs[]; };
uniform int u_count;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(u_count)) return;
  float c = inputs[i].x, n1 = inputs[i].y, n2 = inputs[i].z;
  float f0 = fresnel_f0(n1, n2);
  outputs[3u * i] = vec4(f0, fresnel_schlick(c, f0), fresnel_dielectric(c, n1, n2), fresnel_schlick_tir(c, n1, n2));
  outputs[3u * i + 1u] = vec4(fresnel_term(c, n1, n2, 0), fresnel_term(c, n1, n2, 1), 0.0, 0.0);
  // The lake refracts with GLSL's refract(); optics::refract claims to be its twin.
  vec3 I = vec3(sqrt(max(1.0 - c * c, 0.0)), -c, 0.0);
  outputs[3u * i + 2u] = vec4(refract(I, vec3(0.0, 1.0, 0.0), n1 / n2), 0.0);
}
)";

TEST_F(GlslTwinsGLTest, OpticsGlslMatchesTheCppFunctionsOnAGrid) {
  const gl::Program p = compute("optics", kOpticsShader);
  ASSERT_TRUE(p.ok());
  // Air/water both ways, glass, sea water, an index ratio near 1.
  const double pairs[][2] = {{1.0, 1.333}, {1.333, 1.0}, {1.0, 1.5}, {1.5, 1.0}, {1.0003, 1.339}, {1.333, 1.34}};
  constexpr int kCos = 101;
  std::vector<glm::vec4> in;
  for (const auto& pr : pairs)
    for (int j = 0; j < kCos; ++j) in.emplace_back(static_cast<float>(j) / (kCos - 1), pr[0], pr[1], 0.0f);
  const std::vector<glm::vec4> out = run(p, in, 3);

  int compared = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    // C++ in double on the same (float) inputs.
    const double c = in[i].x, n1 = in[i].y, n2 = in[i].z;
    const double eta = n1 / n2, sin2_t = eta * eta * (1.0 - c * c);
    // Within 1e-3 of the critical angle the exact reflectance has an
    // infinite slope in cos_i: float rounding of the input moves it by more
    // than any tolerance. Elsewhere float agrees to ~1e-6.
    if (std::abs(sin2_t - 1.0) < 1e-3) continue;
    const glm::vec4 a = out[3 * i], b = out[3 * i + 1], r = out[3 * i + 2];
    const std::string at = "cos_i " + std::to_string(c) + " n1 " + std::to_string(n1) + " n2 " + std::to_string(n2);
    const double f0 = optics::fresnel_f0(n1, n2);
    constexpr double kTol = 2e-5;
    EXPECT_NEAR(a.x, f0, kTol) << at;
    EXPECT_NEAR(a.y, optics::fresnel_schlick(c, f0), kTol) << at;
    EXPECT_NEAR(a.z, optics::fresnel_dielectric(c, n1, n2), kTol) << at;
    EXPECT_NEAR(a.w, optics::fresnel_schlick_tir(c, n1, n2), kTol) << at;
    EXPECT_NEAR(b.x, optics::fresnel_schlick_tir(c, n1, n2), kTol) << at;
    EXPECT_NEAR(b.y, optics::fresnel_dielectric(c, n1, n2), kTol) << at;
    // GLSL refract returns the zero vector on total internal reflection.
    const glm::dvec3 I(std::sqrt(std::max(1.0 - c * c, 0.0)), -c, 0.0);
    const auto t = optics::refract(I, {0, 1, 0}, eta);
    const glm::dvec3 want = t ? *t : glm::dvec3(0.0);
    EXPECT_NEAR(r.x, want.x, kTol) << at;
    EXPECT_NEAR(r.y, want.y, kTol) << at;
    EXPECT_NEAR(r.z, want.z, kTol) << at;
    ++compared;
  }
  EXPECT_GT(compared, 580);  // of 606: only the few inputs at a critical angle are skipped
  MAREA_VERIFY_NO_GL_ERROR();
}

constexpr const char* kSkyShader = R"(
#include "../sky/preetham.glsl"
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer In { vec4 inputs[]; };  // (dir, 0)
layout(std430, binding = 1) writeonly buffer Out { vec4 outputs[]; };
uniform int u_count;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(u_count)) return;
  outputs[i] = vec4(preetham_radiance(inputs[i].xyz), 0.0);
}
)";

TEST_F(GlslTwinsGLTest, PreethamGlslMatchesTheCppSkyOverTheSphere) {
  const gl::Program p = compute("sky", kSkyShader);
  ASSERT_TRUE(p.ok());
  // Directions: 24 azimuths x 19 elevations from -30 to +90 degrees.
  std::vector<glm::vec4> in;
  constexpr double kPi = std::numbers::pi;
  for (int e = 0; e <= 18; ++e)
    for (int a = 0; a < 24; ++a) {
      const double el = (-30.0 + e * 120.0 / 18.0) * kPi / 180.0, az = a * 2 * kPi / 24;
      in.emplace_back(std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az), 0.0f);
    }
  for (const SkyModelDesc& d : {SkyModelDesc{.sun_elevation_deg = 40, .sun_azimuth_deg = 200, .turbidity = 3},
                                SkyModelDesc{.sun_elevation_deg = 4, .sun_azimuth_deg = 90, .turbidity = 2},
                                SkyModelDesc{.sun_elevation_deg = 70, .sun_azimuth_deg = 10, .turbidity = 8},
                                SkyModelDesc{.sun_elevation_deg = -4, .sun_azimuth_deg = 270, .turbidity = 4}}) {
    const PreethamSky sky(d);
    p.use();
    // The PreethamSky block exactly as src/gl/sky.cpp fills it.
    const gl::detail::UniformBuffer<gl::detail::PreethamSkyBlock> block(gl::detail::kPreethamSkyBinding);
    block.upload(gl::detail::preetham_sky_block(sky));
    const std::vector<glm::vec4> out = run(p, in, 1);
    double worst = 0;
    for (size_t i = 0; i < in.size(); ++i) {
      const glm::dvec3 want = sky.radiance(glm::dvec3(in[i]));
      for (int c = 0; c < 3; ++c) {
        // Relative to the channel's size (float exp and pow), 1e-4 of the zenith scale at least.
        const double scale = std::max(std::abs(want[c]), 1e-4 * sky.coefficients().zenith.x);
        worst = std::max(worst, std::abs(static_cast<double>(out[i][c]) - want[c]) / scale);
      }
    }
    EXPECT_LT(worst, 2e-3) << "sun elevation " << d.sun_elevation_deg << " turbidity " << d.turbidity;
  }
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
