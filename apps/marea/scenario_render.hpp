// What `marea render --scenario` draws beside the waves: the rectangle of
// the scenario's gusts (marea/gusts.hpp) -- four wave windows wide around
// the window's centre, so the patches reach beyond the dynamic waves.
#pragma once


#include "marea/gusts.hpp"
#include "marea/waves.hpp"

namespace marea::app {

inline GustGrid scenario_gust_grid(const WaveWindow& w) {
  const double side = 4.0 * w.size_m, cx = w.origin_x_m + w.size_m / 2, cz = w.origin_z_m + w.size_m / 2;
  return {.origin_m = {cx - side / 2, cz - side / 2}, .size_m = {side, side}, .resolution = 128};
}

}  // namespace marea::app
