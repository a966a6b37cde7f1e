// float_box -- the GL-free core on its own: a 2 x 1 x 2 m box of density
// 500 kg/m^3 floating on a Beaufort-4 sea, moved by Archimedes' force
// integrated over its hull from Ocean::query_height, the same surface the
// renderer draws. No GL, no window: links marea::sim only.
//
// The hull's bottom is split into 8 x 8 columns; each column's submerged
// depth d = clamp(eta - y_bottom, 0, H) carries rho g A_col d of buoyancy at
// its centre, which gives heave, pitch and roll (small angles). A linear
// damping stands in for the wave radiation a real hull would lose energy
// to (marea's floating bodies do that properly).
//
// Exit status 0 when the box floats as Archimedes says it must: its mean
// draft over the last 60 s is H rho_box / rho_water = 0.488 m within 10%
// (the sea heaves it, so the instantaneous draft varies), its heave follows
// the sea (correlation with the surface height under it > 0.5), and it
// neither sinks nor flies off.
#include <marea/ocean.hpp>
#include <marea/ocean_presets.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

constexpr double kG = 9.81, kRhoWater = 1025.0;  // sea water, kg/m^3
constexpr double kL = 2.0, kH = 1.0, kW = 2.0;   // box x, y, z (m)
constexpr double kRhoBox = 500.0;
constexpr int kColumns = 8;

struct Box {
  double y = 0.3;              // centre height (m)
  double vy = 0;               // heave velocity (m/s)
  double pitch = 0, roll = 0;  // rad, about z and x
  double wp = 0, wr = 0;       // angular velocities (rad/s)
};

}  // namespace

int main() {
  const marea::SeaPreset& sea = marea::sea_preset(marea::SeaPresetId::beaufort4);
  auto ocean = marea::Ocean::create(sea.ocean_desc(128, 4, 3));
  if (!ocean) {
    std::fprintf(stderr, "float_box: %s\n", ocean.error().message.c_str());
    return 1;
  }
  const double mass = kRhoBox * kL * kH * kW;
  const double ix = mass * (kH * kH + kW * kW) / 12.0, iz = mass * (kL * kL + kH * kH) / 12.0;
  const double col_area = (kL / kColumns) * (kW / kColumns);
  const double x0 = 5.0, z0 = -3.0;  // where the box floats (m)
  Box b;
  const double dt = 1.0 / 30.0;
  std::vector<double> drafts, heaves, etas;
  for (int step = 0; step < 120 * 30; ++step) {  // 120 s
    const double t = step * dt;
    ocean->update(t);
    // Buoyancy of each column of the hull, at its corner-tilted bottom.
    double force = 0, torque_pitch = 0, torque_roll = 0;
    for (int i = 0; i < kColumns; ++i) {
      for (int k = 0; k < kColumns; ++k) {
        const double lx = (i + 0.5) * kL / kColumns - kL / 2, lz = (k + 0.5) * kW / kColumns - kW / 2;
        const double bottom = b.y - kH / 2 + lx * std::sin(b.pitch) - lz * std::sin(b.roll);
        const double eta = ocean->query_height(x0 + lx, z0 + lz);
        const double depth = std::clamp(eta - bottom, 0.0, kH);
        const double f = kRhoWater * kG * col_area * depth;
        force += f;
        torque_pitch += f * lx;
        torque_roll -= f * lz;
      }
    }
    // Semi-implicit Euler with linear damping (a stand-in for radiation).
    const double damping = 0.8;  // 1/s
    b.vy += dt * ((force - mass * kG) / mass - damping * b.vy);
    b.y += dt * b.vy;
    b.wp += dt * (torque_pitch / iz - damping * b.wp);
    b.wr += dt * (torque_roll / ix - damping * b.wr);
    b.pitch += dt * b.wp;
    b.roll += dt * b.wr;
    if (t >= 60.0) {
      const double eta = ocean->query_height(x0, z0);
      drafts.push_back(eta - (b.y - kH / 2));
      heaves.push_back(b.y);
      etas.push_back(eta);
    }
    if (!std::isfinite(b.y) || std::abs(b.y) > 20) {
      std::fprintf(stderr, "float_box: the box left the sea (y = %g m at t = %g s)\n", b.y, t);
      return 1;
    }
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  const double draft = mean(drafts), mh = mean(heaves), me = mean(etas);
  double shh = 0, see = 0, she = 0;
  for (size_t i = 0; i < heaves.size(); ++i) {
    shh += (heaves[i] - mh) * (heaves[i] - mh);
    see += (etas[i] - me) * (etas[i] - me);
    she += (heaves[i] - mh) * (etas[i] - me);
  }
  const double corr = she / std::sqrt(shh * see);
  const double expected = kH * kRhoBox / kRhoWater;
  std::printf("float_box: %s sea, mean draft %.3f m (Archimedes: %.3f m), heave std %.3f m, sea std %.3f m, "
              "heave-sea correlation %.2f\n",
              sea.name, draft, expected, std::sqrt(shh / heaves.size()), std::sqrt(see / etas.size()), corr);
  const bool ok = std::abs(draft - expected) < 0.1 * expected && corr > 0.5;
  if (!ok) std::fprintf(stderr, "float_box: the box does not float as it should\n");
  return ok ? 0 : 1;
}
