#include "cli_checks.hpp"

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace marea::app {

namespace {

// "" when `text` is a finite number a float can hold, else the reason.
std::string finite_number(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return {};  // not a number at all: CLI11's own conversion reports it
  if (!std::isfinite(v) || errno == ERANGE || std::abs(v) > 3.4e38)
    return "must be a finite number, got '" + text + "'";
  return {};
}

void add_to(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    // The type name carries the validators' descriptions ("FLOAT:FLOAT in
    // [5 - 150]"): the type is its first word.
    const std::string name = opt->get_type_name();
    const std::string type = name.substr(0, name.find_first_of(": "));
    if (type == "INT" || type == "UINT" || type == "FLOAT" || type == "NUMBER")
      opt->check(CLI::Validator(finite_number, "", "finite"));
  }
  for (CLI::App* sub : app.get_subcommands({})) add_to(*sub);
}

}  // namespace

void require_finite_numbers(CLI::App& app) { add_to(app); }

int reject_flags_for_scene(const CLI::App& cmd, const std::string& scene, std::initializer_list<const char*> flags) {
  for (const char* flag : flags) {
    const CLI::Option* opt = cmd.get_option_no_throw(flag);
    if (opt && opt->count() > 0) {
      std::fprintf(stderr, "marea %s: %s does not apply to --scene %s\n", cmd.get_name().c_str(), flag, scene.c_str());
      return 2;
    }
  }
  return 0;
}

}  // namespace marea::app
