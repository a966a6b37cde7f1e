// The viewer's dynamic waves (marea/waves.hpp on screen through
// marea/gl/wave_layer.hpp), shared by the lake and the ocean views: a
// WaveField window that follows the camera (or the boat) in whole texels,
// advanced with the viewer's simulation time; a left click on the water
// throws a stone where the click's ray meets y = 0 (with Shift, Ctrl or
// Alt: a box, a ball or a real stone, floating bodies: view_bodies.hpp);
// B starts or stops a 6 m boat hull driven by thrust and rudder (arrows), whose
// wake comes from the bodies' coupling with the waves; a SurfaceFlow (128^2 over the same window, following it)
// carries the foam the stones, the boat and the waves' breaking crests
// (marea/wave_foam.hpp) make, and the boat drags the water; its foam is
// uploaded with the waves. The panel has the window's size, resolution and
// damping and shows the field's and the flow's cost per step.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "marea/camera.hpp"
#include "marea/gl/surface_inputs.hpp"
#include "marea/gl/wave_layer.hpp"
#include "marea/log.hpp"
#include "marea/surface_flow.hpp"
#include "marea/view.hpp"
#include "marea/waves.hpp"
#include "view_bodies.hpp"

namespace marea::app {

// What the viewer's window saw this frame for the scene (cmd_view.cpp
// fills it; input ImGui wants is left out).
struct ViewInput {
  bool clicked = false;             // left button pressed this frame
  double click_x = 0, click_y = 0;  // framebuffer pixels, from the top-left corner
  bool shift = false, ctrl = false, alt = false;  // modifiers held at the click
  bool toggle_boat = false;         // B pressed this frame
  bool drop_bodies = false;         // --bodies: a box, a ball and a stone ahead of the camera
  bool turn_left = false, turn_right = false, faster = false, slower = false;  // arrow keys held
};

class ViewWaves {
 public:
  // depth: the world's water depth (the lake's basin), or empty for open
  // water of depth_m everywhere. foam_decay_s: the flow's whitecap decay
  // (Monahan 1971: 3.85 s in salt water, 2.54 s in fresh).
  ViewWaves(const Logger& log, double depth_m, WaterDepthFunction depth = {}, std::vector<double> bands = {},
            double foam_decay_s = 3.85, double water_density_kgm3 = 1000.0);

  // Stones and the boat from this frame's input; `view` is the FrameView
  // the scene renders with, for the click's ray.
  void input(const ViewInput& in, const FrameView& view, int width, int height);
  // Follows, advances to time_s (the viewer's simulation time: pause and
  // time scale apply), floats the bodies on the waves and `ocean` (the FFT
  // sea at time_s, or null) and uploads. GL thread.
  void update(const Camera& camera, double time_s, const Ocean* ocean = nullptr);
  // The floating bodies (to draw), and the chase camera when it is on.
  const BodyWorld* bodies() const { return bodies_.world(); }
  const Spray* spray() const { return bodies_.spray(); }  // the splashes' droplets in flight
  std::optional<Camera> chase_camera(const Camera& current) const { return bodies_.chase_camera(current); }
  std::string bodies_summary() const { return bodies_.summary(); }
  // The layer to draw, if the waves are on and uploaded.
  std::optional<gl::SurfaceLayer> layer() const;
  void panel();

 private:
  void rebuild();

  Logger log_;
  double depth_m_;
  WaterDepthFunction depth_at_;
  std::vector<double> bands_;
  bool enabled_ = true;
  float size_m_ = 64.0f;
  int resolution_ = 256;
  float damping_per_s_ = 0.0f;
  float stone_radius_m_ = 0.4f, stone_depth_m_ = 0.15f;
  bool follow_boat_ = true;
  bool dirty_ = false;
  std::optional<WaveField> field_;
  // The surface flow over the field's window (rebuilt with it) and its foam
  // on the field's texels, uploaded with the waves.
  double foam_decay_s_;
  bool flow_enabled_ = true;
  std::optional<SurfaceFlow> flow_;
  std::vector<float> foam_, wave_foam_rate_;
  gl::WaveLayer layer_;
  double last_time_s_ = -1;
  // The boat: a hull (bodies_) at (x, z), heading in compass degrees
  // (0 = north = -z, 90 = east = +x), speed in m/s; the flow feels it as a
  // body of boat_radius_m_.
  bool boat_ = false;
  double boat_x_ = 0, boat_z_ = 0, boat_heading_deg_ = 90, boat_speed_mps_ = 0.0;
  double boat_thrust_N_ = 1000.0;  // up/down arrows: +-500 N/s, 0..3000 N
  float boat_radius_m_ = 1.0f;
  ViewBodies bodies_;
  int turn_ = 0, throttle_ = 0;   // -1, 0, 1 from the arrow keys
  bool pending_toggle_ = false;   // the panel's button, applied at the next input()
  std::optional<Camera> camera_;
  // Cost: wall time of advance() per internal step and of the upload, smoothed.
  double step_ms_ = 0, upload_ms_ = 0, frame_ms_ = 0;
  int64_t steps_last_frame_ = 0;
  // The flow's: advance() per flow step, and the foam's resampling both ways.
  double flow_step_ms_ = 0, flow_resample_ms_ = 0;
  int64_t flow_steps_last_frame_ = 0;
  std::string last_error_;
};

}  // namespace marea::app
