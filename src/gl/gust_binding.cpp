// Wind gusts on a water program (gust_binding.hpp).
#include "gust_binding.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace marea::gl::detail {

SurfaceGusts usable_gusts(const SurfaceGusts& g, const Logger& log, bool& logged) {
  if (!g.texture) return {};
  std::string why;
  const bool rect_ok = std::isfinite(g.origin_m.x) && std::isfinite(g.origin_m.y) && std::isfinite(g.size_m.x) &&
                       std::isfinite(g.size_m.y) && g.size_m.x > 0 && g.size_m.y > 0;
  if (g.texture.target != GL_TEXTURE_2D)
    why = "gusts: the texture must be a GL_TEXTURE_2D";
  else if (!rect_ok)
    why = "gusts: the rectangle must be finite with a size > 0 (got " + std::to_string(g.size_m.x) + " x " +
          std::to_string(g.size_m.y) + " m)";
  else if (!std::isfinite(g.fade_m) || !std::isfinite(g.weight) || g.weight < 0)
    why = "gusts: fade_m must be finite and weight finite and >= 0";
  else
    return g;
  if (!logged) log.warning("surface.bad_gusts", why + "; not drawn (said once)");
  logged = true;
  return {};
}

void bind_gusts(const Program& p, const SurfaceGusts& g, int unit) {
  const bool on = static_cast<bool>(g.texture);
  if (p.has_uniform("u_gust")) p.set_texture("u_gust", unit, GL_TEXTURE_2D, on ? g.texture.id : 0);
  if (p.has_uniform("u_gust_on")) p.set("u_gust_on", on ? 1 : 0);
  if (!on) return;
  const glm::vec2 inv(1.0f / g.size_m.x, 1.0f / g.size_m.y);
  if (p.has_uniform("u_gust_rect")) p.set("u_gust_rect", glm::vec4(g.origin_m, inv));
  // Fade width in texture coordinates per axis (at most half the rectangle).
  const glm::vec2 fade = glm::min(glm::vec2(std::max(g.fade_m, 0.0f)) * inv, glm::vec2(0.5f));
  if (p.has_uniform("u_gust_fade")) p.set("u_gust_fade", fade);
  if (p.has_uniform("u_gust_weight")) p.set("u_gust_weight", g.weight);
}

}  // namespace marea::gl::detail
