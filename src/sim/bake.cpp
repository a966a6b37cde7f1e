// bake.cpp -- marea::bake: run the ocean over frames and write its fields as
// EXR and NPY plus a JSON sidecar (layout in marea/bake.hpp).
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "json_writer.hpp"
#include "logged_error.hpp"
#include "marea/bake.hpp"
#include "marea/version.hpp"

namespace marea {

namespace {

// Creates `dir` if needed and proves it writable by creating a probe file.
Result<void> prepare_dir(const std::string& dir, const Logger& log) {
  if (dir.empty()) return detail::logged_error(log, "bake.output_dir", "bake: no output directory given");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    return detail::logged_error(log, "bake.output_dir",
                                "bake: cannot create output directory " + dir + ": " + ec.message());
  if (!std::filesystem::is_directory(dir, ec))
    return detail::logged_error(log, "bake.output_dir", "bake: output path " + dir + " is not a directory");
  const std::string probe = (std::filesystem::path(dir) / ".marea_write_probe").string();
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f)
    return detail::logged_error(log, "bake.output_dir",
                                "bake: output directory " + dir + " is not writable: " + std::strerror(errno));
  std::fclose(f);
  std::filesystem::remove(probe, ec);
  return {};
}

std::string frame_name(const std::string& dir, const char* field, int cascade, int frame, const char* ext) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s.c%d.%04d.%s", field, cascade, frame, ext);
  return (std::filesystem::path(dir) / buf).string();
}

double variance(const std::vector<float>& v) {
  double s = 0, s2 = 0;
  for (float x : v) {
    s += static_cast<double>(x);
    s2 += static_cast<double>(x) * static_cast<double>(x);
  }
  const double n = static_cast<double>(v.size());
  return s2 / n - (s / n) * (s / n);
}

double mean_square_slope(const CascadeFields& f) {
  double s = 0;
  for (size_t i = 0; i < f.slope_x.size(); ++i)
    s += static_cast<double>(f.slope_x[i]) * static_cast<double>(f.slope_x[i]) +
         static_cast<double>(f.slope_z[i]) * static_cast<double>(f.slope_z[i]);
  return s / static_cast<double>(f.slope_x.size());
}

void write_spectrum(detail::JsonWriter& j, const SpectrumDesc& s) {
  j.begin_object("spectrum")
      .value("type", to_string(s.type))
      .value("wind_speed_mps", s.wind_speed_mps)
      .value("wind_direction_deg", s.wind_direction_deg)
      .value("fetch_km", s.fetch_km)
      .value("depth_m", s.depth_m)
      .value("spreading", to_string(s.spreading))
      .value("spreading_s", s.spreading_s)
      .value("jonswap_gamma", s.jonswap_gamma)
      .value("capillary", s.capillary);
  if (s.type == SpectrumType::phillips) {
    j.value("phillips_amplitude", s.phillips_amplitude)
        .value("small_wave_cutoff_m", s.small_wave_cutoff_m)
        .value("against_wind_factor", s.against_wind_factor);
  }
  j.begin_object("swell")
      .value("enabled", s.swell.enabled)
      .value("height_m", s.swell.height_m)
      .value("period_s", s.swell.period_s)
      .value("direction_deg", s.swell.direction_deg)
      .value("spreading_s", s.swell.spreading_s)
      .end_object();
  j.end_object();
}

}  // namespace

Result<BakeSummary> bake(const BakeDesc& desc, const Logger& log) {
  // Validate everything before touching the disk.
  if (desc.frames < 1 || desc.frames > 100000)
    return detail::logged_error(log, "bake.bad_parameter",
                                "bake: frames = " + std::to_string(desc.frames) + " must be in [1, 100000]");
  if (!std::isfinite(desc.dt_s) || desc.dt_s <= 0.0 || desc.dt_s > 1e6)
    return detail::logged_error(log, "bake.bad_parameter",
                                "bake: dt_s = " + std::to_string(desc.dt_s) + " must be in (0, 1e6] s");
  if (!std::isfinite(desc.start_s))
    return detail::logged_error(log, "bake.bad_parameter",
                                "bake: start_s = " + std::to_string(desc.start_s) + " must be finite");
  if (!desc.write_exr && !desc.write_npy)
    return detail::logged_error(log, "bake.bad_parameter", "bake: neither EXR nor NPY output is enabled");
  auto ocean = Ocean::create(desc.ocean, log);
  if (!ocean) return ocean.error();
  if (auto ok = prepare_dir(desc.out_dir, log); !ok) return ok.error();

  const int n = ocean->resolution();
  const size_t nn = static_cast<size_t>(n) * static_cast<size_t>(n);
  const size_t un = static_cast<size_t>(n);
  BakeSummary summary;
  const double k_max = ocean->band(ocean->cascade_count() - 1).k_max_rad_per_m;
  summary.sea_state = sea_state(desc.ocean.spectrum, k_max);
  std::vector<double> hs_frames;
  std::vector<float> rgb(3 * nn), rg(2 * nn);

  for (int frame = 0; frame < desc.frames; ++frame) {
    const double t = desc.start_s + frame * desc.dt_s;
    ocean->update(t);
    double var_sum = 0, mss_sum = 0;
    for (int c = 0; c < ocean->cascade_count(); ++c) {
      const CascadeFields& f = ocean->fields(c);
      var_sum += variance(f.height);
      mss_sum += mean_square_slope(f);
      if (desc.write_exr) {
        const ExrChannel height[] = {{"Y", f.height.data()}};
        const ExrChannel disp[] = {
            {"R", f.displacement_x.data()}, {"G", f.height.data()}, {"B", f.displacement_z.data()}};
        const ExrChannel slope[] = {{"R", f.slope_x.data()}, {"G", f.slope_z.data()}};
        const ExrChannel jac[] = {{"Y", f.jacobian.data()}};
        const std::pair<const char*, std::span<const ExrChannel>> files[] = {
            {"height", height}, {"displacement", disp}, {"slope", slope}, {"jacobian", jac}};
        for (const auto& [name, channels] : files) {
          const std::string path = frame_name(desc.out_dir, name, c, frame, "exr");
          if (auto ok = write_exr(path, n, n, channels, log); !ok) return ok.error();
          summary.files.push_back(path);
        }
      }
      if (desc.write_npy) {
        // Interleave the vector fields: (n, n, 3) and (n, n, 2), C order.
        for (size_t i = 0; i < nn; ++i) {
          rgb[3 * i] = f.displacement_x[i];
          rgb[3 * i + 1] = f.height[i];
          rgb[3 * i + 2] = f.displacement_z[i];
          rg[2 * i] = f.slope_x[i];
          rg[2 * i + 1] = f.slope_z[i];
        }
        const size_t s2[] = {un, un}, s3[] = {un, un, 3}, s2v[] = {un, un, 2};
        struct Item {
          const char* name;
          const float* data;
          std::span<const size_t> shape;
        };
        const Item items[] = {{"height", f.height.data(), s2},
                              {"displacement", rgb.data(), s3},
                              {"slope", rg.data(), s2v},
                              {"jacobian", f.jacobian.data(), s2}};
        for (const auto& item : items) {
          const std::string path = frame_name(desc.out_dir, item.name, c, frame, "npy");
          if (auto ok = write_npy(path, item.data, item.shape, log); !ok) return ok.error();
          summary.files.push_back(path);
        }
      }
    }
    hs_frames.push_back(4.0 * std::sqrt(var_sum));
    summary.mss_measured += mss_sum / desc.frames;
    ++summary.frames_written;
  }
  for (double h : hs_frames) summary.hs_measured_m += h / static_cast<double>(hs_frames.size());

  // The JSON sidecar.
  detail::JsonWriter j;
  j.begin_object().value("generator", "marea bake").value("version", version_string());
  write_spectrum(j, desc.ocean.spectrum);
  j.begin_object("ocean")
      .value("resolution", n)
      .value("cascade_count", ocean->cascade_count())
      .value("choppiness", desc.ocean.choppiness)
      .value("seed", std::to_string(desc.ocean.seed));
  j.begin_array("cascades");
  for (int c = 0; c < ocean->cascade_count(); ++c) {
    const CascadeBand& b = ocean->band(c);
    j.begin_object()
        .value("patch_size_m", b.patch_size_m)
        .value("texel_size_m", b.patch_size_m / n)
        .value("k_min_rad_per_m", b.k_min_rad_per_m)
        .value("k_max_rad_per_m", b.k_max_rad_per_m)
        .value("bins", b.bins)
        .end_object();
  }
  j.end_array().end_object();
  j.begin_object("time")
      .value("frames", desc.frames)
      .value("dt_s", desc.dt_s)
      .value("start_s", desc.start_s)
      .end_object();
  j.begin_object("sea_state")
      .value("source", "marea::sea_state over the resolved band")
      .value("hs_m", summary.sea_state.hs_m)
      .value("peak_period_s", summary.sea_state.peak_period_s)
      .value("peak_wavelength_m", summary.sea_state.peak_wavelength_m)
      .value("mean_period_s", summary.sea_state.mean_period_s)
      .value("mean_square_slope", summary.sea_state.mean_square_slope)
      .value("m0_m2", summary.sea_state.m0_m2)
      .value("k_max_rad_per_m", k_max)
      .end_object();
  j.begin_object("measured")
      .value("source", "the baked height and slope fields, summed over cascades")
      .value("hs_m", summary.hs_measured_m)
      .value("mean_square_slope", summary.mss_measured);
  j.begin_array("hs_per_frame_m");
  for (double h : hs_frames) j.value(nullptr, h);
  j.end_array().end_object();
  j.begin_object("files")
      .value("layout", "row-major, element [j][i] = texel (i, j) at rest position (i, j) * patch / n")
      .value("names", "<field>.c<cascade>.<frame:04d>.<exr|npy>")
      .value("height", "EXR Y; NPY (n, n): h in m")
      .value("displacement", "EXR R,G,B; NPY (n, n, 3): (lambda Dx, h, lambda Dz) in m")
      .value("slope", "EXR R,G; NPY (n, n, 2): (dh/dx0, dh/dz0)")
      .value("jacobian", "EXR Y; NPY (n, n): J of the displaced grid, < 0 where it folds")
      .value("exr", desc.write_exr)
      .value("npy", desc.write_npy)
      .value("count", static_cast<long long>(summary.files.size()))
      .end_object();
  j.end_object();
  const std::string json_path = (std::filesystem::path(desc.out_dir) / "bake.json").string();
  std::FILE* f = std::fopen(json_path.c_str(), "wb");
  if (!f)
    return detail::logged_error(log, "bake.write_failed", "cannot open " + json_path + ": " + std::strerror(errno));
  const std::string& text = j.str();
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok)
    return detail::logged_error(log, "bake.write_failed", "writing " + json_path + " failed");
  summary.files.push_back(json_path);
  log.info("bake.done", "baked " + std::to_string(summary.frames_written) + " frames into " + desc.out_dir);
  return summary;
}

}  // namespace marea
