// The viewer's floating bodies (marea/bodies.hpp), riding the viewer's
// dynamic waves (view_waves.hpp) and the FFT sea when there is one, and
// making waves in them (BodyWaveCoupling: rings, the boat's Kelvin wake).
// Shift + left click on the water drops a 1 m box (500 kg/m^3) 1.5 m above
// the point, Ctrl + click a 0.5 m ball (250 kg/m^3), Alt + click throws a
// 10 cm stone (2600 kg/m^3) down onto it at 6 m/s; the boat (B) is a free
// 6 m, 900 kg hull driven by its thrust (up/down arrows) and rudder
// (left/right held: 25 degrees), whose wake comes from the coupling alone;
// a chase camera rides behind it. The panel
// lists the bodies with their draft, submerged volume and forces. Bodies
// that sink 20 m or drift out of the waves' window are removed.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "marea/bodies.hpp"
#include "marea/camera.hpp"
#include "marea/log.hpp"
#include "marea/ocean.hpp"
#include "marea/spray.hpp"
#include "marea/waves.hpp"

namespace marea::app {

enum class DropKind { box, ball, stone };

class ViewBodies {
 public:
  ViewBodies(const Logger& log, double water_density_kgm3);

  // A new wave field (ViewWaves rebuilt it): the bodies' own waves start
  // again in a field of the same desc.
  void reset_field(const WaveFieldDesc& desc);
  void drop(DropKind kind, double x_m, double z_m);
  // The boat: start at (x, z) heading `heading_deg` (compass: 0 = -z, 90 =
  // +x), or remove it.
  void start_boat(double x_m, double z_m, double heading_deg);
  void stop_boat();
  bool has_boat() const { return boat_.has_value(); }
  // Before the field advances over dt: sets the boat's thrust (N) and
  // rudder (degrees), follows (fx, fz) with the bodies' own field, advances
  // the bodies on the waves less their own and adds their volume changes
  // to `field` (and their own field). `ocean` (may be null): the FFT sea at
  // the field's time.
  void step(WaveField& field, const Ocean* ocean, double fx, double fz, double dt, double thrust_N,
            double rudder_deg);
  // The boat's state (position, velocity, heading), if there is one.
  std::optional<BodyState> boat_state() const;
  // After the field advanced: the bodies' own field catches up.
  void after_field_step(const WaveField& field);
  const BodyWorld* world() const { return world_ ? &*world_ : nullptr; }
  // The splashes' spray (a body entering the water from the air faster
  // than kSplashSpeed_mps, as in scenarios), flown with the bodies.
  const Spray* spray() const { return spray_ ? &*spray_ : nullptr; }
  // The bodies' own waves (null while there are none): not breakers.
  const WaveField* radiated() const { return radiated_ ? &*radiated_ : nullptr; }
  bool changed() const { return changed_; }  // bodies were added or removed since the last call
  void clear_changed() { changed_ = false; }
  // Behind and above the boat, looking where it goes (the panel's checkbox).
  std::optional<Camera> chase_camera(const Camera& current) const;
  void panel();
  // "box 1: y 0.01 m, draft 0.50 m; ..." for every body, empty without.
  std::string summary() const;

 private:
  void splash(const WaterSurface& felt, double dt);
  Logger log_;
  double density_;
  std::optional<BodyWorld> world_;
  WaveFieldDesc desc_ = {};             // the field's (ViewWaves'), for the bodies' own
  std::optional<WaveField> radiated_;   // the bodies' own waves; only while there are bodies
  int64_t field_steps_ = 0;             // the field's steps when step() ran
  bool stepping_ = false;               // step() ran this frame: after_field_step follows it
  BodyWaveCoupling coupling_;
  std::optional<BodyId> boat_;
  bool chase_ = false;
  bool changed_ = false;
  int next_name_ = 1;
  std::string last_error_;
  std::optional<Spray> spray_;
  std::map<BodyId, double> last_submerged_;  // m^3, after the last step (splash detection)
};

}  // namespace marea::app
