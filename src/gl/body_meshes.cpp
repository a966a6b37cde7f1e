// The bodies' meshes on screen (marea/gl/body_meshes.hpp): world-space
// triangles rebuilt from the poses each update, drawn with the objects
// program the lake's posts and rock use.
#include "marea/gl/body_meshes.hpp"

#include <epoxy/gl.h>

#include <cstddef>
#include <utility>

#include "frame_constants.hpp"
#include "gl_util.hpp"
#include "scene_meshes.hpp"
#include "uniform_blocks.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl {

namespace detail {
struct BodyMeshesState {
  Program program;
  GlObject vbo, vao;
  size_t capacity = 0;  // vertices the buffer holds
  int vertices = 0;
  std::vector<MeshVertex> staging;
  UniformBuffer<ScenePassBlock> pass_block{kScenePassBinding};
  UniformBuffer<DisplayBlock> display_block{kDisplayBinding};
};
}  // namespace detail

namespace {

const glm::vec3 kPalette[6] = {{0.80f, 0.78f, 0.72f}, {0.70f, 0.08f, 0.05f}, {0.85f, 0.65f, 0.10f},
                               {0.10f, 0.25f, 0.65f}, {0.15f, 0.45f, 0.15f}, {0.40f, 0.26f, 0.13f}};

glm::vec3 to_vec(const Vec3d& v) { return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])}; }

}  // namespace

BodyMeshes::BodyMeshes(const ShaderLibrary& shaders, const Logger& log)
    : impl_(std::make_unique<detail::BodyMeshesState>()) {
  impl_->program = Program::build(
      {.name = "bodies", .stages = {"objects/objects.vert", "objects/objects.frag"}, .defines = {}}, shaders, log);
}

BodyMeshes::~BodyMeshes() = default;
BodyMeshes::BodyMeshes(BodyMeshes&&) noexcept = default;
BodyMeshes& BodyMeshes::operator=(BodyMeshes&&) noexcept = default;

void BodyMeshes::update(const BodyWorld& world, std::span<const SprayDroplet> spray, double droplet_radius_m) {
  detail::BodyMeshesState& s = *impl_;
  s.staging.clear();
  size_t k = 0;
  for (BodyId id : world.bodies()) {
    const Result<const TriangleMesh*> mesh = world.mesh(id);
    const Result<BodyState> st = world.state(id);
    if (!mesh || !st) continue;
    const glm::vec3 albedo = kPalette[k++ % 6];
    const TriangleMesh& m = **mesh;
    for (const auto& t : m.triangles) {
      glm::vec3 p[3];
      for (int c = 0; c < 3; ++c) {
        const Vec3d w = rotate(st->orientation, m.vertices[t[static_cast<size_t>(c)]]);
        p[c] = to_vec({w[0] + st->position_m[0], w[1] + st->position_m[1], w[2] + st->position_m[2]});
      }
      const glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
      const float len = glm::length(n);
      if (!(len > 0.0f)) continue;
      for (const glm::vec3& q : p) s.staging.push_back({q, n / len, albedo});
    }
  }
  // The spray: an octahedron per droplet (8 faces, outward normals), white.
  const float r = static_cast<float>(droplet_radius_m);
  const glm::vec3 axes[6] = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
  for (const SprayDroplet& d : spray) {
    const glm::vec3 c = to_vec(d.position_m);
    for (int sx = 0; sx < 2; ++sx)
      for (int sy = 2; sy < 4; ++sy)
        for (int sz = 4; sz < 6; ++sz) {
          glm::vec3 p[3] = {c + axes[sx], c + axes[sy], c + axes[sz]};
          glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
          if (glm::dot(n, axes[sx] + axes[sy] + axes[sz]) < 0.0f) {
            std::swap(p[1], p[2]);
            n = -n;
          }
          const float len = glm::length(n);
          if (!(len > 0.0f)) continue;
          for (const glm::vec3& q : p) s.staging.push_back({q, n / len, glm::vec3(0.9f)});
        }
  }
  s.vertices = static_cast<int>(s.staging.size());
  if (s.staging.size() > s.capacity || !s.vao) {
    // Grow (and first create) the buffer; later updates only write it.
    s.capacity = std::max<size_t>(s.staging.size() * 2, 64);
    GLuint id = 0;
    glCreateBuffers(1, &id);
    glNamedBufferStorage(id, static_cast<GLsizeiptr>(s.capacity * sizeof(detail::MeshVertex)), nullptr,
                         GL_DYNAMIC_STORAGE_BIT);
    s.vbo = GlObject(id, GlObjectKind::buffer);
    s.vao = detail::make_vertex_array();
    glVertexArrayVertexBuffer(s.vao.id(), 0, s.vbo.id(), 0, sizeof(detail::MeshVertex));
    detail::vertex_attribute(s.vao.id(), 0, 3, offsetof(detail::MeshVertex, position));
    detail::vertex_attribute(s.vao.id(), 1, 3, offsetof(detail::MeshVertex, normal));
    detail::vertex_attribute(s.vao.id(), 2, 3, offsetof(detail::MeshVertex, albedo));
  }
  if (!s.staging.empty())
    glNamedBufferSubData(s.vbo.id(), 0, static_cast<GLsizeiptr>(s.staging.size() * sizeof(detail::MeshVertex)),
                         s.staging.data());
}

void BodyMeshes::draw(const ScenePassRequest& r) const {
  const detail::BodyMeshesState& s = *impl_;
  if (s.vertices == 0) return;
  ScenePass pass;
  pass.view_proj = r.projection * r.view;
  pass.eye = r.eye;
  pass.clip_plane = r.clip_plane;
  pass.display = r.kind == ScenePassKind::main;
  pass.output = r.output;
  pass.depth = r.depth;
  pass.exposure = r.exposure;
  pass.sun_dir = r.sun_dir;
  pass.sun_irradiance = r.sun_irradiance;
  pass.sky_cubemap = r.sky_cubemap;
  pass.sky_ambient_lod = r.sky_ambient_lod;
  pass.visibility_m = r.visibility_m;
  s.pass_block.upload(detail::scene_pass_block(pass));
  s.display_block.upload(detail::display_block(pass.display, pass.output, pass.exposure));
  s.program.use();
  s.program.set_texture("u_sky", 0, GL_TEXTURE_CUBE_MAP, pass.sky_cubemap.id);
  glBindVertexArray(s.vao.id());
  glDrawArrays(GL_TRIANGLES, 0, s.vertices);
  glBindVertexArray(0);
}

int BodyMeshes::triangles() const { return impl_->vertices / 3; }
bool BodyMeshes::ok() const { return impl_->program.ok(); }

}  // namespace marea::gl
