// Small ImGui helpers shared by the viewer's scene panels.
#pragma once

#include <imgui.h>

#include <utility>
#include <vector>

#include "marea/sky_model.hpp"

namespace marea::app {

// A combo box over an enum; true when the value changed.
template <class E>
bool enum_combo(const char* label, E& value, const std::vector<std::pair<E, const char*>>& items) {
  size_t current = 0;
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].first == value) current = i;
  bool changed = false;
  if (ImGui::BeginCombo(label, items[current].second)) {
    for (size_t i = 0; i < items.size(); ++i) {
      if (ImGui::Selectable(items[i].second, i == current)) {
        value = items[i].first;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

// Sun direction and sky controls common to both scenes.
inline bool sun_and_sky_controls(float& elevation_deg, float& azimuth_deg, float& turbidity, float& exposure) {
  bool changed = ImGui::SliderFloat("sun elevation (deg)", &elevation_deg, -10.0f, 90.0f);
  changed |= ImGui::SliderFloat("sun azimuth (deg)", &azimuth_deg, 0.0f, 360.0f);
  changed |= ImGui::SliderFloat("turbidity", &turbidity, 1.7f, 10.0f);
  changed |= ImGui::SliderFloat("exposure", &exposure, 0.05f, 8.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  return changed;
}

// The clear-sky model (marea/sky_model.hpp): physical (default) or Preetham.
inline bool sky_model_control(SkyKind& kind) {
  int k = kind == SkyKind::preetham ? 1 : 0;
  const bool changed = ImGui::Combo("sky model", &k, "physical (Hillaire 2020)\0Preetham 1999\0");
  if (changed) kind = k == 1 ? SkyKind::preetham : SkyKind::physical;
  return changed;
}

}  // namespace marea::app
