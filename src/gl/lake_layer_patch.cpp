// The lake's grid refined under its first surface layer (lake_layer_patch.hpp).
#include "lake_layer_patch.hpp"

#include <algorithm>
#include <cmath>

#include <glm/vec3.hpp>

#include "gl_util.hpp"

namespace marea::gl::detail {

namespace {

GlObject vertex_array_of(GLuint vbo, GLuint ibo) {
  GlObject vao = make_vertex_array();
  glVertexArrayVertexBuffer(vao.id(), 0, vbo, 0, sizeof(glm::vec3));
  glVertexArrayElementBuffer(vao.id(), ibo);
  vertex_attribute(vao.id(), 0, 3, 0);
  return vao;
}

}  // namespace

void LakeLayerPatch::draw(const std::vector<SurfaceLayer>& layers, GLuint grid_vbo, GLuint full_vao, GLsizei full_count,
                          int n, float e) {
  auto draw_full = [&] {
    fine_vertices_ = 0;
    glBindVertexArray(full_vao);
    glDrawElements(GL_TRIANGLES, full_count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
  };
  if (layers.empty() || !layers[0].displacement || !(layers[0].size_m.x > 0 && layers[0].size_m.y > 0)) {
    draw_full();
    return;
  }
  const SurfaceLayer& l = layers[0];
  // The grid's cells that touch the layer's rectangle: [i0, i1) x [j0, j1).
  const double ed = static_cast<double>(e), cell = 2.0 * ed / (n - 1);
  const auto lo = [&](double x) { return std::clamp(static_cast<int>(std::floor((x + ed) / cell)), 0, n - 1); };
  const auto hi = [&](double x) { return std::clamp(static_cast<int>(std::ceil((x + ed) / cell)), 0, n - 1); };
  Key k;
  k.i0 = lo(l.origin_m.x);
  k.i1 = hi(l.origin_m.x + l.size_m.x);
  k.j0 = lo(l.origin_m.y);
  k.j1 = hi(l.origin_m.y + l.size_m.y);
  if (k.i1 <= k.i0 || k.j1 <= k.j0) {
    draw_full();
    return;
  }
  // The patch's cells: no wider than the layer's texel (its texture's size).
  GLint w = 0, h = 0;
  glGetTextureLevelParameteriv(l.displacement.id, 0, GL_TEXTURE_WIDTH, &w);
  glGetTextureLevelParameteriv(l.displacement.id, 0, GL_TEXTURE_HEIGHT, &h);
  const double texel = std::min(l.size_m.x / std::max(w, 1), l.size_m.y / std::max(h, 1));
  k.mx = std::clamp(static_cast<int>(std::ceil((k.i1 - k.i0) * cell / texel - 1e-6)), 1, 2048);
  k.mz = std::clamp(static_cast<int>(std::ceil((k.j1 - k.j0) * cell / texel - 1e-6)), 1, 2048);
  if (!(k == key_) || !hole_vao_ || !fine_vao_) {
    key_ = k;
    // The grid without the hole (its own index buffer over the same vertices).
    std::vector<uint32_t> idx;
    for (int j = 0; j + 1 < n; ++j)
      for (int i = 0; i + 1 < n; ++i) {
        if (i >= k.i0 && i < k.i1 && j >= k.j0 && j < k.j1) continue;
        const auto a = static_cast<uint32_t>(j * n + i), b = a + 1, c = a + static_cast<uint32_t>(n), d = c + 1;
        idx.insert(idx.end(), {a, c, b, b, c, d});
      }
    hole_count_ = static_cast<GLsizei>(idx.size());
    hole_ibo_ = idx.empty() ? GlObject{} : make_buffer(idx);
    hole_vao_ = vertex_array_of(grid_vbo, hole_ibo_.id());
    // The patch: its corners are the grid's own vertices (the same float
    // expression as the lake's grid), its cells the texel or finer.
    const auto gx = [&](int i) { return -e + 2 * e * static_cast<float>(i) / static_cast<float>(n - 1); };
    const float x0 = gx(k.i0), x1 = gx(k.i1), z0 = gx(k.j0), z1 = gx(k.j1);
    std::vector<glm::vec3> v;
    v.reserve(static_cast<size_t>(k.mx + 1) * static_cast<size_t>(k.mz + 1));
    for (int j = 0; j <= k.mz; ++j)
      for (int i = 0; i <= k.mx; ++i) {
        const float x = i == k.mx ? x1 : x0 + (x1 - x0) * static_cast<float>(i) / static_cast<float>(k.mx);
        const float z = j == k.mz ? z1 : z0 + (z1 - z0) * static_cast<float>(j) / static_cast<float>(k.mz);
        v.emplace_back(x, 0.0f, z);
      }
    std::vector<uint32_t> fidx;
    fidx.reserve(static_cast<size_t>(k.mx) * static_cast<size_t>(k.mz) * 6);
    const auto row = static_cast<uint32_t>(k.mx + 1);
    for (int j = 0; j < k.mz; ++j)
      for (int i = 0; i < k.mx; ++i) {
        const auto a = static_cast<uint32_t>(j) * row + static_cast<uint32_t>(i), b = a + 1, c = a + row, d = c + 1;
        fidx.insert(fidx.end(), {a, c, b, b, c, d});
      }
    fine_vertices_ = static_cast<GLsizei>(v.size());
    fine_count_ = static_cast<GLsizei>(fidx.size());
    fine_vbo_ = make_buffer(v);
    fine_ibo_ = make_buffer(fidx);
    fine_vao_ = vertex_array_of(fine_vbo_.id(), fine_ibo_.id());
  }
  fine_vertices_ = static_cast<GLsizei>((k.mx + 1) * (k.mz + 1));
  if (hole_count_ > 0) {
    glBindVertexArray(hole_vao_.id());
    glDrawElements(GL_TRIANGLES, hole_count_, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(fine_vao_.id());
  glDrawElements(GL_TRIANGLES, fine_count_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace marea::gl::detail
