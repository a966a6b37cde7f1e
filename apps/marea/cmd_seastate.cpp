// marea seastate -- the derived sea state of a spectrum configuration:
// significant wave height, peak and mean periods, peak wavelength and the
// mean-square slope over the resolved band, beside Cox & Munk's (1954)
// measured slope for the same wind. Text by default, --json for scripts.
//
//   marea seastate --spectrum jonswap --wind 12 --fetch 100
//   marea seastate --spectrum tma --wind 15 --fetch 200 --depth 8 --json
//   marea seastate --spectrum pm --wind 10 --swell-height 1.5 --swell-period 13
//
// Exit status: 0 on success; CLI11's code for a malformed command line; 2
// for a value out of its physical range (the message names the flag).
#include <CLI/CLI.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "marea/spectrum.hpp"

namespace marea::app {
namespace {

struct SeastateOptions {
  SpectrumDesc desc;
  double min_wavelength_m = 0.01;  // shortest resolved wave for the slope integral
  bool json = false;
  std::string spectrum_name = "jonswap";
  std::string spreading_name = "donelan-banner";
};

// validate() names struct fields; tell the user which flag that is.
const char* flag_for_field(const std::string& message) {
  static const std::map<std::string, const char*> flags = {
      {"wind_speed_mps", "--wind"},
      {"wind_direction_deg", "--direction"},
      {"fetch_km", "--fetch"},
      {"depth_m", "--depth"},
      {"spreading_s", "--spreading-s"},
      {"jonswap_gamma", "--gamma"},
      {"phillips_amplitude", "--amplitude"},
      {"small_wave_cutoff_m", "--small-wave-cutoff"},
      {"against_wind_factor", "--against-wind"},
      {"swell.height_m", "--swell-height"},
      {"swell.period_s", "--swell-period"},
      {"swell.direction_deg", "--swell-direction"},
      {"swell.spreading_s", "--swell-spreading"},
      {"swell.peak_gamma", "--swell-gamma"},
  };
  const std::string field = message.substr(0, message.find(' '));
  const auto it = flags.find(field);
  return it == flags.end() ? nullptr : it->second;
}

void print_text(const SeastateOptions& o, const SeaState& s) {
  const SpectrumDesc& d = o.desc;
  std::printf("sea state: %s, U10 = %g m/s toward %g deg", to_string(d.type), d.wind_speed_mps, d.wind_direction_deg);
  if (d.type == SpectrumType::jonswap || d.type == SpectrumType::tma) std::printf(", fetch %g km", d.fetch_km);
  std::printf(", depth %g m", d.depth_m);
  if (d.type != SpectrumType::phillips) std::printf(", spreading %s", to_string(d.spreading));
  if (d.capillary) std::printf(", capillary");
  std::printf("\n");
  if (d.swell.enabled)
    std::printf("  swell: Hs %g m, Tp %g s, toward %g deg, cos-2s s = %g, gamma %g\n", d.swell.height_m,
                d.swell.period_s, d.swell.direction_deg, d.swell.spreading_s, d.swell.peak_gamma);
  std::printf("  Hs (4 sqrt m0)       %8.3f m\n", s.hs_m);
  std::printf("  Tp (peak period)     %8.3f s\n", s.peak_period_s);
  std::printf("  peak wavelength      %8.3f m\n", s.peak_wavelength_m);
  std::printf("  Tm01 (mean period)   %8.3f s\n", s.mean_period_s);
  std::printf("  mean-square slope    %8.4f  (waves longer than %g m; upwind %.4f, crosswind %.4f)\n",
              s.mean_square_slope, o.min_wavelength_m, s.mss_upwind, s.mss_crosswind);
  std::printf("  Cox-Munk 1954 mss    %8.4f  (clean sea, all wavelengths, +-0.004)\n",
              cox_munk_mean_square_slope(d.wind_speed_mps));
}

void print_json(const SeastateOptions& o, const SeaState& s) {
  const SpectrumDesc& d = o.desc;
  std::printf("{\n");
  std::printf("  \"spectrum\": \"%s\",\n", to_string(d.type));
  std::printf("  \"wind_speed_mps\": %.10g,\n", d.wind_speed_mps);
  std::printf("  \"wind_direction_deg\": %.10g,\n", d.wind_direction_deg);
  std::printf("  \"fetch_km\": %.10g,\n", d.fetch_km);
  std::printf("  \"depth_m\": %.10g,\n", d.depth_m);
  std::printf("  \"spreading\": \"%s\",\n", to_string(d.spreading));
  std::printf("  \"capillary\": %s,\n", d.capillary ? "true" : "false");
  std::printf("  \"swell\": %s,\n", d.swell.enabled ? "true" : "false");
  if (d.swell.enabled) {
    std::printf("  \"swell_height_m\": %.10g,\n", d.swell.height_m);
    std::printf("  \"swell_period_s\": %.10g,\n", d.swell.period_s);
    std::printf("  \"swell_direction_deg\": %.10g,\n", d.swell.direction_deg);
  }
  std::printf("  \"hs_m\": %.10g,\n", s.hs_m);
  std::printf("  \"peak_period_s\": %.10g,\n", s.peak_period_s);
  std::printf("  \"peak_wavelength_m\": %.10g,\n", s.peak_wavelength_m);
  std::printf("  \"mean_period_s\": %.10g,\n", s.mean_period_s);
  std::printf("  \"mean_square_slope\": %.10g,\n", s.mean_square_slope);
  std::printf("  \"mss_upwind\": %.10g,\n", s.mss_upwind);
  std::printf("  \"mss_crosswind\": %.10g,\n", s.mss_crosswind);
  std::printf("  \"min_wavelength_m\": %.10g,\n", o.min_wavelength_m);
  std::printf("  \"cox_munk_mss\": %.10g,\n", cox_munk_mean_square_slope(d.wind_speed_mps));
  std::printf("  \"m0_m2\": %.10g\n", s.m0_m2);
  std::printf("}\n");
}

}  // namespace

void register_seastate(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "seastate", "Print the sea state (Hs, Tp, Tm01, peak wavelength, mean-square slope) of a wave spectrum");
  auto o = std::make_shared<SeastateOptions>();
  SpectrumDesc& d = o->desc;

  // Names as strings, checked by CLI11 (its message lists the choices) and
  // mapped in the callback.
  cmd->add_option("--spectrum", o->spectrum_name, "phillips | pierson-moskowitz (pm) | jonswap | tma")
      ->check(CLI::IsMember({"phillips", "pierson-moskowitz", "pm", "jonswap", "tma"}, CLI::ignore_case))
      ->default_val("jonswap");
  cmd->add_option("--wind", d.wind_speed_mps, "wind speed 10 m above the sea U10, m/s [0, 75]")->default_val(10.0);
  cmd->add_option("--direction", d.wind_direction_deg, "direction the wind blows toward, deg from +x toward +z")
      ->default_val(0.0);
  cmd->add_option("--fetch", d.fetch_km, "fetch, km (0, 10000] (JONSWAP, TMA)")->default_val(100.0);
  cmd->add_option("--depth", d.depth_m, "water depth, m (0, 11000] (TMA and dispersion)")->default_val(1000.0);
  cmd->add_option("--spreading", o->spreading_name, "wind-sea spreading: cos2s | donelan-banner | hasselmann")
      ->check(CLI::IsMember({"cos2s", "donelan-banner", "hasselmann"}, CLI::ignore_case))
      ->default_val("donelan-banner");
  cmd->add_option("--spreading-s", d.spreading_s, "cos-2s exponent (--spreading cos2s), (0, 1000]")->default_val(10.0);
  cmd->add_option("--gamma", d.jonswap_gamma, "JONSWAP peak enhancement, [1, 20]")->default_val(3.3);
  cmd->add_option("--amplitude", d.phillips_amplitude, "Phillips A (dimensionless, F in m^4), [0, 1]")
      ->default_val(1e-3);
  cmd->add_option("--small-wave-cutoff", d.small_wave_cutoff_m, "Phillips l in exp(-k^2 l^2), m; 0 = 1e-3 V^2/g")
      ->default_val(0.0);
  cmd->add_option("--against-wind", d.against_wind_factor, "Phillips: energy kept against the wind, [0, 1]")
      ->default_val(0.07);
  cmd->add_flag("--capillary", d.capillary, "add surface tension to the dispersion relation");
  // Any swell flag turns the swell on; the others keep their defaults.
  const std::vector<CLI::Option*> swell_flags = {
      cmd->add_option("--swell-height", d.swell.height_m, "add a swell of this Hs, m [0, 30]")->default_val(1.0),
      cmd->add_option("--swell-period", d.swell.period_s, "swell peak period, s [2, 40]")->default_val(12.0),
      cmd->add_option("--swell-direction", d.swell.direction_deg, "swell direction of travel, deg")->default_val(30.0),
      cmd->add_option("--swell-spreading", d.swell.spreading_s, "swell cos-2s exponent, (0, 1000]")->default_val(40.0),
      cmd->add_option("--swell-gamma", d.swell.peak_gamma, "swell peak enhancement, [1, 20]")->default_val(7.0)};
  cmd->add_option("--min-wavelength", o->min_wavelength_m,
                  "shortest wave in the slope integral, m (k_max = 2 pi / this)")
      ->default_val(0.01);
  cmd->add_flag("--json", o->json, "print JSON instead of text");

  cmd->callback([o, swell_flags, &exit_code] {
    const std::map<std::string, SpectrumType> spectra = {{"phillips", SpectrumType::phillips},
                                                         {"pierson-moskowitz", SpectrumType::pierson_moskowitz},
                                                         {"pm", SpectrumType::pierson_moskowitz},
                                                         {"jonswap", SpectrumType::jonswap},
                                                         {"tma", SpectrumType::tma}};
    const std::map<std::string, Spreading> spreadings = {{"cos2s", Spreading::cos2s},
                                                         {"donelan-banner", Spreading::donelan_banner},
                                                         {"hasselmann", Spreading::hasselmann}};
    // IsMember has accepted the name in any case; look it up in lower case.
    const auto lower = [](std::string t) {
      for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return t;
    };
    o->desc.type = spectra.at(lower(o->spectrum_name));
    o->desc.spreading = spreadings.at(lower(o->spreading_name));
    for (const CLI::Option* flag : swell_flags)
      if (flag->count() > 0) o->desc.swell.enabled = true;
    if (const Result<void> ok = validate(o->desc); !ok) {
      const char* flag = flag_for_field(ok.error().message);
      std::fprintf(stderr, "marea seastate: %s: %s%s%s%s\n", ok.error().id.c_str(), ok.error().message.c_str(),
                   flag ? " (flag " : "", flag ? flag : "", flag ? ")" : "");
      exit_code = 2;
      return;
    }
    if (!(o->min_wavelength_m >= 1e-4 && o->min_wavelength_m <= 1e4)) {
      std::fprintf(stderr, "marea seastate: --min-wavelength = %g: must be in [1e-4, 1e4] m\n", o->min_wavelength_m);
      exit_code = 2;
      return;
    }
    const SeaState s = sea_state(o->desc, 2.0 * 3.14159265358979323846 / o->min_wavelength_m);
    if (o->json) {
      print_json(*o, s);
    } else {
      print_text(*o, s);
    }
    exit_code = 0;
  });
}

}  // namespace marea::app
