// ocean.cpp -- OceanDesc validation, the cascade band layout, and
// marea::Ocean's creation and update. Queries are in query.cpp.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>

#include "marea/ocean.hpp"
#include "ocean_impl.hpp"
#include "random.hpp"

namespace marea {

namespace {

Error bad(const Logger& log, const std::string& text) {
  Error e{"ocean.bad_parameter", "OceanDesc: " + text};
  log.error(e.id, e.message);
  return e;
}

bool is_pow2(int v) { return v > 0 && (v & (v - 1)) == 0; }

std::vector<double> patches_of(const OceanDesc& desc) {
  if (!desc.patch_sizes_m.empty()) return desc.patch_sizes_m;
  const auto def = default_patch_sizes_m();
  return {def.begin(), def.begin() + desc.cascade_count};
}

}  // namespace

std::array<double, kMaxCascades> default_patch_sizes_m() {
  std::array<double, kMaxCascades> p{};
  const double ratio = std::exp(5.0 / 3.0);  // ~5.294, transcendental
  double L = 1000.0;
  for (auto& v : p) {
    v = L;
    L /= ratio;
  }
  return p;
}

Result<void> validate(const OceanDesc& desc) {
  const Logger none;
  if (auto s = validate(desc.spectrum); !s) return s.error();
  if (auto s = check_depth_limit(desc.spectrum); !s) return s.error();
  if (!is_pow2(desc.resolution) || desc.resolution < 16 || desc.resolution > 2048)
    return bad(none, "resolution = " + std::to_string(desc.resolution) + " must be a power of two in [16, 2048]");
  if (desc.cascade_count < 1 || desc.cascade_count > kMaxCascades)
    return bad(none, "cascade_count = " + std::to_string(desc.cascade_count) + " must be in [1, " +
                         std::to_string(kMaxCascades) + "]");
  if (!desc.patch_sizes_m.empty() && static_cast<int>(desc.patch_sizes_m.size()) != desc.cascade_count)
    return bad(none, "patch_sizes_m has " + std::to_string(desc.patch_sizes_m.size()) +
                         " entries but cascade_count = " + std::to_string(desc.cascade_count));
  const std::vector<double> patches = patches_of(desc);
  for (size_t c = 0; c < patches.size(); ++c) {
    const double L = patches[c];
    if (!std::isfinite(L) || L <= 0.0 || L > 1e6)
      return bad(none, "patch_sizes_m[" + std::to_string(c) + "] = " + std::to_string(L) +
                           " must be a finite size in (0, 1e6] m");
    // Two texels make the shortest wave; below 0.2 mm viscosity leaves no
    // waves at all (capillary waves of a few mm already die in a fraction
    // of a second), and a patch of 1e-300 m gives NaN fields.
    if (L / desc.resolution < kMinTexelSize_m) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "patch_sizes_m[%zu] = %g m over %d texels is a texel of %g m, below the %g m a wave can have "
                    "(give a patch of at least %g m)",
                    c, L, desc.resolution, L / desc.resolution, kMinTexelSize_m, kMinTexelSize_m * desc.resolution);
      return bad(none, text);
    }
    if (c > 0) {
      const double prev = patches[c - 1];
      if (L >= prev)
        return bad(none, "patch_sizes_m must decrease strictly: [" + std::to_string(c) + "] = " + std::to_string(L) +
                             " >= [" + std::to_string(c - 1) + "] = " + std::to_string(prev));
      // The next cascade's first bin must lie below this one's Nyquist
      // wavenumber, else the bands would leave a gap: L_c / L_{c+1} < n / 2.
      if (prev / L >= desc.resolution / 2.0)
        return bad(none, "patch ratio " + std::to_string(prev / L) + " between cascades " + std::to_string(c - 1) +
                             " and " + std::to_string(c) + " must be below resolution / 2 = " +
                             std::to_string(desc.resolution / 2) + " (the bands would leave a gap)");
    }
  }
  if (!std::isfinite(desc.choppiness) || desc.choppiness < 0.0 || desc.choppiness > 10.0)
    return bad(none, "choppiness = " + std::to_string(desc.choppiness) + " must be in [0, 10]");
  if (desc.threads > 256) return bad(none, "threads = " + std::to_string(desc.threads) + " must be at most 256");
  return {};
}

std::vector<CascadeBand> cascade_bands(const OceanDesc& desc) {
  const std::vector<double> patches = patches_of(desc);
  const double n = desc.resolution;
  std::vector<CascadeBand> bands(patches.size());
  for (size_t c = 0; c < patches.size(); ++c) {
    CascadeBand& b = bands[c];
    b.patch_size_m = patches[c];
    b.dk_rad_per_m = 2.0 * std::numbers::pi / patches[c];
    const double k_nyquist = std::numbers::pi * n / patches[c];
    b.k_min_rad_per_m = c == 0 ? 0.0 : bands[c - 1].k_max_rad_per_m;
    if (c + 1 < patches.size()) {
      // Three quarters of the way, in log k, from the next cascade's bin
      // spacing to this cascade's Nyquist wavenumber. The energetic
      // low-k part (the spectral peak) thus stays in the larger patch, whose
      // bins sample it finely, while the boundary still sits
      // (n L_{c+1} / (2 L_c))^(3/4) bins into the next grid.
      const double dk_next = 2.0 * std::numbers::pi / patches[c + 1];
      b.k_max_rad_per_m = std::pow(k_nyquist, 0.75) * std::pow(dk_next, 0.25);
    } else {
      b.k_max_rad_per_m = k_nyquist;
    }
  }
  return bands;
}

Ocean::Ocean(std::unique_ptr<detail::OceanState> impl) : impl_(std::move(impl)) {}
Ocean::Ocean(Ocean&&) noexcept = default;
Ocean& Ocean::operator=(Ocean&&) noexcept = default;
Ocean::~Ocean() = default;

Result<Ocean> Ocean::create(const OceanDesc& desc_in, const Logger& log) {
  if (auto ok = validate(desc_in); !ok) {
    log.error(ok.error().id, ok.error().message);
    return ok.error();
  }
  auto impl = std::make_unique<detail::OceanState>();
  impl->desc = desc_in;
  impl->desc.patch_sizes_m = patches_of(desc_in);
  impl->log = log;
  const std::vector<CascadeBand> bands = cascade_bands(impl->desc);
  for (size_t c = 0; c < bands.size(); ++c) {
    detail::CascadeSetup setup{.spectrum = desc_in.spectrum,
                               .n = desc_in.resolution,
                               .patch_m = bands[c].patch_size_m,
                               .k_lo = bands[c].k_min_rad_per_m,
                               .k_hi = bands[c].k_max_rad_per_m,
                               .lambda = desc_in.choppiness,
                               .key = detail::stream_key(desc_in.seed, c),
                               .velocity = desc_in.velocity};
    auto cascade = detail::Cascade::create(setup, log);
    if (!cascade) return cascade.error();
    impl->cascades.push_back(std::move(*cascade));
  }
  if (desc_in.threads != 1) impl->pool = std::make_unique<WorkerPool>(desc_in.threads);
  Ocean ocean(std::move(impl));
  ocean.update(0.0);
  return ocean;
}

const OceanDesc& Ocean::desc() const { return impl_->desc; }
int Ocean::resolution() const { return impl_->desc.resolution; }
int Ocean::cascade_count() const { return static_cast<int>(impl_->cascades.size()); }
const CascadeBand& Ocean::band(int cascade) const { return impl_->cascades.at(static_cast<size_t>(cascade)).band(); }
const CascadeFields& Ocean::fields(int cascade) const {
  return impl_->cascades.at(static_cast<size_t>(cascade)).fields();
}
double Ocean::time_s() const { return impl_->time_s; }

void Ocean::update(double time_s) {
  if (!std::isfinite(time_s)) {
    // Keep the last good fields rather than fill them with NaN.
    impl_->log.error("ocean.bad_time", "Ocean::update: time_s = " + std::to_string(time_s) +
                                           " is not finite; fields left at t = " + std::to_string(impl_->time_s));
    return;
  }
  for (auto& c : impl_->cascades) c.update(time_s, impl_->pool.get());
  impl_->time_s = time_s;
}

}  // namespace marea
