// The viewer's floating bodies (view_bodies.hpp).
#include "view_bodies.hpp"

#include <imgui.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "marea/scenario.hpp"

namespace marea::app {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

ViewBodies::ViewBodies(const Logger& log, double water_density_kgm3) : log_(log), density_(water_density_kgm3) {
  auto w = BodyWorld::create({.water_density_kgm3 = density_, .floor_y_m = -20.0}, log_);
  if (w) world_ = std::move(*w);
  else last_error_ = w.error().message;
  auto spray = Spray::create({.seed = 7}, log_);
  if (spray) spray_ = std::move(*spray);
}

void ViewBodies::reset_field(const WaveFieldDesc& desc) {
  desc_ = desc;
  radiated_.reset();
  coupling_ = {};
}

void ViewBodies::drop(DropKind kind, double x_m, double z_m) {
  if (!world_) return;
  BodyDesc d;
  switch (kind) {
    case DropKind::box:
      d = {.name = "box " + std::to_string(next_name_), .shape = {.shape = BodyShape::box, .size_m = {1, 1, 1}},
           .density_kgm3 = 500, .position_m = {x_m, 1.5, z_m}, .rotation_deg = {0, 20.0 * next_name_, 0}};
      break;
    case DropKind::ball:
      d = {.name = "ball " + std::to_string(next_name_), .shape = {.shape = BodyShape::sphere, .radius_m = 0.5},
           .density_kgm3 = 250, .position_m = {x_m, 1.5, z_m}};
      break;
    case DropKind::stone:
      d = {.name = "stone " + std::to_string(next_name_),
           .shape = {.shape = BodyShape::sphere, .radius_m = 0.1, .detail = 1},
           .density_kgm3 = 2600, .position_m = {x_m, 1.0, z_m}, .velocity_mps = {0, -6, 0}};
      break;
  }
  ++next_name_;
  if (auto id = world_->add_body(d); !id) last_error_ = id.error().message;
  else changed_ = true;
}

void ViewBodies::start_boat(double x_m, double z_m, double heading_deg) {
  if (!world_ || boat_) return;
  // The hull's bow is -z in its frame: a yaw of -heading turns it to the
  // compass heading (0 = -z, 90 = +x). Free, driven by its controls; it
  // starts at the height it floats level at in still water (bisection on
  // its buoyancy).
  const Quatd q = quaternion_from_euler_deg({0, -heading_deg, 0});
  auto id = world_->add_body({.name = "boat",
                              .shape = {.shape = BodyShape::boat, .length_m = 6},
                              .mass_kg = 900,
                              .position_m = {x_m, 0.0, z_m},
                              .rotation_deg = {0, -heading_deg, 0}});
  if (!id) {
    last_error_ = id.error().message;
    return;
  }
  boat_ = *id;
  changed_ = true;
  const auto mesh = world_->mesh(*id);
  auto s = world_->state(*id);
  if (!mesh || !s) return;
  const WaterSurface still;
  double lo = -6, hi = 6;
  for (int k = 0; k < 50; ++k) {
    const double y = 0.5 * (lo + hi);
    const BodyState probe{.position_m = {0, y, 0}, .orientation = q};
    const double lift = water_forces(**mesh, probe, still, density_, 6.0).buoyancy_N[1];
    (lift > 900.0 * 9.81 ? lo : hi) = y;
  }
  s->position_m[1] = 0.5 * (lo + hi);
  (void)world_->set_state(*id, *s);
}

void ViewBodies::stop_boat() {
  if (!world_ || !boat_) return;
  (void)world_->remove_body(*boat_);
  boat_.reset();
  changed_ = true;
}

void ViewBodies::step(WaveField& field, const Ocean* ocean, double fx, double fz, double dt, double thrust_N,
                      double rudder_deg) {
  stepping_ = false;
  if (!world_ || world_->bodies().empty()) {
    // No bodies: their field is not kept (no work per frame); the next
    // body starts a fresh one, and the waves earlier bodies left in the
    // field are then the world's.
    radiated_.reset();
    coupling_ = {};
    // Droplets of a body already gone fly on and land (on the still level:
    // there is no field to ask once the bodies are gone).
    if (spray_) (void)spray_->advance(dt, WaterSurface{});
    return;
  }
  if (!radiated_) {
    WaveFieldDesc d = desc_;
    d.center_x_m = fx;
    d.center_z_m = fz;
    auto f = WaveField::create(d, log_);
    if (!f) {
      last_error_ = f.error().message;
      return;
    }
    radiated_ = std::move(*f);
  }
  (void)radiated_->follow(fx, fz);
  // The same current as the field (the flow's mean), so the two evolve alike.
  const auto u = field.current_mps();
  (void)radiated_->set_current(u[0], u[1]);
  field_steps_ = field.steps();
  stepping_ = true;
  if (boat_) (void)world_->set_controls(*boat_, {.thrust_N = thrust_N, .rudder_deg = rudder_deg});
  const WaterSurface felt({.ocean = ocean, .waves = &field, .waves_excluded = &*radiated_, .log = log_});
  if (auto ok = world_->advance(dt, felt); !ok) last_error_ = ok.error().message;
  splash(felt, dt);
  if (auto ok = coupling_.update(*world_, field, felt, dt, &*radiated_); !ok) last_error_ = ok.error().message;
  // Sunk or gone: stones on the floor, bodies left outside the window.
  const WaveWindow w = field.window();
  for (BodyId id : world_->bodies()) {
    const auto s = world_->state(id);
    if (!s) continue;
    const Vec3d& p = s->position_m;
    const bool outside = p[0] < w.origin_x_m || p[2] < w.origin_z_m || p[0] > w.origin_x_m + w.size_m ||
                         p[2] > w.origin_z_m + w.size_m;
    if (outside || p[1] < -19.9) {
      (void)world_->remove_body(id);
      changed_ = true;
    }
  }
}

// A body that was dry at the last frame and is wet now, falling faster
// than kSplashSpeed_mps, throws spray from its footprint's rim (as the
// scenario runner's splashes); the droplets in flight fly on.
void ViewBodies::splash(const WaterSurface& felt, double dt) {
  if (!spray_) return;
  std::map<BodyId, double> now;
  for (BodyId id : world_->bodies()) {
    const auto f = world_->forces(id);
    const auto st = world_->state(id);
    if (!f || !st) continue;
    now[id] = f->submerged_volume_m3;
    const auto before = last_submerged_.find(id);
    if (before == last_submerged_.end() || before->second > 0 || !(f->submerged_volume_m3 > 0)) continue;
    if (!(-st->velocity_mps[1] > kSplashSpeed_mps)) continue;
    const double radius = std::max(0.01, std::sqrt(f->footprint_m2 / std::numbers::pi));
    (void)spray_->launch({.x_m = st->position_m[0],
                          .y_m = f->waterline_height_m,
                          .z_m = st->position_m[2],
                          .radius_m = std::min(radius, 1e3),
                          .speed_mps = -st->velocity_mps[1],
                          .mass_kg = world_->mass(id)->mass_kg,
                          .water_density_kgm3 = density_});
  }
  last_submerged_ = std::move(now);
  (void)spray_->advance(dt, felt);
}

std::optional<BodyState> ViewBodies::boat_state() const {
  if (!world_ || !boat_) return std::nullopt;
  const auto s = world_->state(*boat_);
  if (!s) return std::nullopt;
  return *s;
}

void ViewBodies::after_field_step(const WaveField& field) {
  if (!radiated_ || !stepping_) return;
  // As many steps as the field ran this frame.
  for (int64_t k = field_steps_; k < field.steps(); ++k) radiated_->step();
}

std::optional<Camera> ViewBodies::chase_camera(const Camera& current) const {
  if (!chase_ || !boat_ || !world_) return std::nullopt;
  const auto s = world_->state(*boat_);
  if (!s) return std::nullopt;
  const Vec3d fwd = rotate(s->orientation, {0, 0, -1});
  const glm::vec3 p(static_cast<float>(s->position_m[0]), static_cast<float>(s->position_m[1]),
                    static_cast<float>(s->position_m[2]));
  const glm::vec3 f(static_cast<float>(fwd[0]), 0.0f, static_cast<float>(fwd[2]));
  Camera c = Camera::look_at(p - 14.0f * f + glm::vec3(0, 5, 0), p + 6.0f * f);
  c.fov_y_deg = current.fov_y_deg;
  return c;
}

std::string ViewBodies::summary() const {
  std::string out;
  if (!world_) return out;
  char buf[160];
  for (BodyId id : world_->bodies()) {
    const auto n = world_->name(id);
    const auto f = world_->forces(id);
    const auto s = world_->state(id);
    if (!n || !f || !s) continue;
    std::snprintf(buf, sizeof buf, "%s%s: y %.3f m, draft %.3f m, submerged %.3f m^3", out.empty() ? "" : "; ",
                  n->c_str(), s->position_m[1], f->draft_m, f->submerged_volume_m3);
    out += buf;
  }
  return out;
}

void ViewBodies::panel() {
  ImGui::TextUnformatted("Shift+click: a box, Ctrl+click: a ball, Alt+click: a stone");
  ImGui::Checkbox("chase camera (behind the boat)", &chase_);
  if (world_) {
    for (BodyId id : world_->bodies()) {
      const auto n = world_->name(id);
      const auto f = world_->forces(id);
      const auto s = world_->state(id);
      if (!n || !f || !s) continue;
      ImGui::Text("%-8s y %6.2f m  draft %5.2f m  V %6.3f m^3  F (%.0f, %.0f, %.0f) N", n->c_str(), s->position_m[1],
                  f->draft_m, f->submerged_volume_m3, f->force_N[0], f->force_N[1], f->force_N[2]);
    }
    if (boat_)
      if (const auto c = world_->controls(*boat_))
        ImGui::Text("boat: thrust %.0f N (up/down), rudder %.0f deg (left/right)", c->thrust_N, c->rudder_deg);
    if (ImGui::Button("remove all bodies")) {
      for (BodyId id : world_->bodies()) (void)world_->remove_body(id);
      boat_.reset();
      changed_ = true;
    }
  }
  if (!last_error_.empty()) ImGui::TextWrapped("%s", last_error_.c_str());
}

}  // namespace marea::app
