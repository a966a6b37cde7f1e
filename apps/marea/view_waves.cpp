// The viewer's dynamic waves (view_waves.hpp).
#include "view_waves.hpp"

#include <imgui.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <utility>

#include "marea/wave_foam.hpp"

namespace marea::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Exponential smoothing of a displayed cost (about 20 frames).
void smooth(double& shown, double v) { shown = shown == 0 ? v : 0.95 * shown + 0.05 * v; }

// Where the ray through framebuffer pixel (px, py) (from the top-left)
// meets the still-water plane y = 0, if it does in front of the eye. The
// eye-space direction comes from the projection's focal terms (a symmetric
// perspective), so any depth convention works.
std::optional<glm::dvec2> water_under_pixel(const FrameView& v, double px, double py, int w, int h) {
  const double nx = 2.0 * (px + 0.5) / w - 1.0, ny = 1.0 - 2.0 * (py + 0.5) / h;
  const glm::dvec3 eye_dir(nx / static_cast<double>(v.projection[0][0]), ny / static_cast<double>(v.projection[1][1]), -1.0);
  const glm::dmat3 to_world = glm::inverse(glm::dmat3(glm::dmat4(v.view)));
  const glm::dvec3 d = to_world * eye_dir;
  const glm::dvec3 o(v.eye);
  if (!(d.y < -1e-9)) return std::nullopt;  // looking up or along the plane
  const double t = -o.y / d.y;
  if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
  return glm::dvec2(o.x + t * d.x, o.z + t * d.z);
}

}  // namespace

ViewWaves::ViewWaves(const Logger& log, double depth_m, WaterDepthFunction depth, std::vector<double> bands,
                     double foam_decay_s, double water_density_kgm3)
    : log_(log),
      depth_m_(std::clamp(depth_m, 0.01, 11000.0)),
      depth_at_(std::move(depth)),
      bands_(std::move(bands)),
      foam_decay_s_(foam_decay_s),
      bodies_(log, water_density_kgm3) {
  rebuild();
}

void ViewWaves::rebuild() {
  dirty_ = false;
  boat_ = false;
  bodies_.stop_boat();
  const double cx = camera_ ? static_cast<double>(camera_->position.x) : 0.0;
  const double cz = camera_ ? static_cast<double>(camera_->position.z) : 0.0;
  auto f = WaveField::create({.size_m = size_m_,
                              .resolution = resolution_,
                              .center_x_m = cx,
                              .center_z_m = cz,
                              .depth_m = depth_m_,
                              .depth_at_m = depth_at_,
                              .depth_bands_m = bands_,
                              .extra_damping_per_s = damping_per_s_,
                              .threads = 0},
                             log_);
  if (!f) {
    last_error_ = f.error().message;
    field_.reset();
    return;
  }
  last_error_.clear();
  field_ = std::move(*f);
  bodies_.reset_field(field_->desc());
  steps_last_frame_ = 0;
  // The flow over the same window (128^2: its wakes are metres wide, the
  // waves' texels centimetres); the boat reaches it as a body each frame.
  const WaveWindow w = field_->window();
  auto flow = SurfaceFlow::create({.size_m = w.size_m,
                                   .resolution = 128,
                                   .center_x_m = w.origin_x_m + 0.5 * w.size_m,
                                   .center_z_m = w.origin_z_m + 0.5 * w.size_m,
                                   .foam_decay_s = foam_decay_s_,
                                   .threads = 0},
                                  log_);
  flow_.reset();
  if (flow) flow_ = std::move(*flow);
  else last_error_ = flow.error().message;
  foam_.assign(static_cast<size_t>(w.resolution) * static_cast<size_t>(w.resolution), 0.0f);
  wave_foam_rate_.assign(128 * 128, 0.0f);
  flow_steps_last_frame_ = 0;
}

void ViewWaves::input(const ViewInput& in, const FrameView& view, int width, int height) {
  if (!enabled_ || !field_ || width <= 0 || height <= 0) return;
  if (in.clicked) {
    // A stone where the click's ray meets the water, if inside the window;
    // with a modifier, a floating body there.
    if (const auto p = water_under_pixel(view, in.click_x, in.click_y, width, height)) {
      if (in.shift || in.ctrl || in.alt) {
        bodies_.drop(in.shift ? DropKind::box : in.ctrl ? DropKind::ball : DropKind::stone, p->x, p->y);
      } else {
        const auto r = field_->add_impulse({.x_m = p->x, .z_m = p->y, .radius_m = stone_radius_m_,
                                            .strength_m = stone_depth_m_});
        if (!r) last_error_ = r.error().message;
        // Its splash: foam over the stone's radius (as a scenario's impulse).
        else if (flow_)
          if (const auto fr = flow_->add_foam({.x_m = p->x, .z_m = p->y, .radius_m = stone_radius_m_}); !fr)
            last_error_ = fr.error().message;
      }
    }
  }
  if (in.drop_bodies && camera_) {
    // A box, a ball and a stone 10, 12 and 8 m ahead of the camera.
    const glm::vec3 f = camera_->forward();
    const double fx = static_cast<double>(f.x), fz = static_cast<double>(f.z), len = std::hypot(fx, fz);
    const double ux = len > 1e-6 ? fx / len : 0.0, uz = len > 1e-6 ? fz / len : -1.0;
    const double cx = static_cast<double>(camera_->position.x), cz = static_cast<double>(camera_->position.z);
    bodies_.drop(DropKind::box, cx + 10 * ux, cz + 10 * uz);
    bodies_.drop(DropKind::ball, cx + 12 * ux - 2 * uz, cz + 12 * uz + 2 * ux);
    bodies_.drop(DropKind::stone, cx + 8 * ux + 2 * uz, cz + 8 * uz - 2 * ux);
  }
  if (in.toggle_boat || std::exchange(pending_toggle_, false)) {
    if (boat_) {
      bodies_.stop_boat();
      boat_ = false;
    } else if (camera_) {
      // Launch it 12 m ahead of the camera on the water, heading where the camera looks.
      const glm::vec3 f = camera_->forward();
      const double fx = static_cast<double>(f.x), fz = static_cast<double>(f.z), len = std::hypot(fx, fz);
      const double ux = len > 1e-6 ? fx / len : 0.0, uz = len > 1e-6 ? fz / len : -1.0;
      boat_x_ = static_cast<double>(camera_->position.x) + 12.0 * ux;
      boat_z_ = static_cast<double>(camera_->position.z) + 12.0 * uz;
      boat_heading_deg_ = std::atan2(ux, -uz) * 180.0 / kPi;
      bodies_.start_boat(boat_x_, boat_z_, boat_heading_deg_);
      boat_ = bodies_.has_boat();
    }
  }
  if (boat_) {
    // Steering is applied in update() over the frame's time.
    turn_ = (in.turn_right ? 1 : 0) - (in.turn_left ? 1 : 0);
    throttle_ = (in.faster ? 1 : 0) - (in.slower ? 1 : 0);
  }
}

void ViewWaves::update(const Camera& camera, double time_s, const Ocean* ocean) {
  camera_ = camera;
  if (dirty_) rebuild();
  if (!enabled_ || !field_) return;
  // The frame's simulation time (0 while paused), at most 0.25 s so a
  // stalled frame slows the waves instead of dropping steps.
  const double dt = last_time_s_ < 0 ? 0.0 : std::clamp(time_s - last_time_s_, 0.0, 0.25);
  last_time_s_ = time_s;
  const auto t0 = Clock::now();
  std::optional<FlowBody> boat_body;
  if (boat_) {
    // Thrust: 500 N/s on the arrows, 0..3000 N; rudder 25 deg while held.
    boat_thrust_N_ = std::clamp(boat_thrust_N_ + 500.0 * throttle_ * dt, 0.0, 3000.0);
    if (const auto st = bodies_.boat_state()) {
      const double vx = st->velocity_mps[0], vz = st->velocity_mps[2];
      boat_x_ = st->position_m[0];
      boat_z_ = st->position_m[2];
      const Vec3d fwd = rotate(st->orientation, {0, 0, -1});
      boat_heading_deg_ = std::atan2(fwd[0], -fwd[2]) * 180.0 / kPi;
      boat_speed_mps_ = std::hypot(vx, vz);
      // The flow's boat: the hull, at mid-frame, as a body.
      boat_body = FlowBody{.x_m = boat_x_ + 0.5 * vx * dt, .z_m = boat_z_ + 0.5 * vz * dt,
                           .radius_m = static_cast<double>(boat_radius_m_), .velocity_x_mps = vx, .velocity_z_mps = vz};
    }
  }
  // Follow the boat, or the point a quarter window ahead of the camera
  // (more of the window is then in view).
  double fx = static_cast<double>(camera.position.x), fz = static_cast<double>(camera.position.z);
  if (boat_ && follow_boat_) {
    fx = boat_x_;
    fz = boat_z_;
  } else {
    const glm::vec3 f = camera.forward();
    const double len = std::hypot(static_cast<double>(f.x), static_cast<double>(f.z));
    if (len > 1e-6) {
      fx += 0.25 * static_cast<double>(size_m_) * static_cast<double>(f.x) / len;
      fz += 0.25 * static_cast<double>(size_m_) * static_cast<double>(f.z) / len;
    }
  }
  (void)field_->follow(fx, fz);
  // The bodies float on the waves of the frame's start and add their
  // displaced water to this frame's steps.
  bodies_.step(*field_, ocean, fx, fz, dt, boat_ ? boat_thrust_N_ : 0.0, 25.0 * turn_);
  const int64_t steps0 = field_->steps();
  const auto t_adv = Clock::now();
  (void)field_->advance(dt);
  bodies_.after_field_step(*field_);
  const double adv_ms = ms_since(t_adv);
  steps_last_frame_ = field_->steps() - steps0;
  if (steps_last_frame_ > 0) smooth(step_ms_, adv_ms / static_cast<double>(steps_last_frame_));
  // The flow follows the same point, is dragged by the boat and gets the waves' breaking crests as foam
  // (marea/wave_foam.hpp) for this frame; its mean carries the waves.
  const bool flow_on = flow_enabled_ && flow_.has_value();
  if (flow_on) {
    (void)flow_->follow(fx, fz);
    if (boat_body) (void)flow_->set_bodies(std::span<const FlowBody>(&*boat_body, 1));
    else (void)flow_->set_bodies({});
    const auto t_rate = Clock::now();
    double resample_ms = 0;
    // The bodies' own radiated waves are no breakers (docs/bodies.md, "The foam halo").
    const WaveField* own = bodies_.radiated();
    const WaveWindow fw = field_->window();
    if (own && !(own->window().origin_x_m == fw.origin_x_m && own->window().origin_z_m == fw.origin_z_m &&
                 own->window().resolution == fw.resolution && own->window().texel_m == fw.texel_m))
      own = nullptr;
    if (wave_foam_rate_on(*field_, flow_->window(), {}, wave_foam_rate_, log_, own)) {
      resample_ms += ms_since(t_rate);
      (void)flow_->add_foam_rate(wave_foam_rate_);
    }
    const int64_t fsteps0 = flow_->steps();
    const auto t_flow = Clock::now();
    (void)flow_->advance(dt);
    const double flow_ms = ms_since(t_flow);
    flow_steps_last_frame_ = flow_->steps() - fsteps0;
    if (flow_steps_last_frame_ > 0) smooth(flow_step_ms_, flow_ms / static_cast<double>(flow_steps_last_frame_));
    const auto mean = flow_->mean_velocity_mps();
    (void)field_->set_current(mean[0], mean[1]);
    const auto t_back = Clock::now();
    (void)flow_->resample_foam(field_->window(), foam_);
    smooth(flow_resample_ms_, resample_ms + ms_since(t_back));
  } else {
    flow_steps_last_frame_ = 0;
    (void)field_->set_current(0, 0);
  }
  const auto t_up = Clock::now();
  if (flow_on) layer_.upload(*field_, foam_);
  else layer_.upload(*field_);
  smooth(upload_ms_, ms_since(t_up));
  smooth(frame_ms_, ms_since(t0));
}

std::optional<gl::SurfaceLayer> ViewWaves::layer() const {
  if (!enabled_ || !field_ || !layer_.uploaded()) return std::nullopt;
  return layer_.layer();
}

void ViewWaves::panel() {
  ImGui::Checkbox("dynamic waves", &enabled_);
  if (!field_) {
    ImGui::TextWrapped("no wave field: %s", last_error_.c_str());
  } else {
    const WaveWindow w = field_->window();
    ImGui::Text("window %.0f m, %d^2 (texel %.1f cm), origin (%.1f, %.1f) m", w.size_m, w.resolution,
                100.0 * w.texel_m, w.origin_x_m, w.origin_z_m);
    ImGui::Text("cost: %.2f ms per step (%lld steps this frame, dt %.1f ms),", step_ms_,
                static_cast<long long>(steps_last_frame_), 1000.0 * field_->desc().time_step_s);
    ImGui::Text("      upload %.2f ms, whole frame %.2f ms", upload_ms_, frame_ms_);
    if (flow_ && flow_enabled_) {
      ImGui::Text("flow %d^2: %.2f ms per step (%lld steps, dt %.1f ms),", flow_->window().resolution,
                  flow_step_ms_, static_cast<long long>(flow_steps_last_frame_), 1000.0 * flow_->desc().time_step_s);
      ImGui::Text("      foam resampling %.2f ms; foam %.2f m^2", flow_resample_ms_, flow_->foam_area_m2());
    }
  }
  ImGui::Checkbox("surface flow (foam, the boat's drag)", &flow_enabled_);
  ImGui::SliderFloat("window size (m)", &size_m_, 8.0f, 256.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
  dirty_ |= ImGui::IsItemDeactivatedAfterEdit();
  int res_index = std::clamp(static_cast<int>(std::log2(resolution_)) - 6, 0, 3);
  const char* resolutions[] = {"64", "128", "256", "512"};
  if (ImGui::Combo("wave resolution", &res_index, resolutions, 4)) {
    resolution_ = 64 << res_index;
    dirty_ = true;
  }
  ImGui::SliderFloat("extra damping (1/s)", &damping_per_s_, 0.0f, 2.0f, "%.2f");
  dirty_ |= ImGui::IsItemDeactivatedAfterEdit();
  ImGui::TextUnformatted("left click on the water: a stone");
  ImGui::SliderFloat("stone radius (m)", &stone_radius_m_, 0.1f, 2.0f);
  ImGui::SliderFloat("stone depth (m)", &stone_depth_m_, 0.01f, 0.5f);
  if (ImGui::Button(boat_ ? "stop the boat (B)" : "start a boat (B)")) {
    pending_toggle_ = true;
  }
  ImGui::SameLine();
  ImGui::Checkbox("window follows the boat", &follow_boat_);
  if (boat_) {
    ImGui::Text("boat at (%.1f, %.1f) m, heading %.0f deg, %.1f m/s (arrows: thrust, rudder)", boat_x_, boat_z_,
                std::fmod(std::fmod(boat_heading_deg_, 360.0) + 360.0, 360.0), boat_speed_mps_);
  }
  if (ImGui::CollapsingHeader("Floating bodies", ImGuiTreeNodeFlags_DefaultOpen)) bodies_.panel();
  if (!last_error_.empty()) ImGui::TextWrapped("%s", last_error_.c_str());
}

}  // namespace marea::app
