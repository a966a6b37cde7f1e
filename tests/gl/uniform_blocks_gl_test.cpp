// The std140 uniform blocks agree between C++ and GLSL (issue 7): for every
// program that uses a block, the driver's offset, type and array/matrix
// stride of each member, the block's data size and its binding point equal
// the C++ twin's offsetof, type, sizeof and binding constant
// (src/gl/uniform_blocks.hpp); each block is declared in exactly one shader
// file, and that file is embedded.
#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "gl/embedded_shaders.hpp"
#include "gl/gl_test_support.hpp"
#include "gl/uniform_blocks.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/ocean_simulation.hpp"
#include "marea/gl/reflection.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/gl/sky.hpp"

namespace marea::test {
namespace {

using gl::detail::Std140Member;
using gl::detail::Std140Type;

GLenum gl_type(Std140Type t) {
  switch (t) {
    case Std140Type::float_:
      return GL_FLOAT;
    case Std140Type::int_:
      return GL_INT;
    case Std140Type::vec2:
      return GL_FLOAT_VEC2;
    case Std140Type::vec3:
      return GL_FLOAT_VEC3;
    case Std140Type::vec4:
      return GL_FLOAT_VEC4;
    case Std140Type::mat4:
      return GL_FLOAT_MAT4;
  }
  return 0;
}

struct BlockSpec {
  const char* name;
  unsigned binding;
  size_t size;
  std::vector<Std140Member> members;
  const char* file;  // the one shader file that declares it
};

template <class Block>
BlockSpec spec(const char* name, unsigned binding, const char* file) {
  return {name, binding, sizeof(Block), gl::detail::std140_members(static_cast<const Block*>(nullptr)), file};
}

std::vector<BlockSpec> blocks() {
  return {
      {"ScenePass", gl::detail::kScenePassBinding, sizeof(gl::detail::ScenePassBlock),
       gl::detail::std140_members(static_cast<const gl::detail::ScenePassBlock*>(nullptr)), "common/scene.glsl"},
      {"OceanFrame", gl::detail::kOceanFrameBinding, sizeof(gl::detail::OceanFrameBlock),
       gl::detail::std140_members(static_cast<const gl::detail::OceanFrameBlock*>(nullptr)), "ocean/ocean_frame.glsl"},
      {"LakeWater", gl::detail::kLakeWaterBinding, sizeof(gl::detail::LakeWaterBlock),
       gl::detail::std140_members(static_cast<const gl::detail::LakeWaterBlock*>(nullptr)), "lake/lake_water.glsl"},
      spec<gl::detail::DisplayBlock>("Display", gl::detail::kDisplayBinding, "common/tonemap.glsl"),
      spec<gl::detail::SkyViewBlock>("SkyView", gl::detail::kSkyViewBinding, "sky/fullscreen.vert"),
      spec<gl::detail::PreethamSkyBlock>("PreethamSky", gl::detail::kPreethamSkyBinding, "sky/preetham.glsl"),
      spec<gl::detail::AtmosphereSkyBlock>("AtmosphereSky", gl::detail::kAtmosphereSkyBinding, "sky/atmosphere.glsl"),
      spec<gl::detail::SkyboxBlock>("Skybox", gl::detail::kSkyboxBinding, "sky/skybox.frag"),
      spec<gl::detail::OceanSkyCaptureBlock>("OceanSkyCapture", gl::detail::kOceanSkyCaptureBinding,
                                             "ocean/sky_capture.frag"),
      spec<gl::detail::OceanSimBlock>("OceanSim", gl::detail::kOceanSimBinding, "ocean_sim/sim_frame.glsl"),
      spec<gl::detail::SceneRefractionBlock>("SceneRefraction", gl::detail::kSceneRefractionBinding,
                                             "common/scene_refraction.glsl"),
      spec<gl::detail::SurfaceLayersBlock>("SurfaceLayers", gl::detail::kSurfaceLayersBinding,
                                           "common/surface_layers.glsl"),
      spec<gl::detail::UnderwaterBlock>("Underwater", gl::detail::kUnderwaterBinding, "common/underwater.glsl")};
}

struct Active {
  GLint offset, type, array_stride, matrix_stride, row_major, size;
};

// The block's members as the linked program reports them, by name.
std::map<std::string, Active> active_members(GLuint program, GLuint block) {
  GLint n = 0;
  glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &n);
  std::vector<GLint> idx(static_cast<size_t>(n));
  glGetActiveUniformBlockiv(program, block, GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES, idx.data());
  std::vector<GLuint> u(idx.begin(), idx.end());
  auto query = [&](GLenum what) {
    std::vector<GLint> v(u.size());
    glGetActiveUniformsiv(program, static_cast<GLsizei>(u.size()), u.data(), what, v.data());
    return v;
  };
  const auto off = query(GL_UNIFORM_OFFSET), type = query(GL_UNIFORM_TYPE), astride = query(GL_UNIFORM_ARRAY_STRIDE),
             mstride = query(GL_UNIFORM_MATRIX_STRIDE), row = query(GL_UNIFORM_IS_ROW_MAJOR),
             size = query(GL_UNIFORM_SIZE);
  std::map<std::string, Active> out;
  for (size_t i = 0; i < u.size(); ++i) {
    char name[256] = {};
    GLsizei len = 0;
    glGetActiveUniformName(program, u[i], sizeof name, &len, name);
    out[std::string(name, static_cast<size_t>(len))] = {off[i], type[i], astride[i], mstride[i], row[i], size[i]};
  }
  return out;
}

class UniformBlocksGLTest : public GLTest {};

TEST_F(UniformBlocksGLTest, EveryProgramsBlocksHaveTheCppLayout) {
  gl::ShaderLibrary shaders(logger());
  struct Case {
    const char* program;
    std::vector<std::string> stages;
    std::vector<std::string> modules;  // the water's reflection technique, linked beside its fragment stage
    std::vector<const char*> uses;
    std::vector<std::string> defines = {};
  };
  // The GPU simulation's passes, built with the defines src/gl/ocean_simulation_gpu.cpp gives them.
  const std::vector<std::string> sim_defines = {"MAX_CASCADES " + std::to_string(gl::detail::kMaxCascades),
                                                "DISPLACEMENT_FORMAT rgba16f", "SLOPE_FORMAT rgba16f"};
  const std::vector<Case> cases = {
      {"ocean",
       {"ocean/ocean.vert", "ocean/ocean.frag"},
       {gl::StaticEnvironment::module_path()},
       {"ScenePass", "OceanFrame", "Display", "SceneRefraction", "SurfaceLayers", "Underwater"}},
      {"ocean",
       {"ocean/ocean.vert", "ocean/ocean.frag"},
       {gl::DynamicCubemap::module_path()},
       {"ScenePass", "OceanFrame", "Display", "SceneRefraction", "SurfaceLayers", "Underwater"}},
      {"terrain", {"terrain/terrain.vert", "terrain/terrain.frag"}, {}, {"ScenePass", "Display", "Underwater"}},
      {"objects", {"objects/objects.vert", "objects/objects.frag"}, {}, {"ScenePass", "Display", "Underwater"}},
      {"lake",
       {"lake/lake.vert", "lake/lake.frag"},
       {gl::DynamicCubemap::module_path()},
       {"ScenePass", "LakeWater", "Display", "SceneRefraction", "SurfaceLayers", "Underwater"}},
      {"lake",
       {"lake/lake.vert", "lake/lake.frag"},
       {gl::StaticEnvironment::module_path()},
       {"ScenePass", "LakeWater", "Display", "SceneRefraction", "SurfaceLayers", "Underwater"}},
      {"sky_cube", {"sky/fullscreen.vert", "sky/sky_cube.frag"}, {}, {"SkyView", "PreethamSky"}},
      {"atmosphere_cube", {"sky/fullscreen.vert", "sky/atmosphere_cube.frag"}, {}, {"SkyView", "AtmosphereSky"}},
      {"skybox", {"sky/fullscreen.vert", "sky/skybox.frag"}, {}, {"SkyView", "Skybox", "Display", "Underwater"}},
      {"ocean_sky", {"sky/fullscreen.vert", "ocean/sky_capture.frag"}, {}, {"SkyView", "OceanSkyCapture"}},
      {"evolve", {"ocean_sim/evolve.comp"}, {}, {"OceanSim"}, sim_defines},
      {"foam", {"ocean_sim/foam.comp"}, {}, {"OceanSim"}, sim_defines},
      {"pack", {"ocean_sim/pack.comp"}, {}, {"OceanSim"}, sim_defines},
  };
  size_t checked = 0, expected = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.program);
    const gl::Program p =
        gl::Program::build({.name = c.program, .stages = c.stages, .defines = c.defines}, c.modules, shaders, logger());
    ASSERT_TRUE(p.ok()) << captured.dump();
    for (const BlockSpec& b : blocks()) {
      const bool used = std::find(c.uses.begin(), c.uses.end(), std::string(b.name)) != c.uses.end();
      const GLuint index = glGetUniformBlockIndex(p.id(), b.name);
      if (!used) {
        EXPECT_EQ(index, GL_INVALID_INDEX) << b.name;
        continue;
      }
      SCOPED_TRACE(b.name);
      ASSERT_NE(index, GL_INVALID_INDEX);
      expected += b.members.size();
      GLint size = 0, binding = -1;
      glGetActiveUniformBlockiv(p.id(), index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
      glGetActiveUniformBlockiv(p.id(), index, GL_UNIFORM_BLOCK_BINDING, &binding);
      EXPECT_EQ(static_cast<size_t>(size), b.size) << "GL_UNIFORM_BLOCK_DATA_SIZE vs sizeof";
      EXPECT_EQ(binding, static_cast<GLint>(b.binding)) << "layout(binding) vs the C++ constant";
      std::map<std::string, Active> gl_members = active_members(p.id(), index);
      for (const Std140Member& m : b.members) {
        const auto it = gl_members.find(m.name);
        if (it == gl_members.end()) {
          ADD_FAILURE() << m.name << " is in the C++ struct but not an active member of the GLSL block";
          continue;
        }
        const Active& a = it->second;
        EXPECT_EQ(static_cast<size_t>(a.offset), m.offset) << m.name << ": GL_UNIFORM_OFFSET vs offsetof";
        EXPECT_EQ(static_cast<GLenum>(a.type), gl_type(m.type)) << m.name << ": GL_UNIFORM_TYPE";
        EXPECT_EQ(a.size, m.array_size) << m.name;
        EXPECT_EQ(a.row_major, 0) << m.name;
        if (m.type == Std140Type::mat4) {
          EXPECT_EQ(a.matrix_stride, 16) << m.name;
        }
        // A scalar array: std140 rounds each element up to a vec4 (Std140ArrayFloat).
        EXPECT_EQ(a.array_stride, m.array_size > 1 ? 16 : 0) << m.name;
        gl_members.erase(it);
        ++checked;
      }
      for (const auto& [name, a] : gl_members) ADD_FAILURE() << name << " is in the GLSL block but not in the C++ twin";
    }
  }
  EXPECT_EQ(checked, expected) << "every C++ member was found in its program";
  EXPECT_GT(checked, 150u);
  MAREA_VERIFY_NO_GL_ERROR();
}

TEST_F(UniformBlocksGLTest, EachBlockIsDeclaredInOneEmbeddedFile) {
  for (const BlockSpec& b : blocks()) {
    SCOPED_TRACE(b.name);
    std::vector<std::string> declaring;
    const std::string decl = std::string("uniform ") + b.name + " {";
    for (const auto& e : gl::detail::embedded_shaders())
      if (e.text.find(decl) != std::string_view::npos) declaring.emplace_back(e.path);
    ASSERT_EQ(declaring.size(), 1u) << "declared in " << declaring.size() << " files";
    EXPECT_EQ(declaring[0], b.file);
    const std::string binding = "layout(std140, binding = " + std::to_string(b.binding) + ") uniform " + b.name;
    for (const auto& e : gl::detail::embedded_shaders())
      if (e.path == b.file) {
        EXPECT_NE(e.text.find(binding), std::string_view::npos) << "expected: " << binding;
      }
  }
}

// The public calls that upload blocks outside a renderer's render()
// (Sky::update, Sky::draw, OceanSimulation::update on the compute path)
// leave every binding point of marea's range and the generic binding as
// the caller had them: an engine's buffers there survive.
TEST_F(UniformBlocksGLTest, PublicCallsOutsideRenderKeepTheCallersBindings) {
  GLuint engine = 0;
  glCreateBuffers(1, &engine);
  glNamedBufferStorage(engine, 4096, nullptr, GL_DYNAMIC_STORAGE_BIT);
  GLint align = 256;
  glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &align);
  auto bind_engine = [&] {
    for (GLuint point = gl::detail::kFirstBlockBinding; point <= gl::detail::kLastBlockBinding; ++point)
      glBindBufferRange(GL_UNIFORM_BUFFER, point, engine, (point % 4) * align, 64);
    glBindBuffer(GL_UNIFORM_BUFFER, engine);
  };
  auto expect_engine = [&](const char* after) {
    for (GLuint point = gl::detail::kFirstBlockBinding; point <= gl::detail::kLastBlockBinding; ++point) {
      GLint buffer = 0;
      GLint64 start = -1, size = -1;
      glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, point, &buffer);
      glGetInteger64i_v(GL_UNIFORM_BUFFER_START, point, &start);
      glGetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, point, &size);
      EXPECT_EQ(static_cast<GLuint>(buffer), engine) << after << ": point " << point;
      EXPECT_EQ(start, (point % 4) * align) << after << ": point " << point;
      EXPECT_EQ(size, 64) << after << ": point " << point;
    }
    GLint generic = 0;
    glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &generic);
    EXPECT_EQ(static_cast<GLuint>(generic), engine) << after << ": generic binding";
  };
  gl::ShaderLibrary shaders(logger());
  gl::Sky sky(shaders, logger(), 16);
  ASSERT_TRUE(sky.ok()) << captured.dump();
  bind_engine();
  ASSERT_TRUE(sky.update({.sun_elevation_deg = 30, .sun_azimuth_deg = 120, .turbidity = 3}));
  expect_engine("Sky::update");
  auto target = gl::RenderTarget::create(16, 16, logger());
  ASSERT_TRUE(target) << target.error().message;
  target->bind();
  sky.draw(glm::mat4(1.0f), glm::mat4(1.0f), {});
  expect_engine("Sky::draw");
  gl::OceanSimDesc desc;
  desc.ocean.resolution = 16;
  desc.ocean.cascade_count = 1;
  desc.path = gl::OceanSimPath::gpu_compute;
  gl::OceanSimulation sim = gl::OceanSimulation::create(desc, shaders, logger());
  ASSERT_EQ(sim.path(), gl::OceanSimPath::gpu_compute) << captured.dump();
  bind_engine();
  sim.update(0.5);
  sim.update(1.0);
  expect_engine("OceanSimulation::update");
  glDeleteBuffers(1, &engine);
  MAREA_VERIFY_NO_GL_ERROR();
}

// Hot reload through a block's include: an edit of the block file in an
// override directory rebuilds the program that includes it; a broken edit
// keeps the last good program and names the block file and line.
TEST_F(UniformBlocksGLTest, HotReloadSeesAnEditedBlockFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(MAREA_TEST_OUTPUT_DIR) / "uniform_blocks_gl_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "ocean");
  const fs::path file = dir / "ocean" / "ocean_frame.glsl";
  std::string text;
  for (const auto& e : gl::detail::embedded_shaders())
    if (e.path == "ocean/ocean_frame.glsl") text = std::string(e.text);
  ASSERT_FALSE(text.empty());
  auto write = [&](const std::string& t, int bump_s) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << t;
    fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(bump_s));
  };
  write(text, 0);
  gl::ShaderLibrary lib(logger());
  lib.set_override_dir(dir);
  gl::Program p =
      gl::Program::build({.name = "ocean", .stages = {"ocean/ocean.vert", "ocean/ocean.frag"}, .defines = {}},
                         {gl::StaticEnvironment::module_path()}, lib, logger());
  ASSERT_TRUE(p.ok()) << captured.dump();
  EXPECT_FALSE(p.reload_if_changed());
  write("// edited\n" + text, 2);
  EXPECT_TRUE(p.reload_if_changed()) << captured.dump();
  EXPECT_TRUE(p.ok());
  EXPECT_NE(glGetUniformBlockIndex(p.id(), "OceanFrame"), GL_INVALID_INDEX);
  // A member without its type: the build fails, the last good program stays.
  std::string broken = text;
  broken.replace(broken.find("float u_hs;"), 11, "u_hs;");
  write(broken, 4);
  EXPECT_FALSE(p.reload_if_changed());
  EXPECT_TRUE(p.ok()) << "the last good program keeps running";
  ASSERT_TRUE(p.last_error().has_value());
  EXPECT_NE(p.last_error()->message.find("ocean/ocean_frame.glsl:"), std::string::npos) << p.last_error()->message;
  captured.entries.clear();  // the reload failure was logged on purpose
  MAREA_VERIFY_NO_GL_ERROR();
}

}  // namespace
}  // namespace marea::test
