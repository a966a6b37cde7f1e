// The caller's scene textures for refraction (FrameTarget::scene_colour /
// scene_depth, marea/gl/frame.hpp) on a water program that includes
// shaders/common/scene_refraction.glsl (internal to marea::gl).
#pragma once

#include <set>
#include <string>

#include "marea/gl/frame.hpp"
#include "marea/gl/program.hpp"
#include "marea/log.hpp"
#include "marea/view.hpp"
#include "uniform_blocks.hpp"
#include "uniform_buffer.hpp"

namespace marea::gl::detail {

inline constexpr int kSceneRefractionUnits = 2;

// A water program's scene-refraction state: the problems already logged
// and the buffer of its SceneRefraction block (binding 17).
struct SceneRefractionState {
  std::set<std::string> logged;  // scene-texture problems said once
  UniformBuffer<SceneRefractionBlock> block{kSceneRefractionBinding};
};

// Checks the textures (both or neither, GL_TEXTURE_2D, not attached to the
// bound draw framebuffer), logging each problem once ("frame.bad_scene_texture",
// "frame.scene_texture_bound") and turning the refraction off for it; binds
// them to units first_unit, first_unit + 1 (unbound units when off: every
// sampler keeps a unit of its own) and uploads the SceneRefraction block.
// Returns whether the scene refraction is on.
// view_proj, eye, depth: the main pass's (absolute projection * view).
bool bind_scene_refraction(const Program& program, TextureRef scene_colour, TextureRef scene_depth,
                           const glm::mat4& view_proj, const glm::vec3& eye, const DepthConvention& depth,
                           int first_unit, const Logger& log, SceneRefractionState& state);

}  // namespace marea::gl::detail
