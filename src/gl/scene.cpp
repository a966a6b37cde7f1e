// The lake scene's terrain and objects: GPU buffers, heightmap texture, draws.
#include "marea/gl/scene.hpp"

#include <epoxy/gl.h>

#include <cstddef>

#include "frame_constants.hpp"
#include "gl_state.hpp"
#include "gl_util.hpp"
#include "scene_meshes.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl {

struct detail::LakeSceneState {
  Heightfield hf;
  GlObject terrain_vbo, terrain_ibo, terrain_vao, objects_vbo, objects_ibo, objects_vao, heightmap;
  GLsizei terrain_indices = 0, object_indices = 0;
  Program terrain_program, objects_program;
  detail::UniformBuffer<detail::ScenePassBlock> pass_block{detail::kScenePassBinding};
  detail::UniformBuffer<detail::DisplayBlock> display_block{detail::kDisplayBinding};
};

namespace {

// Interleaved MeshVertex buffers bound to attributes 0 (position), 1
// (normal) and 2 (albedo).
void upload(const detail::MeshData& m, GlObject& vbo, GlObject& ibo, GlObject& vao) {
  vbo = detail::make_buffer(m.vertices);
  ibo = detail::make_buffer(m.indices);
  vao = detail::make_vertex_array();
  glVertexArrayVertexBuffer(vao.id(), 0, vbo.id(), 0, sizeof(detail::MeshVertex));
  glVertexArrayElementBuffer(vao.id(), ibo.id());
  detail::vertex_attribute(vao.id(), 0, 3, offsetof(detail::MeshVertex, position));
  detail::vertex_attribute(vao.id(), 1, 3, offsetof(detail::MeshVertex, normal));
  detail::vertex_attribute(vao.id(), 2, 3, offsetof(detail::MeshVertex, albedo));
}

// What stays a uniform: the sky sampler (opaque types cannot be block members).
void set_pass(const Program& p, const ScenePass& pass) {
  p.use();
  p.set_texture("u_sky", 0, GL_TEXTURE_CUBE_MAP, pass.sky_cubemap.id);
  // Caustics (shaders/caustics/caustics_light.glsl): unit 1, off without a texture.
  p.set_texture("u_caustics", 1, GL_TEXTURE_2D, pass.caustics.id);
  p.set("u_caustics_on", pass.caustics.id != 0 ? 1 : 0);
  p.set("u_caustics_rect", pass.caustics_rect);
  p.set("u_caustics_level", pass.caustics_water_level_m);
}

}  // namespace

LakeScene::LakeScene(const ShaderLibrary& shaders, const Logger& log, const LakeBasinDesc& basin,
                     const SceneObjectsDesc& objects)
    : impl_(std::make_unique<detail::LakeSceneState>()) {
  detail::LakeSceneState& s = *impl_;
  s.hf = make_lake_basin(basin);
  const detail::MeshData terrain = detail::terrain_mesh(s.hf);
  upload(terrain, s.terrain_vbo, s.terrain_ibo, s.terrain_vao);
  s.terrain_indices = static_cast<GLsizei>(terrain.indices.size());
  const detail::MeshData obj = detail::lake_objects(objects);
  if (!obj.indices.empty()) {
    upload(obj, s.objects_vbo, s.objects_ibo, s.objects_vao);
    s.object_indices = static_cast<GLsizei>(obj.indices.size());
  }
  // Heightmap: one R32F texel per sample, linear filtering, clamped.
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  s.heightmap = GlObject(id, GlObjectKind::texture);
  glTextureStorage2D(id, 1, GL_R32F, s.hf.resolution, s.hf.resolution);
  glTextureSubImage2D(id, 0, 0, 0, s.hf.resolution, s.hf.resolution, GL_RED, GL_FLOAT, s.hf.heights.data());
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  s.terrain_program = Program::build(
      {.name = "terrain", .stages = {"terrain/terrain.vert", "terrain/terrain.frag"}, .defines = {}}, shaders, log);
  s.objects_program = Program::build(
      {.name = "objects", .stages = {"objects/objects.vert", "objects/objects.frag"}, .defines = {}}, shaders, log);
}

LakeScene::~LakeScene() = default;
LakeScene::LakeScene(LakeScene&&) noexcept = default;
LakeScene& LakeScene::operator=(LakeScene&&) noexcept = default;

void LakeScene::draw(const ScenePass& pass) const {
  const detail::LakeSceneState& s = *impl_;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(detail::depth_less(pass.depth));
  glDepthMask(GL_TRUE);
  glEnable(GL_CLIP_DISTANCE0);
  s.pass_block.upload(detail::scene_pass_block(pass));
  s.display_block.upload(detail::display_block(pass.display, pass.output, pass.exposure));
  set_pass(s.terrain_program, pass);
  glBindVertexArray(s.terrain_vao.id());
  glDrawElements(GL_TRIANGLES, s.terrain_indices, GL_UNSIGNED_INT, nullptr);
  if (s.object_indices > 0) {
    set_pass(s.objects_program, pass);
    glBindVertexArray(s.objects_vao.id());
    glDrawElements(GL_TRIANGLES, s.object_indices, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glDisable(GL_CLIP_DISTANCE0);
}

void LakeScene::draw_objects(const ScenePass& pass) const {
  const detail::LakeSceneState& s = *impl_;
  if (s.object_indices <= 0) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(detail::depth_less(pass.depth));
  glDepthMask(GL_TRUE);
  glEnable(GL_CLIP_DISTANCE0);
  s.pass_block.upload(detail::scene_pass_block(pass));
  s.display_block.upload(detail::display_block(pass.display, pass.output, pass.exposure));
  set_pass(s.objects_program, pass);
  glBindVertexArray(s.objects_vao.id());
  glDrawElements(GL_TRIANGLES, s.object_indices, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_CLIP_DISTANCE0);
}

bool LakeScene::has_objects() const { return impl_->object_indices > 0; }

const Heightfield& LakeScene::heightfield() const { return impl_->hf; }
TextureRef LakeScene::heightmap_texture() const { return {impl_->heightmap.id(), GL_TEXTURE_2D}; }

glm::vec4 LakeScene::heightmap_rect() const {
  // uv = ((x - x0) / spacing + 0.5) / n maps sample centres to texel centres.
  const Heightfield& hf = impl_->hf;
  const float h = hf.spacing_m(), n = static_cast<float>(hf.resolution);
  const float x0 = -0.5f * hf.size_m - 0.5f * h;
  return {x0, x0, 1.0f / (h * n), 1.0f / (h * n)};
}

int LakeScene::terrain_triangles() const { return impl_->terrain_indices / 3; }
int LakeScene::object_triangles() const { return impl_->object_indices / 3; }

bool LakeScene::reload_if_changed() {
  const bool a = impl_->terrain_program.reload_if_changed();
  const bool b = impl_->objects_program.reload_if_changed();
  return a || b;
}

bool LakeScene::ok() const { return impl_->terrain_program.ok() && impl_->objects_program.ok(); }

}  // namespace marea::gl
