// marea bake -- synthesise the FFT ocean over frames and write its fields as
// EXR and NPY with a JSON sidecar (formats: include/marea/bake.hpp,
// docs/ocean.md).
//
//   marea bake --spectrum jonswap --wind 12 --fetch 100 --size 512 --patch 500 --frames 60 --dt 0.1 --out dir/
//   marea bake --size 256 --patch 1000 --cascades 3 --format npy --out dir/
//
// One cascade per patch: --patch with one value and --cascades N gives the
// default non-commensurate ratio (e^(5/3)) below it; several --patch values
// set each cascade's patch.
//
// Exit status: 0 on success; CLI11's code for a malformed command line; 2
// for a value out of range (the message names it); 3 when the output
// directory or a file cannot be written.
#include <CLI/CLI.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "marea/bake.hpp"

namespace marea::app {
namespace {

struct BakeOptions {
  BakeDesc bake;
  std::string spectrum_name = "jonswap";
  std::string spreading_name = "donelan-banner";
  std::vector<double> patches = {500.0};
  int cascades = 1;
  std::string format = "both";
  bool quiet = false;
};

std::string lower(std::string t) {
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return t;
}

}  // namespace

void register_bake(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand("bake", "Bake ocean fields (height, displacement, slope, Jacobian) to EXR/NPY");
  auto o = std::make_shared<BakeOptions>();
  BakeDesc& b = o->bake;
  SpectrumDesc& s = b.ocean.spectrum;
  b.ocean.cascade_count = 1;

  cmd->add_option("--spectrum", o->spectrum_name, "phillips | pierson-moskowitz (pm) | jonswap | tma")
      ->check(CLI::IsMember({"phillips", "pierson-moskowitz", "pm", "jonswap", "tma"}, CLI::ignore_case))
      ->default_val("jonswap");
  cmd->add_option("--wind", s.wind_speed_mps, "wind speed 10 m above the sea U10, m/s")->default_val(10.0);
  cmd->add_option("--direction", s.wind_direction_deg, "direction the wind blows toward, deg from +x toward +z")
      ->default_val(0.0);
  cmd->add_option("--fetch", s.fetch_km, "fetch, km (JONSWAP, TMA)")->default_val(100.0);
  cmd->add_option("--depth", s.depth_m, "water depth, m (TMA and dispersion)")->default_val(1000.0);
  cmd->add_option("--spreading", o->spreading_name, "cos2s | donelan-banner | hasselmann")
      ->check(CLI::IsMember({"cos2s", "donelan-banner", "hasselmann"}, CLI::ignore_case))
      ->default_val("donelan-banner");
  cmd->add_option("--gamma", s.jonswap_gamma, "JONSWAP peak enhancement")->default_val(3.3);
  cmd->add_option("--size", b.ocean.resolution, "texels per side: power of two, 16..2048")->default_val(256);
  cmd->add_option("--patch", o->patches, "patch side(s), m, largest first; one per cascade")->expected(1, 8);
  cmd->add_option("--cascades", o->cascades, "cascade count when a single --patch is given (1..8)")->default_val(1);
  cmd->add_option("--choppiness", b.ocean.choppiness, "lambda of the horizontal displacement, [0, 10]")
      ->default_val(1.0);
  cmd->add_option("--seed", b.ocean.seed, "random seed of the amplitudes")->default_val(1);
  cmd->add_option("--threads", b.ocean.threads, "worker threads (0 = all cores)")->default_val(0);
  cmd->add_option("--frames", b.frames, "number of frames")->default_val(60);
  cmd->add_option("--dt", b.dt_s, "time between frames, s")->default_val(0.1);
  cmd->add_option("--start", b.start_s, "time of the first frame, s")->default_val(0.0);
  cmd->add_option("--format", o->format, "exr | npy | both")
      ->check(CLI::IsMember({"exr", "npy", "both"}, CLI::ignore_case))
      ->default_val("both");
  cmd->add_option("--out", b.out_dir, "output directory (created if missing)")->required();
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");

  cmd->callback([o, &exit_code] {
    BakeDesc& d = o->bake;
    const std::map<std::string, SpectrumType> spectra = {{"phillips", SpectrumType::phillips},
                                                         {"pierson-moskowitz", SpectrumType::pierson_moskowitz},
                                                         {"pm", SpectrumType::pierson_moskowitz},
                                                         {"jonswap", SpectrumType::jonswap},
                                                         {"tma", SpectrumType::tma}};
    const std::map<std::string, Spreading> spreadings = {{"cos2s", Spreading::cos2s},
                                                         {"donelan-banner", Spreading::donelan_banner},
                                                         {"hasselmann", Spreading::hasselmann}};
    d.ocean.spectrum.type = spectra.at(lower(o->spectrum_name));
    d.ocean.spectrum.spreading = spreadings.at(lower(o->spreading_name));
    const std::string format = lower(o->format);
    d.write_exr = format != "npy";
    d.write_npy = format != "exr";
    // Patches: explicit list, or one patch and the default ratio below it.
    if (o->patches.size() > 1) {
      d.ocean.patch_sizes_m = o->patches;
      d.ocean.cascade_count = static_cast<int>(o->patches.size());
    } else {
      if (o->cascades < 1 || o->cascades > kMaxCascades) {
        std::fprintf(stderr, "marea bake: --cascades = %d: must be in [1, %d]\n", o->cascades, kMaxCascades);
        exit_code = 2;
        return;
      }
      const auto def = default_patch_sizes_m();
      d.ocean.cascade_count = o->cascades;
      d.ocean.patch_sizes_m.clear();
      for (int c = 0; c < o->cascades; ++c)
        d.ocean.patch_sizes_m.push_back(o->patches[0] * def[static_cast<size_t>(c)] / def[0]);
    }
    const Logger log{[quiet = o->quiet](const LogMessage& m) {
      if (m.level == LogLevel::error) {
        std::fprintf(stderr, "marea bake: %s: %s\n", std::string(m.id).c_str(), std::string(m.text).c_str());
      } else if (!quiet && m.level == LogLevel::warning) {
        std::fprintf(stderr, "marea bake: warning: %s\n", std::string(m.text).c_str());
      }
    }};
    const Result<BakeSummary> r = bake(d, log);
    if (!r) {
      const std::string& id = r.error().id;
      exit_code = (id == "bake.output_dir" || id == "bake.write_failed") ? 3 : 2;
      return;
    }
    if (!o->quiet) {
      std::printf("baked %d frames, %zu files into %s\n", r->frames_written, r->files.size(), d.out_dir.c_str());
      std::printf(
          "  Hs measured on the fields %.3f m, spectrum over the band %.3f m; Tp %.2f s; mss %.4f (fields %.4f)\n",
          r->hs_measured_m, r->sea_state.hs_m, r->sea_state.peak_period_s, r->sea_state.mean_square_slope,
          r->mss_measured);
    }
    exit_code = 0;
  });
}

}  // namespace marea::app
