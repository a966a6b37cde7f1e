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
// A bake is a unit (include/marea/bake.hpp): frames are staged in
// DIR/.bake-partial/ and bake.json, the manifest, is written last. A
// non-empty DIR needs --overwrite (removes only the previous bake's files);
// an interrupted bake is continued with --resume.
//
// Exit status: 0 on success; CLI11's code for a malformed command line; 2
// for a value out of range (the message names it), a non-empty directory
// or nothing to resume; 3 when the output directory or a file cannot be
// written; 4 with --strict when the library warned.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "marea/bake.hpp"
#include "spectrum_options.hpp"

namespace marea::app {
namespace {

struct BakeOptions {
  BakeDesc bake;
  SpectrumFlags flags;
  std::vector<double> patches = {500.0};
  int cascades = 1;
  std::string format = "both";
  bool quiet = false;
  bool strict = false;
};

}  // namespace

void register_bake(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand("bake", "Bake ocean fields (height, displacement, slope, Jacobian) to EXR/NPY");
  auto o = std::make_shared<BakeOptions>();
  BakeDesc& b = o->bake;
  SpectrumDesc& s = b.ocean.spectrum;
  b.ocean.cascade_count = 1;

  add_spectrum_flags(*cmd, s, o->flags);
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
  cmd->add_flag("--overwrite", b.overwrite,
                "replace the bake in --out (removes only the files its bake.json lists)");
  cmd->add_flag("--resume", b.resume, "continue the interrupted bake in --out (same parameters)")
      ->excludes("--overwrite");
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  cmd->add_flag("--strict", o->strict, "exit 4 when the library warned (e.g. a clamped value)");

  cmd->callback([o, &exit_code] {
    BakeDesc& d = o->bake;
    resolve_spectrum_flags(o->flags, d.ocean.spectrum);
    const std::string format = ascii_lower(o->format);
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
    auto warned = std::make_shared<bool>(false);
    const Logger log{[quiet = o->quiet, warned](const LogMessage& m) {
      if (m.level == LogLevel::warning) *warned = true;
      if (m.level == LogLevel::error) {
        std::fprintf(stderr, "marea bake: %s: %s\n", std::string(m.id).c_str(), std::string(m.text).c_str());
      } else if (!quiet && m.level == LogLevel::warning) {
        std::fprintf(stderr, "marea bake: warning: %s\n", std::string(m.text).c_str());
      }
    }};
    // Progress on long bakes, about every tenth of the frames.
    if (!o->quiet && d.frames >= 20) {
      d.progress = [step = std::max(1, d.frames / 10)](int done, int total) {
        if (done % step == 0 || done == total) std::fprintf(stderr, "marea bake: frame %d/%d\n", done, total);
        return true;
      };
    }
    const Result<BakeSummary> r = bake(d, log);
    if (!r) {
      const std::string& id = r.error().id;
      exit_code = (id == "bake.output_dir" || id == "bake.write_failed" || id.rfind("output.", 0) == 0) ? 3 : 2;
      return;
    }
    if (!o->quiet) {
      std::printf("baked %d frames, %zu files into %s", r->frames_written + r->frames_resumed, r->files.size(),
                  d.out_dir.c_str());
      if (r->frames_resumed) std::printf(" (%d made by the interrupted run)", r->frames_resumed);
      std::printf("\n");
      std::printf(
          "  Hs measured on the fields %.3f m, spectrum over the band %.3f m; Tp %.2f s; mss %.4f (fields %.4f)\n",
          r->hs_measured_m, r->sea_state.hs_m, r->sea_state.peak_period_s, r->sea_state.mean_square_slope,
          r->mss_measured);
    }
    exit_code = 0;
    if (o->strict && *warned) {
      std::fprintf(stderr, "marea bake: --strict: the library warned (see above)\n");
      exit_code = 4;
    }
  });
}

}  // namespace marea::app
