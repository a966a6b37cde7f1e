// marea -- CLI and viewer. With no subcommand it runs the main job on the
// embedded default scene: the viewer when a display is reachable, otherwise
// a headless render of the lake to marea.png.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "commands.hpp"
#include "platform/window.hpp"

int main(int argc, char** argv) {
  CLI::App root{"marea: real-time lake and ocean surfaces (OpenGL 4.5)"};
  root.require_subcommand(0, 1);
  int exit_code = 0;
  marea::app::register_render(root, exit_code);
  marea::app::register_view(root, exit_code);
  marea::app::register_bake(root, exit_code);
  marea::app::register_seastate(root, exit_code);
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return root.exit(e);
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
    try {
      again.parse(static_cast<int>(cargs.size()), cargs.data());
    } catch (const CLI::ParseError& e) {
      return again.exit(e);
    }
  }
  return exit_code;
}
