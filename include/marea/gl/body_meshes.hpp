// marea/gl/body_meshes.hpp -- floating bodies (marea/bodies.hpp) on
// screen: each body's mesh placed at its pose, flat-shaded, lit as the
// lake's own objects are (Lambertian sun and sky, darker below the
// waterline; shaders/objects/), into the bound framebuffer with depth
// testing. Drawn from a scene hook (marea/gl/scene_hook.hpp), the bodies
// appear in the main view and in the water's reflection captures, and the
// water composes over them depth-tested (hidden below the surface, seen
// through it where the refraction reads the caller's scene).
//
// A splash's spray droplets (marea/spray.hpp) are drawn with them, as small
// white octahedra.
//
// What it does NOT do: no simulation (update() reads the BodyWorld's
// poses and the droplets' positions), no textures, no shadows.
//
// Usage (the GL thread, context current):
//   marea::gl::BodyMeshes bodies(shaders, log);
//   lake.set_scene_hook([&](const marea::gl::ScenePassRequest& r) { bodies.draw(r); },
//                       marea::gl::SceneHookPasses::captures_and_main);
//   ... each frame: world.advance(dt, water); bodies.update(world); lake.render(...);
//
// Errors: shader failures fall back (program.hpp). GL state: draw() sets
// the program, the vertex array, texture unit 0 and uniform buffer
// bindings 8 and 11 (the ScenePass and Display blocks) as a hook may; the
// renderer re-sets what it needs after a hook. It reads the Underwater
// block at binding 22 (the water between an eye under the surface and the
// body, docs/optics.md), which the lake's and the ocean's render() bind for
// their hooks; drawn outside them, bind nothing there (or a zeroed buffer):
// the fog is then off. Thread safety: GL thread only.
#pragma once

#include <glm/vec3.hpp>

#include <memory>
#include <span>
#include <vector>

#include "marea/bodies.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/scene_hook.hpp"
#include "marea/log.hpp"
#include "marea/spray.hpp"

namespace marea::gl {

namespace detail {
struct BodyMeshesState;  // src/gl/body_meshes.cpp
}  // namespace detail

class BodyMeshes {
 public:
  BodyMeshes(const ShaderLibrary& shaders, const Logger& log);
  ~BodyMeshes();
  BodyMeshes(BodyMeshes&&) noexcept;
  BodyMeshes& operator=(BodyMeshes&&) noexcept;

  // Places every body of `world` at its pose (world-space triangles, flat
  // normals), each with its albedo: body k takes palette colour k mod 6
  // (linear sRGB: white, red, yellow, blue, green, brown).
  // With `spray` (marea/spray.hpp), each droplet too, as a white
  // octahedron of the droplet radius `droplet_radius_m` at its position.
  void update(const BodyWorld& world, std::span<const SprayDroplet> spray = {}, double droplet_radius_m = 0.01);
  // Draws them for a scene pass (the request's view, projection, clip
  // plane, light, depth convention and output encoding).
  void draw(const ScenePassRequest& pass) const;

  int triangles() const;
  bool ok() const;  // the program built without falling back

 private:
  std::unique_ptr<detail::BodyMeshesState> impl_;
};

}  // namespace marea::gl
