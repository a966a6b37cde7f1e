// Extra displacement layers on a water program (surface_layers.hpp).
#include "surface_layers.hpp"

#include <epoxy/gl.h>

#include <cmath>
#include <string>

namespace marea::gl::detail {

std::vector<SurfaceLayer> usable_layers(std::span<const SurfaceLayer> layers, const Logger& log, bool& logged) {
  std::vector<SurfaceLayer> out;
  std::string why;
  for (size_t i = 0; i < layers.size(); ++i) {
    const SurfaceLayer& l = layers[i];
    const std::string who = "surface layer " + std::to_string(i);
    const bool rect_ok = std::isfinite(l.origin_m.x) && std::isfinite(l.origin_m.y) && std::isfinite(l.size_m.x) &&
                         std::isfinite(l.size_m.y) && l.size_m.x > 0 && l.size_m.y > 0;
    if (!l.displacement || l.displacement.target != GL_TEXTURE_2D)
      why = who + ": its displacement must be a GL_TEXTURE_2D";
    else if (l.slopes && l.slopes.target != GL_TEXTURE_2D)
      why = who + ": its slopes must be a GL_TEXTURE_2D (or none)";
    else if (!rect_ok)
      why = who + ": its rectangle must be finite with a size > 0 (got " + std::to_string(l.size_m.x) + " x " +
            std::to_string(l.size_m.y) + " m)";
    else if (!std::isfinite(l.fade_m) || !std::isfinite(l.weight))
      why = who + ": fade_m and weight must be finite";
    else if (out.size() == static_cast<size_t>(kMaxSurfaceLayers))
      why = "more than " + std::to_string(kMaxSurfaceLayers) + " surface layers; " + who + " and later are not drawn";
    else {
      out.push_back(l);
      continue;
    }
    if (!logged) {
      log.warning(out.size() == static_cast<size_t>(kMaxSurfaceLayers) ? "surface.too_many_layers" : "surface.bad_layer",
                  why + " (said once)");
      logged = true;
    }
  }
  return out;
}

void bind_surface_layers(const Program& p, std::span<const SurfaceLayer> layers, int first_unit,
                         const UniformBuffer<SurfaceLayersBlock>& block) {
  const int count = static_cast<int>(std::min(layers.size(), static_cast<size_t>(kMaxSurfaceLayers)));
  SurfaceLayersBlock b;
  b.u_layer_count = count;
  for (int i = 0; i < kMaxSurfaceLayers; ++i) {
    const bool used = i < count;
    const SurfaceLayer l = used ? layers[static_cast<size_t>(i)] : SurfaceLayer{};
    const std::string slot = std::to_string(i);
    if (p.has_uniform("u_layer_displacement" + slot))
      p.set_texture("u_layer_displacement" + slot, first_unit + 2 * i, GL_TEXTURE_2D, l.displacement.id);
    if (p.has_uniform("u_layer_slopes" + slot))
      p.set_texture("u_layer_slopes" + slot, first_unit + 2 * i + 1, GL_TEXTURE_2D, l.slopes.id);
    if (!used) continue;
    const glm::vec2 inv(1.0f / l.size_m.x, 1.0f / l.size_m.y);
    b.u_layer_rect[i] = glm::vec4(l.origin_m, inv);
    // Fade width in texture coordinates per axis (at most half the layer).
    b.u_layer_fade[i].value = glm::min(glm::vec2(std::max(l.fade_m, 0.0f)) * inv, glm::vec2(0.5f));
    b.u_layer_weight[i].value = l.weight;
    b.u_layer_has_slopes[i].value = l.slopes ? 1 : 0;
  }
  block.upload(b);
}

}  // namespace marea::gl::detail
