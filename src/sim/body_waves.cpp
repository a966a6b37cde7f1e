// body_waves.cpp -- bodies make waves: the change of each hull's displaced
// volume enters the wave field as volume sources (marea/bodies.hpp,
// BodyWaveCoupling).
#include <algorithm>
#include <array>
#include <string>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "hull_clip.hpp"
#include "wave_height_at.hpp"
#include "marea/bodies.hpp"
#include "marea/ocean.hpp"
#include "marea/worker_pool.hpp"

namespace marea {
namespace {

using detail::add;
using detail::cross;
using detail::scale;
using detail::sub;
using detail::Wet;

// One submerged triangle part's column: its projected volume and where.
struct Column {
  double x_m, z_m, volume_m3;
};

struct Columns {
  std::vector<Column> parts;
  double waterplane_m2 = 0;  // downward-facing submerged area projected on the horizontal
};

// The columns of the submerged triangle parts, each part split into m^2
// sub-triangles (barycentric grid) no wider than half a cell, so a coarse
// mesh (a box's bottom is two triangles) spreads over every cell it covers.
Columns hull_columns(const TriangleMesh& mesh, const BodyState& state, const WaterSurface& water, double cell_m) {
  Columns c;
  const detail::WetHull hull = detail::wet_hull(mesh, state, water);
  const auto lerp = [](const Wet& a, const Wet& b, const Wet& t, double u, double v) {
    const double w = 1.0 - u - v;
    return Wet{add(add(scale(a.p, w), scale(b.p, u)), scale(t.p, v)), w * a.d + u * b.d + v * t.d};
  };
  detail::for_each_submerged(mesh, hull, [&](const Wet& a, const Wet& b, const Wet& t) {
    const Vec3d area_vec = scale(cross(sub(b.p, a.p), sub(t.p, a.p)), 0.5);  // A n, outward
    const double down = -area_vec[1];  // > 0 facing down
    if (std::abs(down) < 1e-12) return;
    if (down > 0) c.waterplane_m2 += down;
    const auto h = [](const Vec3d& p, const Vec3d& q) { return std::hypot(p[0] - q[0], p[2] - q[2]); };
    const double span = std::max({h(a.p, b.p), h(b.p, t.p), h(t.p, a.p)});
    const int m = std::clamp(static_cast<int>(std::ceil(span / (0.5 * cell_m))), 1, 64);
    const double inv = 1.0 / m, sub_down = down / (static_cast<double>(m) * m);
    // Sub-triangles of the grid: (i, j) upright and, where it fits, inverted.
    const auto part = [&](const Wet& p, const Wet& q, const Wet& r) {
      const Vec3d centroid = scale(add(add(p.p, q.p), r.p), 1.0 / 3.0);
      c.parts.push_back({centroid[0], centroid[2], sub_down * (p.d + q.d + r.d) / 3.0});
    };
    for (int i = 0; i < m; ++i)
      for (int j = 0; i + j < m; ++j) {
        const double u = i * inv, v = j * inv;
        part(lerp(a, b, t, u, v), lerp(a, b, t, u + inv, v), lerp(a, b, t, u, v + inv));
        if (i + j + 1 < m) part(lerp(a, b, t, u + inv, v), lerp(a, b, t, u + inv, v + inv), lerp(a, b, t, u, v + inv));
      }
  });
  return c;
}

// The submerged volume by world cell of side cell_m: cell (i, j), centre
// ((i + 0.5) c, (j + 0.5) c) -> m^3, ordered (the same sources in the same
// order every run). Each part is shared among the four cells around it,
// bilinearly (cloud in cell), so a cell's volume changes smoothly as the
// hull moves: a part that crossed a cell's edge at once would pulse
// +-its volume in one frame, noise of the cells' scale that steepened into
// foam.
using CellVolumes = std::map<std::pair<int64_t, int64_t>, double>;

CellVolumes bin_columns(const Columns& c, double cell_m) {
  CellVolumes cells;
  for (const Column& p : c.parts) {
    const double u = p.x_m / cell_m - 0.5, v = p.z_m / cell_m - 0.5;
    const double fu = std::floor(u), fv = std::floor(v);
    const double tu = u - fu, tv = v - fv;
    const auto i = static_cast<int64_t>(fu), j = static_cast<int64_t>(fv);
    cells[{i, j}] += p.volume_m3 * (1 - tu) * (1 - tv);
    cells[{i + 1, j}] += p.volume_m3 * tu * (1 - tv);
    cells[{i, j + 1}] += p.volume_m3 * (1 - tu) * tv;
    cells[{i + 1, j + 1}] += p.volume_m3 * tu * tv;
  }
  return cells;
}

}  // namespace

namespace {
// The height of `field` averaged over a source's Gaussian exp(-r^2/R^2)
// (7 x 7 samples over +-2 R).
double gaussian_mean_height(const WaveField& field, const WavePointSource& q) {
  // The weights on the 7 x 7 samples depend only on (i, j) in units of R:
  // computed once (they were 49 exp() per source per step, most of a tick).
  static const std::array<double, 49> kWeight = [] {
    std::array<double, 49> w{};
    for (int j = -3; j <= 3; ++j)
      for (int i = -3; i <= 3; ++i)
        w[static_cast<size_t>((j + 3) * 7 + i + 3)] = std::exp(-(4.0 / 9.0) * static_cast<double>(i * i + j * j));
    return w;
  }();
  double sum = 0, weight = 0;
  const WaveWindow w = field.window();
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) {
      const double dx = i * (2.0 / 3.0) * q.radius_m, dz = j * (2.0 / 3.0) * q.radius_m;
      const double g = kWeight[static_cast<size_t>((j + 3) * 7 + i + 3)];
      double h = 0;  // the height alone, as sample()'s (wave_height_at.hpp)
      if (!detail::wave_height_at(field, w, q.x_m + dx, q.z_m + dz, h)) continue;
      sum += g * h;
      weight += g;
    }
  return weight > 0 ? sum / weight : 0.0;
}
}  // namespace

Result<void> BodyWaveCoupling::update(BodyWorld& world, WaveField& field, const WaterSurface& water, double dt_s,
                                      WaveField* radiated) {
  if (!std::isfinite(dt_s) || dt_s < 0)
    return Error{"body.bad_time", "BodyWaveCoupling::update: dt_s = " + std::to_string(dt_s) + ": must be finite and >= 0"};
  const WaveWindow w = field.window();
  const auto inside = [&](double x, double z) {
    return x >= w.origin_x_m && z >= w.origin_z_m && x < w.origin_x_m + w.size_m && z < w.origin_z_m + w.size_m;
  };
  // Each body's record and sources depend only on it, the water and the
  // last update: computed across the world's pool (BodyWorld::pool; on one
  // thread where an Ocean with its own pool answers the queries), then
  // merged in the bodies' order, so the field receives the same sources in
  // the same order on any number of threads.
  struct Work {
    bool ok = false;
    Record r = {};
    std::vector<WavePointSource> sources = {};
    bool damping = false;
    double damping_kgps = 0;
  };
  const std::vector<BodyId> ids = world.bodies();
  std::vector<Work> work(ids.size());
  const BodyWorld& cworld = world;
  const auto one = [&](size_t index) {
    const BodyId id = ids[index];
    Work& out = work[index];
    const Result<BodyState> s = cworld.state(id);
    const Result<const TriangleMesh*> mesh = cworld.mesh(id);
    const Result<MassProperties> mp = cworld.mass(id);
    if (!s || !mesh || !mp) return;
    std::vector<WavePointSource>& sources = out.sources;
    // Cells of at least three texels (a Gaussian of R = 0.7 cell is then
    // two texels wide: its spectrum at the Nyquist is 2e-5 of its peak, no
    // aliasing), about a quarter of the hull's size, at most what a
    // source's radius may be (S/4).
    const double cell = std::min(std::max(3.0 * w.texel_m, std::cbrt(mp->volume_m3) / 4.0), w.size_m / 4.0 / 0.7);
    const Columns c = hull_columns(**mesh, *s, water, cell);
    Record r{id, cell, bin_columns(c, cell), 0.0, c.waterplane_m2, {0, 0}};
    double wx = 0, wz = 0, wsum = 0;
    for (const Column& p : c.parts) {
      r.volume_m3 += p.volume_m3;
      const double a = std::abs(p.volume_m3);
      wx += a * p.x_m;
      wz += a * p.z_m;
      wsum += a;
    }
    if (wsum > 0) r.centre_m = {wx / wsum, wz / wsum};
    const auto before = std::find_if(last_.begin(), last_.end(), [&](const Record& q) { return q.id == id; });
    const bool known = before != last_.end() && before->cell_m == cell;
    if (known) {
      r.power_W = before->power_W;
      r.heave2 = before->heave2;
    }
    if (known && dt_s > 0 && (r.volume_m3 > 0 || before->volume_m3 > 0)) {
      // 1. The change of the whole displaced volume, as a ring around the
      // hull (the displaced water rises beside it, not under it): the
      // difference of two Gaussians of equal peak, radii 2 R and R (pi R^2
      // the waterplane), holding 4/3 and -1/3 of the volume, so the net is
      // the volume displaced and nothing enters under the hull's centre.
      // Volume put under the hull itself would raise the surface the body
      // floats on by what it just displaced, a restoring force that lags
      // the motion and feeds the heave (measured: 2.75x in 10 s).
      const double dv = r.volume_m3 - before->volume_m3;
      const double area = std::max(r.waterplane_m2, before->waterplane_m2);
      const std::array<double, 2> at = r.volume_m3 > 0 ? r.centre_m : before->centre_m;
      const double radius = std::clamp(std::sqrt(area / std::numbers::pi), w.texel_m, w.size_m / 8);
      if (dv != 0 && inside(at[0], at[1])) {
        sources.push_back({.x_m = at[0], .z_m = at[1], .radius_m = 2 * radius, .value = 4.0 / 3.0 * dv / dt_s});
        sources.push_back({.x_m = at[0], .z_m = at[1], .radius_m = radius, .value = -1.0 / 3.0 * dv / dt_s});
      }
      // 2. How the volume moved between cells (the whole change taken out:
      // it sums to zero): water pushed up ahead of a moving hull and drawn
      // down behind it, the source of its Kelvin wake.
      CellVolumes moved = r.cells;
      for (auto& [key, v] : moved) v -= r.volume_m3 > 0 ? dv * v / r.volume_m3 : 0.0;
      for (const auto& [key, v] : before->cells) moved[key] -= v;
      for (const auto& [key, v] : moved) {
        if (std::abs(v) < 1e-9 * std::max(r.volume_m3, before->volume_m3)) continue;
        const double x = (static_cast<double>(key.first) + 0.5) * cell, z = (static_cast<double>(key.second) + 0.5) * cell;
        if (inside(x, z)) sources.push_back({.x_m = x, .z_m = z, .radius_m = 0.7 * cell, .value = v / dt_s});
      }
    }
    // The radiation damping from energy (header): the power these sources
    // put into the radiated field and the heave speed, 2 s averages.
    if (radiated != nullptr && dt_s > 0) {
      double power = 0;
      for (const WavePointSource& q : sources) power += q.value * gaussian_mean_height(*radiated, q);
      power *= cworld.desc().water_density_kgm3 * 9.81;
      const double w_water = water.query(s->position_m[0], s->position_m[2]).velocity_mps[1];
      const double v = s->velocity_mps[1] - (std::isfinite(w_water) ? w_water : 0.0);
      const double a = std::min(1.0, dt_s / 2.0);
      r.power_W += a * (power - r.power_W);
      r.heave2 += a * (v * v - r.heave2);
      out.damping = true;
      out.damping_kgps = r.power_W > 0 && r.heave2 > 1e-8 ? std::min(r.power_W / r.heave2, 1e9) : 0.0;
    }
    out.r = std::move(r);
    out.ok = true;
  };
  const Ocean* ocean = water.desc().ocean;
  WorkerPool* pool = ocean != nullptr && ocean->desc().threads != 1 ? nullptr : world.pool();
  parallel_for(pool, ids.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) one(i);
  });
  std::vector<Record> now;
  std::vector<WavePointSource> sources;
  for (Work& k : work) {
    if (!k.ok) continue;
    sources.insert(sources.end(), k.sources.begin(), k.sources.end());
    if (k.damping) (void)world.set_radiation_damping(k.r.id, k.damping_kgps);
    now.push_back(std::move(k.r));
  }
  last_ = std::move(now);
  sources_ = sources;
  if (sources.empty()) return {};
  if (radiated != nullptr)
    if (auto ok = radiated->add_volume_rate(sources); !ok) return ok;
  return field.add_volume_rate(sources);
}

}  // namespace marea
