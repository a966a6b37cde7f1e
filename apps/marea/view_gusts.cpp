// The viewer's wind gusts (view_gusts.hpp).
#include "view_gusts.hpp"

#include <imgui.h>

#include <cmath>

#include "marea/spectrum.hpp"

namespace marea::app {

ViewGusts::ViewGusts(const Logger& log, double extent_m, int resolution, bool enabled)
    : log_(log), extent_m_(extent_m), resolution_(resolution), enabled_(enabled) {}

void ViewGusts::set_wind(double speed_mps, double direction_deg) {
  if (speed_mps == wind_mps_ && direction_deg == wind_deg_) return;
  wind_mps_ = speed_mps;
  wind_deg_ = direction_deg;
  dirty_ = true;
}

void ViewGusts::rebuild() {
  dirty_ = false;
  auto f = GustField::create({.wind_speed_mps = wind_mps_,
                              .wind_direction_deg = wind_deg_,
                              .strength = strength_,
                              .size_m = size_m_,
                              .coverage = coverage_,
                              .seed = static_cast<uint64_t>(seed_)},
                             log_);
  if (!f) {
    last_error_ = f.error().message;
    field_.reset();
    return;
  }
  last_error_.clear();
  field_ = std::move(*f);
}

void ViewGusts::update(const Camera& camera, double time_s) {
  if (!enabled_) return;
  if (dirty_) rebuild();
  if (!field_) return;
  // The square's corner on whole texels, so the patches do not crawl as
  // the camera moves.
  const int n = resolution_;
  const double h = extent_m_ / n;
  const double x0 = std::floor((static_cast<double>(camera.position.x) - 0.5 * extent_m_) / h) * h;
  const double z0 = std::floor((static_cast<double>(camera.position.z) - 0.5 * extent_m_) / h) * h;
  if (auto ok =
          layer_.upload(*field_, {.origin_m = {x0, z0}, .size_m = {extent_m_, extent_m_}, .resolution = n}, time_s);
      !ok)
    last_error_ = ok.error().message;
}

gl::SurfaceGusts ViewGusts::gusts() const {
  if (!enabled_ || !field_ || !layer_.uploaded()) return {};
  return layer_.gusts();
}

void ViewGusts::panel(bool show_wind) {
  ImGui::Checkbox("gusts", &enabled_);
  bool changed = false;
  if (show_wind) {
    float u = static_cast<float>(wind_mps_);
    if (ImGui::SliderFloat("wind U10 (m/s)##gusts", &u, 0.0f, 20.0f)) {
      wind_mps_ = u;
      changed = true;
    }
  }
  changed |= ImGui::SliderFloat("gust strength (F - 1)", &strength_, 0.0f, 1.5f);
  changed |= ImGui::SliderFloat("gust size (m)", &size_m_, 2.0f, 400.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
  changed |= ImGui::SliderFloat("gust coverage", &coverage_, 0.0f, 2.0f);
  changed |= ImGui::InputInt("gust seed", &seed_);
  if (changed) dirty_ = true;
  if (field_) {
    ImGui::Text("mean factor %.3f, patch life %.1f s, drift %.1f m/s toward %.0f deg", field_->mean_factor(),
                field_->lifetime_s(), wind_mps_ * field_->desc().drift_ratio, wind_deg_);
    // Cox & Munk's roughness at a lone patch's peak against the background.
    ImGui::Text("short-wave mss at a peak: x%.2f",
                cox_munk_mean_square_slope(wind_mps_ * (1.0 + static_cast<double>(strength_))) /
                    cox_munk_mean_square_slope(wind_mps_));
  }
  if (!last_error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", last_error_.c_str());
}

}  // namespace marea::app
