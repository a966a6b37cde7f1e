// marea -- CLI and viewer. With no subcommand it runs the main job on the
// embedded default scene: the viewer when a display is reachable, otherwise
// a headless render of the lake to marea.png.
//
// Exit status of every command: 0 done; 1 no OpenGL context or window; 2 a
// malformed command line or a value out of range (the message names the
// flag); 3 an output that cannot be written (the message names the path
// and the OS's reason); 4 with --strict, finished but the library warned or
// fell back (a bad environment or shader file, a clamped value).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "marea/platform/window.hpp"

int main(int argc, char** argv) {
  CLI::App root{"marea: real-time lake and ocean surfaces (OpenGL 4.5)"};
  root.require_subcommand(0, 1);
  int exit_code = 0;
  marea::app::register_render(root, exit_code);
  marea::app::register_view(root, exit_code);
  marea::app::register_bake(root, exit_code);
  marea::app::register_seastate(root, exit_code);
  marea::app::register_simulate(root, exit_code);
  marea::app::require_finite_numbers(root);
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version exit 0; every malformed command line exits 2.
    return root.exit(e) == 0 ? 0 : 2;
  }
  if (root.get_subcommands().empty()) {
    // Default job: view where there is a display, render where there is not.
    const bool display = marea::platform::Window::display_available();
    std::vector<std::string> args = {"marea", display ? "view" : "render"};
    std::fprintf(stderr, "marea: no subcommand given; running 'marea %s' on the default scene\n", args[1].c_str());
    std::vector<char*> cargs;
    for (auto& a : args) cargs.push_back(a.data());
    CLI::App again{"marea"};
    marea::app::register_render(again, exit_code);
    marea::app::register_view(again, exit_code);
    marea::app::register_bake(again, exit_code);
    marea::app::register_seastate(again, exit_code);
    marea::app::register_simulate(again, exit_code);
    try {
      again.parse(static_cast<int>(cargs.size()), cargs.data());
    } catch (const CLI::ParseError& e) {
      return again.exit(e) == 0 ? 0 : 2;
    }
  }
  return exit_code;
}
