// Checks every subcommand shares, so that no command accepts what it cannot
// use: numbers must be finite (CLI11's ranges let NaN through, since every
// comparison with NaN is false), and a flag that does not apply to the
// chosen scene is an error, not silently ignored.
#pragma once

#include <initializer_list>
#include <string>

namespace CLI {
class App;
}

namespace marea::app {

// Adds to every numeric option of `app` and of its subcommands (those whose
// CLI11 type is INT, UINT or FLOAT) a check that rejects NaN, infinities
// and numbers beyond float range, naming the flag. Call after all options
// are registered, before parsing.
void require_finite_numbers(CLI::App& app);

// Returns 0, or prints "<command>: --flag does not apply to --scene <scene>"
// for the first of `flags` given on the command line and returns 2.
int reject_flags_for_scene(const CLI::App& cmd, const std::string& scene, std::initializer_list<const char*> flags);

}  // namespace marea::app
