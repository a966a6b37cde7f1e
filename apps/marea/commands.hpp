// Subcommands of the marea CLI. Each lives in its own cmd_<name>.cpp and
// registers itself on the root CLI11 app; it returns its exit code through
// the `exit_code` reference when it runs.
#pragma once

namespace CLI {
class App;
}

namespace marea::app {

void register_render(CLI::App& root, int& exit_code);
void register_view(CLI::App& root, int& exit_code);
void register_bake(CLI::App& root, int& exit_code);
void register_seastate(CLI::App& root, int& exit_code);
void register_simulate(CLI::App& root, int& exit_code);

}  // namespace marea::app
