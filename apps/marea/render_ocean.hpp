// `marea render --scene ocean`: a headless render of the open ocean to a
// PNG. cmd_render.cpp parses the command line and calls render_ocean().
// Deterministic: the same arguments give the same image on the same machine
// (the simulation is spun up from t - 4 s to t in fixed 0.25 s steps so the
// foam has built up, whatever the machine's speed).
#pragma once

#include <glm/vec3.hpp>

#include "marea/bodies.hpp"
#include "marea/gusts.hpp"
#include "marea/ocean.hpp"
#include "marea/output_file.hpp"
#include "marea/sky_model.hpp"
#include "marea/spray.hpp"
#include "marea/waves.hpp"
#include "render_outputs.hpp"

#include <span>

#include <optional>
#include <string>

namespace marea::app {

struct OceanRenderArgs {
  std::string preset = "beaufort6";  // calm, beaufort4, beaufort6, beaufort8 (or b6, 6)
  std::string time_of_day = "noon";  // sunrise, noon, sunset, overcast
  std::string out = "ocean.png";
  int width = 960, height = 540;  // 16..8192
  double time_s = 20.0;           // simulation time, s
  // Overrides of the time-of-day preset (unset = the preset's).
  std::optional<float> sun_elevation_deg, sun_azimuth_deg, turbidity, exposure, overcast;
  std::string fresnel = "schlick";  // schlick, exact
  bool dispersion = false;          // refraction per RGB channel (OceanRenderSettings::dispersion)
  SkyKind sky = SkyKind::physical;  // the clear-sky model (OceanRenderSettings::sky)
  std::optional<float> water_turbidity;  // 0..10 (marea/water_optics.hpp); unset: OceanRenderSettings' default
  // A sea no deeper than 30 m (--depth) has a sand bed at that depth, lit by
  // the surface's caustics unless caustics is false (--caustics off).
  bool caustics = true;
  // Camera: default 10 m above the sea looking 30 degrees beside the sun.
  std::optional<glm::vec3> camera;   // position, m
  std::optional<glm::vec3> look_at;  // point looked at, m
  std::optional<float> yaw_deg, pitch_deg;
  float fov_deg = 55.0f;
  // Simulation.
  int resolution = 256;  // texels per cascade side
  int cascades = 4;
  unsigned long long seed = 7;
  std::string sim_path = "auto";  // auto, gpu, cpu, flat
  int mesh_half_cells = 32;       // LOD ring size M (OceanMeshDesc::ring_half_cells)
  std::string shaders;            // override directory
  bool wireframe = false;
  // --reflection planar: the planar technique (marea/gl/planar_reflection.hpp)
  // at this resolution scale; 0 = the built-in reflection.
  float planar_scale = 0.0f;
  bool verbose = false;
  bool strict = false;           // exit 4 when the library warned or fell back
  OutputOptions output = {};     // how `out` is written (marea/output_file.hpp)
  RenderOutputs outputs = {};    // --aov and --hdr: float EXRs beside `out` (render_outputs.hpp)
  // --scenario: the dynamic waves drawn on the sea (null: none), the
  // scenario's own spectrum instead of the preset's (foam as the preset's),
  // and the scenario's name for the summary line.
  const WaveField* waves = nullptr;
  std::span<const float> foam = {};    // the flow's foam on the waves' texels (WaveLayer::upload)
  const GustField* gusts = nullptr;    // the scenario's gusts, drawn over the waves' window and around
  const BodyWorld* bodies = nullptr;   // the scenario's floating bodies, drawn (and reflected)
  const Spray* spray = nullptr;        // their splashes' droplets in flight (drawn with them)
  std::optional<OceanDesc> ocean = {};  // the scenario's sea (scenario_ocean_desc) instead of the preset's
  std::string scenario = {};
  std::string sea_label = {};  // the summary's "preset" when a scenario chose the sea
};

// Renders and writes the PNG; returns the process exit code (0 ok, 1 no GL
// context, 2 bad arguments, 3 output not written, 4 --strict and a
// fallback), printing what it did or why not.
int render_ocean(const OceanRenderArgs& args);

}  // namespace marea::app
