// marea simulate -- run a scenario (marea/scenario.hpp) headless and write
// its dynamic-wave snapshots: DIR/simulate.json and DIR/waves.NNNN.npy.
//
//   marea simulate --scenario examples/scenarios/stone.json --duration 8 --out dir/
//
// The run is a unit, as a bake is: files are staged in DIR/.simulate-partial/
// and simulate.json is written last; a non-empty DIR needs --overwrite
// (removes only the files the previous simulate.json lists).
//
// Snapshot times beyond --duration are skipped with a warning (exit 4 with
// --strict); if every one is beyond it, that is an error (exit 2).
//
// Exit status: 0 done; 2 a bad command line, a bad scenario (the message
// names the file, the JSON path and the reason), a non-empty directory; 3
// the output directory or a file cannot be written; 4 with --strict when
// the library warned.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "marea/scenario.hpp"

namespace marea::app {
namespace {

struct SimulateOptions {
  std::string scenario;
  double duration_s = 0;
  std::string out_dir;
  bool overwrite = false;
  unsigned threads = 0;
  bool quiet = false;
  bool strict = false;
};

int exit_code_for(const std::string& id) {
  if (id == "bake.output_dir" || id == "bake.write_failed" || id.rfind("output.", 0) == 0) return 3;
  return 2;
}

}  // namespace

void register_simulate(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand("simulate", "Run a scenario headless and write its dynamic-wave snapshots (NPY)");
  auto o = std::make_shared<SimulateOptions>();
  cmd->add_option("--scenario", o->scenario, "scenario JSON file (docs/interaction.md, \"Scenarios\")")->required();
  cmd->add_option("--duration", o->duration_s, "simulated time, s: finite, > 0")->required();
  cmd->add_option("--out", o->out_dir, "output directory (created if missing)")->required();
  cmd->add_flag("--overwrite", o->overwrite,
                "replace the simulation in --out (removes only the files its simulate.json lists)");
  cmd->add_option("--threads", o->threads, "worker threads (0 = all cores); the files do not depend on it")
      ->default_val(0);
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  cmd->add_flag("--strict", o->strict, "exit 4 when the library warned (e.g. a snapshot beyond --duration)");

  cmd->callback([o, &exit_code] {
    auto warned = std::make_shared<bool>(false);
    const Logger log{[quiet = o->quiet, warned](const LogMessage& m) {
      if (m.level == LogLevel::warning) *warned = true;
      if (m.level == LogLevel::error) {
        std::fprintf(stderr, "marea simulate: %s: %s\n", std::string(m.id).c_str(), std::string(m.text).c_str());
      } else if (!quiet && m.level == LogLevel::warning) {
        std::fprintf(stderr, "marea simulate: warning: %s\n", std::string(m.text).c_str());
      }
    }};
    if (!(o->duration_s > 0)) {  // NaN and inf are refused by require_finite_numbers
      std::fprintf(stderr, "marea simulate: --duration: must be > 0 s, got %g\n", o->duration_s);
      exit_code = 2;
      return;
    }
    auto scenario = load_scenario(o->scenario, log);
    if (!scenario) {
      exit_code = 2;
      return;
    }
    SimulateDesc d{.scenario = *scenario,
                   .duration_s = o->duration_s,
                   .out_dir = o->out_dir,
                   .overwrite = o->overwrite,
                   .threads = o->threads};
    // Progress on long runs: about every tenth, when the run takes over 2 s.
    const auto start = std::chrono::steady_clock::now();
    if (!o->quiet) {
      d.progress = [start, next = int64_t{0}](int64_t done, int64_t total) mutable {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (total > 0 && done >= next && elapsed > 2.0) {
          std::fprintf(stderr, "marea simulate: step %lld/%lld (%.0f %%), %.1f s\n", static_cast<long long>(done),
                       static_cast<long long>(total), 100.0 * static_cast<double>(done) / static_cast<double>(total),
                       elapsed);
          next = done + std::max<int64_t>(1, total / 10);
        }
        return true;
      };
    }
    const Result<SimulateSummary> r = simulate(d, log);
    if (!r) {
      exit_code = exit_code_for(r.error().id);
      return;
    }
    if (!o->quiet) {
      std::printf("simulated %g s of %s: %zu snapshots into %s\n", o->duration_s, o->scenario.c_str(),
                  r->snapshots.size(), o->out_dir.c_str());
      for (const SimulateSnapshot& s : r->snapshots)
        std::printf("  %s  t = %g s (%lld steps), origin (%g, %g) m, texel %g m, %d^2\n", s.file.c_str(), s.t_s,
                    static_cast<long long>(s.steps), s.origin_x_m, s.origin_z_m, s.texel_m, s.resolution);
    }
    exit_code = 0;
    if (o->strict && *warned) {
      std::fprintf(stderr, "marea simulate: --strict: the library warned (see above)\n");
      exit_code = 4;
    }
  });
}

}  // namespace marea::app
