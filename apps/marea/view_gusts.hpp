// The viewer's wind gusts (marea/gusts.hpp on screen through
// marea/gl/gust_layer.hpp), shared by the lake and the ocean views: a gust
// field for the scene's wind, its texture over a square that follows the
// camera (whole texels), refreshed each frame at the viewer's simulation
// time; the panel has gusts on/off, strength, patch size, coverage and the
// seed.
#pragma once

#include <optional>
#include <string>

#include "marea/camera.hpp"
#include "marea/gl/gust_layer.hpp"
#include "marea/gusts.hpp"
#include "marea/log.hpp"

namespace marea::app {

class ViewGusts {
 public:
  // extent_m: side of the square the texture covers around the camera,
  // with `resolution` texels per side.
  ViewGusts(const Logger& log, double extent_m, int resolution, bool enabled);

  // The wind the gusts ride on: U10 (m/s) and the compass azimuth it blows
  // toward; a change rebuilds the field (same seed: the same patches).
  void set_wind(double speed_mps, double direction_deg);
  // Refills the texture around the camera at time_s. GL thread.
  void update(const Camera& camera, double time_s);
  // What the renderers take: none while off.
  gl::SurfaceGusts gusts() const;
  // `show_wind`: the lake has no wind of its own, so its panel sets U here.
  void panel(bool show_wind);

 private:
  void rebuild();

  Logger log_;
  double extent_m_;
  int resolution_;
  bool enabled_;
  float strength_ = 0.3f, size_m_ = 40.0f, coverage_ = 0.3f;
  int seed_ = 1;
  double wind_mps_ = 5.0, wind_deg_ = 0.0;
  bool dirty_ = true;
  std::optional<GustField> field_;
  gl::GustLayer layer_;
  std::string last_error_;
};

}  // namespace marea::app
