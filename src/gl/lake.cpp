// The lake's water plane: grid mesh and the "Crear Lago" program.
#include "marea/gl/lake.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "frame_constants.hpp"
#include "gl_state.hpp"
#include "gl_util.hpp"
#include "gust_binding.hpp"
#include "lake_layer_patch.hpp"
#include "scene_refraction.hpp"
#include "surface_layers.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl {

struct detail::LakeSurfaceState {
  GlObject vbo, ibo, vao;
  GLsizei indices = 0;
  int n = 2;                     // vertices per side
  float e = 1;                   // half extent, m
  detail::LakeLayerPatch patch;  // the grid refined under the first layer
  // One program per reflection module linked in (switching techniques back
  // and forth compiles each once); `current` is the one draw() uses.
  std::map<std::string, Program> programs;
  std::string current;
  ShaderLibrary shaders;
  Logger log;
  detail::SceneRefractionState scene_logged;  // scene-texture problems said once, the SceneRefraction block

  const Program& program_for(const std::string& module) {
    auto it = programs.find(module);
    if (it == programs.end())
      it = programs
               .emplace(module, Program::build({.name = "lake", .stages = {"lake/lake.vert", "lake/lake.frag"}, .defines = {}}, {module}, shaders, log))
               .first;
    current = module;
    return it->second;
  }
  detail::UniformBuffer<detail::ScenePassBlock> pass_block{detail::kScenePassBinding};
  detail::UniformBuffer<detail::LakeWaterBlock> water_block{detail::kLakeWaterBinding};
  detail::UniformBuffer<detail::DisplayBlock> display_block{detail::kDisplayBinding};
  detail::UniformBuffer<detail::SurfaceLayersBlock> layers_block{detail::kSurfaceLayersBinding};
};

LakeSurface::LakeSurface(const ShaderLibrary& shaders, const Logger& log, const LakeSurfaceDesc& desc)
    : impl_(std::make_unique<detail::LakeSurfaceState>()) {
  detail::LakeSurfaceState& s = *impl_;
  const int n = std::clamp(desc.grid, 2, 1024);
  const float e = std::isfinite(desc.half_extent_m) ? std::clamp(desc.half_extent_m, 1.0f, 1e5f) : 120.0f;
  // A grid, so the per-vertex terms (R9-R13) vary across the surface as the
  // thesis's vertex stage intends; positions on y = 0 (the shader moves them
  // to the water level).
  std::vector<glm::vec3> vertices;
  vertices.reserve(static_cast<size_t>(n) * static_cast<size_t>(n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      vertices.emplace_back(-e + 2 * e * static_cast<float>(i) / static_cast<float>(n - 1), 0.0f,
                            -e + 2 * e * static_cast<float>(j) / static_cast<float>(n - 1));
  const std::vector<uint32_t> idx = detail::grid_triangle_indices(n);
  s.indices = static_cast<GLsizei>(idx.size());
  s.n = n;
  s.e = e;
  s.vbo = detail::make_buffer(vertices);
  s.ibo = detail::make_buffer(idx);
  s.vao = detail::make_vertex_array();
  glVertexArrayVertexBuffer(s.vao.id(), 0, s.vbo.id(), 0, sizeof(glm::vec3));
  glVertexArrayElementBuffer(s.vao.id(), s.ibo.id());
  detail::vertex_attribute(s.vao.id(), 0, 3, 0);
  s.shaders = shaders;
  s.log = log;
  s.program_for(desc.reflection_module);
}

void LakeSurface::use_reflection_module(const std::string& module) { impl_->program_for(module); }

LakeSurface::~LakeSurface() = default;
LakeSurface::LakeSurface(LakeSurface&&) noexcept = default;
LakeSurface& LakeSurface::operator=(LakeSurface&&) noexcept = default;

void LakeSurface::draw(const LakeDrawParams& p) {
  detail::LakeSurfaceState& s = *impl_;
  const Program& prog = s.program_for(p.reflection ? p.reflection->fragment_module() : s.current);
  // The camera, the sun and the water's constants as the ScenePass and
  // LakeWater blocks (frame_constants.hpp); the maps are the height map's
  // and the reflection technique's samplers.
  s.pass_block.upload(detail::lake_surface_pass_block(p));
  s.water_block.upload(detail::lake_water_block(p));
  s.display_block.upload(detail::display_block(p.display, p.output, p.exposure));
  prog.use();
  prog.set_texture("u_heightmap", 0, GL_TEXTURE_2D, p.heightmap.id);
  detail::bind_surface_layers(prog, p.layers, 1, s.layers_block);
  constexpr int kSceneUnit = 1 + detail::kSurfaceLayerUnits;
  detail::bind_scene_refraction(prog, p.scene_colour, p.scene_depth, p.view_proj, p.eye, p.depth, kSceneUnit, s.log,
                                s.scene_logged);
  // Gusts (gust_binding.hpp has the unit table), the own objects' depth
  // (the soft waterline, lake/object_edge.glsl), then the technique.
  constexpr int kGustUnit = kSceneUnit + detail::kSceneRefractionUnits;
  constexpr int kObjectsUnit = kGustUnit + detail::kGustUnits;
  detail::bind_gusts(prog, p.gusts, kGustUnit);
  const bool objects_on = p.objects_depth.id != 0 && p.objects_viewport.z > 0.0f && p.objects_viewport.w > 0.0f;
  prog.set_texture("u_objects_depth", kObjectsUnit, GL_TEXTURE_2D, objects_on ? p.objects_depth.id : 0u);
  prog.set("u_objects_depth_on", objects_on ? 1 : 0);
  prog.set("u_objects_inv_view_proj", glm::inverse(p.view_proj));
  prog.set("u_objects_viewport", p.objects_viewport);
  prog.set("u_objects_zero_to_one", p.depth.range == DepthRange::zero_to_one ? 1 : 0);
  prog.set("u_objects_far_depth", p.depth.reversed ? 0.0f : 1.0f);
  if (p.reflection) p.reflection->bind(prog, kObjectsUnit + 1);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(detail::depth_less(p.depth));
  glDepthMask(GL_TRUE);
  // The shore's soft edge: the water's alpha fades it into what is already
  // drawn under it where it is only centimetres deep (shaders/lake/shore.glsl);
  // alpha 1 elsewhere leaves the image as without blending.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBlendEquation(GL_FUNC_ADD);
  s.patch.draw(p.layers, s.vbo.id(), s.vao.id(), s.indices, s.n, s.e);
}

bool LakeSurface::reload_if_changed() {
  bool any = false;
  for (auto& [module, program] : impl_->programs) any = program.reload_if_changed() || any;
  return any;
}
bool LakeSurface::ok() const {
  return std::all_of(impl_->programs.begin(), impl_->programs.end(), [](const auto& p) { return p.second.ok(); });
}

}  // namespace marea::gl
