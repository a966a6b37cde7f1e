// ocean_simulation_path.cpp -- the capability ladder of OceanSimulation
// (marea/gl/ocean_simulation.hpp): what the context offers and which path
// follows from it.
#include <algorithm>
#include <cctype>

#include "ocean_simulation_impl.hpp"

namespace marea::gl {

const char* to_string(OceanSimPath path) {
  switch (path) {
    case OceanSimPath::automatic:
      return "automatic";
    case OceanSimPath::gpu_compute:
      return "gpu_compute";
    case OceanSimPath::cpu_upload:
      return "cpu_upload";
    case OceanSimPath::flat:
      return "flat";
  }
  return "?";
}

namespace detail {

bool is_software_renderer(const std::string& renderer) {
  std::string r = renderer;
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  for (const char* name :
       {"llvmpipe", "softpipe", "swrast", "swr ", "software rasterizer", "software renderer", "microsoft basic render"})
    if (r.find(name) != std::string::npos) return true;
  return false;
}

SimCaps query_sim_caps() {
  SimCaps caps;
  caps.gl_version = epoxy_gl_version();
  // Compute shaders with image load/store (GL 4.3 core, or the extensions
  // over 4.2).
  caps.compute = caps.gl_version >= 43 || (caps.gl_version >= 42 && epoxy_has_gl_extension("GL_ARB_compute_shader") &&
                                           epoxy_has_gl_extension("GL_ARB_shader_image_load_store"));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  caps.renderer = renderer ? renderer : "";
  caps.software = is_software_renderer(caps.renderer);
  return caps;
}

PathChoice choose_sim_path(OceanSimPath requested, const SimCaps& caps, bool ocean_ok, const std::string& ocean_error) {
  // Without the CPU core there is no spectrum to upload and nothing to
  // simulate: only the flat sea is left.
  if (!ocean_ok) {
    return {OceanSimPath::flat, "the ocean description is invalid (" + ocean_error + ")",
            requested != OceanSimPath::automatic && requested != OceanSimPath::flat};
  }
  const std::string gl = "GL " + std::to_string(caps.gl_version / 10) + "." + std::to_string(caps.gl_version % 10);
  switch (requested) {
    case OceanSimPath::flat:
      return {OceanSimPath::flat, "requested", false};
    case OceanSimPath::cpu_upload:
      return {OceanSimPath::cpu_upload, "requested", false};
    case OceanSimPath::gpu_compute:
      if (caps.compute) return {OceanSimPath::gpu_compute, "requested", false};
      return {OceanSimPath::cpu_upload, "gpu_compute requested but " + gl + " has no compute shaders (needs 4.3)",
              true};
    case OceanSimPath::automatic:
      break;
  }
  if (!caps.compute) return {OceanSimPath::cpu_upload, gl + " has no compute shaders (needs 4.3)", false};
  if (caps.software)
    return {OceanSimPath::cpu_upload,
            "software renderer '" + caps.renderer + "': the CPU core is faster than compute shaders there", false};
  return {OceanSimPath::gpu_compute, "compute shaders available on '" + caps.renderer + "'", false};
}

}  // namespace detail
}  // namespace marea::gl
