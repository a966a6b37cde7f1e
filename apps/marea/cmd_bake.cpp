// marea bake -- placeholder until its issue lands; says so and fails.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "commands.hpp"

namespace marea::app {

void register_bake(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand("bake", "(not built yet)");
  cmd->callback([&exit_code] {
    std::fprintf(stderr, "marea bake: not implemented yet\n");
    exit_code = 2;
  });
}

}  // namespace marea::app
