// water_surface.cpp -- the ocean's cascades and the dynamic waves summed
// at one rest position and inverted together (surface_inversion.hpp), as
// the renderers compose them.
#include "marea/water_surface.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "marea/worker_pool.hpp"
#include "ocean_impl.hpp"
#include "ocean_sampler.hpp"
#include "surface_inversion.hpp"
#include "wave_height_at.hpp"

namespace marea {

namespace {

double smoothstep01(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// The dynamic waves as a Sampler: the field's bilinear sample times the
// layer's fade. The field keeps no displacement gradient, so Newton's
// Jacobian gets central differences one texel wide (only when the field is
// choppy); without slope fields, the slopes are central differences of the
// height (the renderer then draws the layer's normals flat: see the header
// of marea/gl/wave_layer.hpp).
struct WaveSampler {
  const WaveField* field = nullptr;
  const WaveField* excluded = nullptr;  // same window: subtracted
  WaveWindow window;
  double fade_m = 0;
  bool choppy = false, slopes = false;

  double fade(double x0, double z0) const {
    // The layer's rectangle starts half a texel before the field's origin
    // (marea/gl/wave_layer.hpp: texel centres land on their world positions).
    const double h = window.texel_m;
    return surface_layer_fade(window.origin_x_m - 0.5 * h, window.origin_z_m - 0.5 * h, window.size_m, fade_m, x0,
                              z0);
  }

  WaveSample sample(double x, double z) const {
    WaveSample w = field->sample(x, z);
    if (excluded == nullptr || !w.inside) return w;
    const WaveSample e = excluded->sample(x, z);
    w.height_m -= e.height_m;
    w.slope_x -= e.slope_x;
    w.slope_z -= e.slope_z;
    w.vertical_velocity_mps -= e.vertical_velocity_mps;
    w.displacement_x_m -= e.displacement_x_m;
    w.displacement_z_m -= e.displacement_z_m;
    return w;
  }

  // The height alone (wave_height_at.hpp: bit-identical to sample()'s).
  bool height(double x, double z, double& h) const {
    if (!detail::wave_height_at(*field, window, x, z, h)) return false;
    double e = 0.0;
    if (excluded != nullptr && detail::wave_height_at(*excluded, excluded->window(), x, z, e)) h -= e;
    return true;
  }

  void operator()(double x0, double z0, int set, detail::SurfaceSum& s) const {
    // Without chop, slopes or velocity only the height counts (a height
    // query's offset pass then adds nothing): one bilinear, not six, and
    // no fade for a pass that adds nothing.
    const bool full = (choppy && (set & (detail::kOffset | detail::kGradient))) ||
                      (set & (detail::kSlope | detail::kVelocity));
    if (!full && !(set & detail::kHeight)) return;
    const double f = fade(x0, z0);
    if (!(f > 0.0)) return;
    if (!full) {
      double h = 0.0;
      if (height(x0, z0, h)) s.h += f * h;
      return;
    }
    const WaveSample w = sample(x0, z0);
    if (!w.inside) return;
    const double h = window.texel_m;
    if ((set & detail::kOffset) && choppy) {
      s.dx += f * w.displacement_x_m;
      s.dz += f * w.displacement_z_m;
    }
    if ((set & detail::kGradient) && choppy) {
      const WaveSample xp = sample(x0 + h, z0), xm = sample(x0 - h, z0);
      const WaveSample zp = sample(x0, z0 + h), zm = sample(x0, z0 - h);
      s.dxx += f * (xp.displacement_x_m - xm.displacement_x_m) / (2 * h);
      s.dzz += f * (zp.displacement_z_m - zm.displacement_z_m) / (2 * h);
      s.dxz += f * (zp.displacement_x_m - zm.displacement_x_m) / (2 * h);
    }
    if (set & detail::kHeight) s.h += f * w.height_m;
    if (set & detail::kSlope) {
      if (slopes) {
        s.sx += f * w.slope_x;
        s.sz += f * w.slope_z;
      } else {
        s.sx += f * (sample(x0 + h, z0).height_m - sample(x0 - h, z0).height_m) / (2 * h);
        s.sz += f * (sample(x0, z0 + h).height_m - sample(x0, z0 - h).height_m) / (2 * h);
      }
    }
    // d eta/dt at fixed (x, z) is the particle's vertical velocity to first
    // order in the slope (linear waves).
    if (set & detail::kVelocity) s.vy += f * w.vertical_velocity_mps;
  }
};

// Sum of the ocean's cascades (if any) and the waves (if any).
struct CombinedSampler {
  detail::OceanSampler ocean;
  const WaveSampler* waves = nullptr;
  void operator()(double x0, double z0, int set, detail::SurfaceSum& s) const {
    if (ocean.count > 0) ocean(x0, z0, set, s);
    if (waves != nullptr) (*waves)(x0, z0, set, s);
  }
};

}  // namespace

double surface_layer_fade(double origin_x_m, double origin_z_m, double size_m, double fade_m, double x_m,
                          double z_m) {
  if (!(size_m > 0)) return 0.0;
  const double u = (x_m - origin_x_m) / size_m, v = (z_m - origin_z_m) / size_m;
  const double ex = std::min(u, 1.0 - u), ez = std::min(v, 1.0 - v);
  if (!(ex >= 0.0 && ez >= 0.0)) return 0.0;
  const double f = fade_m / size_m;  // fade width in (u, v), as the shader's u_layer_fade
  if (!(f > 0.0)) return 1.0;
  return smoothstep01(ex / f) * smoothstep01(ez / f);
}

WaterSurface::WaterSurface(WaterSurfaceDesc desc) : desc_(std::move(desc)) {
  if (desc_.waves != nullptr)
    fade_m_ = desc_.waves_fade_m >= 0 ? desc_.waves_fade_m
                                      : desc_.waves->margin_texels() * desc_.waves->window().texel_m;
  if (!std::isfinite(desc_.level_m)) desc_.level_m = 0.0;
}

void WaterSurface::check_time() const {
  if (desc_.ocean == nullptr || desc_.waves == nullptr || time_warned_.load(std::memory_order_relaxed)) return;
  const double a = desc_.ocean->time_s(), b = desc_.waves->time_s();
  if (std::abs(a - b) <= desc_.waves->desc().time_step_s) return;
  if (!time_warned_.exchange(true))
    desc_.log.warning("surface.time_mismatch", "WaterSurface: the Ocean is at t = " + std::to_string(a) +
                                                   " s and the WaveField at t = " + std::to_string(b) +
                                                   " s; queries mix the two instants");
}

const detail::OceanState* WaterSurface::ocean_state(const Ocean* ocean) {
  return ocean != nullptr ? ocean->impl_.get() : nullptr;
}

// Calls fn(sampler) with the sampler of this surface's layers.
template <class Fn>
void WaterSurface::with_sampler(const QueryOptions& q, Fn&& fn) const {
  WaveSampler waves;
  if (desc_.waves != nullptr) {
    waves.field = desc_.waves;
    waves.excluded = desc_.waves_excluded;
    waves.window = desc_.waves->window();
    waves.fade_m = fade_m_;
    waves.choppy = !desc_.waves->fields().displacement_x.empty();
    waves.slopes = !desc_.waves->fields().slope_x.empty();
  }
  CombinedSampler s;
  if (const detail::OceanState* o = ocean_state(desc_.ocean)) s.ocean = detail::ocean_sampler(*o, q);
  s.waves = desc_.waves != nullptr ? &waves : nullptr;
  fn(s);
}

SurfaceSample WaterSurface::query(double x_m, double z_m, const QueryOptions& options) const {
  check_time();
  // Still water moves with the waves only: velocity 0 + theirs, never NaN.
  const bool velocity = desc_.ocean == nullptr || desc_.ocean->desc().velocity;
  SurfaceSample out;
  with_sampler(options, [&](const CombinedSampler& s) {
    out = detail::invert_surface(s, x_m, z_m, detail::query_tolerance(options), velocity);
  });
  if (!velocity) {
    const detail::OceanState* o = ocean_state(desc_.ocean);
    if (!o->no_velocity_logged.exchange(true))
      o->log.warning("ocean.no_velocity",
                     "WaterSurface::query: the Ocean was made with OceanDesc::velocity = false; velocities are NaN");
  }
  out.height_m += desc_.level_m;
  return out;
}

double WaterSurface::query_height(double x_m, double z_m, const QueryOptions& options) const {
  check_time();
  double h = 0;
  with_sampler(options, [&](const CombinedSampler& s) {
    h = detail::invert_height(s, x_m, z_m, detail::query_tolerance(options));
  });
  return h + desc_.level_m;
}

namespace {

Result<void> bad_span(const Logger& log, const char* what, size_t points, size_t out) {
  Error e{"surface.bad_span", std::string("WaterSurface::") + what + ": " + std::to_string(out) +
                                  " outputs for " + std::to_string(points) +
                                  " points; the spans must have the same size"};
  log.error(e.id, e.message);
  return e;
}

}  // namespace

Result<void> WaterSurface::query(std::span<const QueryPoint> points, std::span<SurfaceSample> out,
                                 const QueryOptions& options) const {
  if (points.size() != out.size()) return bad_span(desc_.log, "query", points.size(), out.size());
  const detail::OceanState* o = ocean_state(desc_.ocean);
  parallel_for(o != nullptr ? o->pool.get() : nullptr, points.size(), [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) out[i] = query(points[i].x_m, points[i].z_m, options);
  });
  return {};
}

Result<void> WaterSurface::query_heights(std::span<const QueryPoint> points, std::span<double> heights_m,
                                         const QueryOptions& options) const {
  if (points.size() != heights_m.size())
    return bad_span(desc_.log, "query_heights", points.size(), heights_m.size());
  const detail::OceanState* o = ocean_state(desc_.ocean);
  parallel_for(o != nullptr ? o->pool.get() : nullptr, points.size(), [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) heights_m[i] = query_height(points[i].x_m, points[i].z_m, options);
  });
  return {};
}

}  // namespace marea
