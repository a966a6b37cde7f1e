// marea view -- the interactive viewer: a GLFW window, a free camera, a Dear
// ImGui panel with the lake's and sky's parameters, frame timings, shader
// hot reload and screenshots (F12 or the panel's button).
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <stb/stb_image_write.h>

#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app_log.hpp"
#include "commands.hpp"
#include "fly_camera.hpp"
#include "marea/gl/program.hpp"
#include "marea/gl/renderer.hpp"
#include "marea/gl/texture.hpp"
#include "platform/gl_debug.hpp"
#include "platform/window.hpp"

namespace marea::app {
namespace {

struct ViewOptions {
  std::string scene = "lake";
  std::string size = "1280x720";
  std::string env;
  std::string shader_dir;
  std::string screenshot;  // written after the last frame when --frames is given
  int frames = 0;          // 0 = run until the window closes
};

bool parse_size(const std::string& text, int& w, int& h) {
  char x = 0;
  char extra = 0;
  return std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) == 3 && (x == 'x' || x == 'X') && w > 0 &&
         h > 0 && w <= 16384 && h <= 16384;
}

// Reads the default framebuffer's back buffer (before the UI is drawn) and
// writes it as PNG, top row first.
bool write_screenshot(const std::string& path, int width, int height, const Logger& log) {
  std::vector<unsigned char> rgba(static_cast<size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  stbi_flip_vertically_on_write(1);
  const bool ok = stbi_write_png(path.c_str(), width, height, 4, rgba.data(), width * 4) != 0;
  stbi_flip_vertically_on_write(0);
  if (ok) log.info("view.screenshot", "wrote " + path);
  else log.error("view.screenshot_failed", "cannot write screenshot " + path);
  return ok;
}

std::string screenshot_name() {
  for (int i = 0; i < 10000; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "marea-%04d.png", i);
    if (!std::filesystem::exists(name)) return name;
  }
  return "marea-screenshot.png";
}

template <class E>
bool combo(const char* label, E& value, const std::vector<std::pair<E, const char*>>& items) {
  int current = 0;
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].first == value) current = static_cast<int>(i);
  bool changed = false;
  if (ImGui::BeginCombo(label, items[static_cast<size_t>(current)].second)) {
    for (size_t i = 0; i < items.size(); ++i) {
      if (ImGui::Selectable(items[i].second, static_cast<int>(i) == current)) {
        value = items[i].first;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

struct FrameTimes {
  std::array<float, 120> frame_ms{};
  std::array<float, 120> render_cpu_ms{};
  size_t next = 0;
  void push(float frame, float cpu) {
    frame_ms[next] = frame;
    render_cpu_ms[next] = cpu;
    next = (next + 1) % frame_ms.size();
  }
  float mean_frame_ms() const {
    float s = 0;
    for (float v : frame_ms) s += v;
    return s / static_cast<float>(frame_ms.size());
  }
};

int run_view(const ViewOptions& options) {
  AppLog app_log;
  const Logger log = app_log.logger();
  if (options.scene != "lake") {
    std::fprintf(stderr, "marea view: unknown scene '%s' (available: lake)\n", options.scene.c_str());
    return 2;
  }
  int width = 0, height = 0;
  if (!parse_size(options.size, width, height)) {
    std::fprintf(stderr, "marea view: --size '%s' is not WIDTHxHEIGHT with both in 1..16384\n", options.size.c_str());
    return 2;
  }
  auto window = platform::Window::create(width, height, "marea - lake", log);
  if (!window) {
    std::fprintf(stderr, "marea view: %s\n  (no display? 'marea render' renders headless)\n",
                 window.error().message.c_str());
    return 1;
  }
  GLFWwindow* handle = (*window)->handle();
  auto gl_debug = platform::install_gl_debug_output(log);

  // Shaders: embedded, overridden by a directory when one is given or when
  // the source tree's shaders/ exists (so edits hot-reload while developing).
  gl::ShaderLibrary shaders(log);
  std::string shader_dir = options.shader_dir;
#ifdef MAREA_SOURCE_SHADER_DIR
  if (shader_dir.empty() && std::filesystem::is_directory(MAREA_SOURCE_SHADER_DIR)) shader_dir = MAREA_SOURCE_SHADER_DIR;
#endif
  if (!shader_dir.empty()) {
    shaders.set_override_dir(shader_dir);
    log.info("view.shader_dir", "shaders hot-reload from " + shader_dir);
  }

  gl::LakeRenderer lake(shaders, log);
  if (!options.env.empty()) {
    if (!lake.set_environment(gl::Texture::load_environment(options.env, log)))
      log.warning("view.env_fallback", "environment '" + options.env + "' not usable; using the procedural sky");
  }

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the working directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(handle, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");

  gl::Camera camera = gl::Camera::look_at({0.0f, 3.0f, 95.0f}, {0.0f, 1.0f, 0.0f});
  gl::LakeSettings settings;
  FlyController fly;
  FrameTimes times;
  const auto* gl_renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string renderer_name = gl_renderer ? gl_renderer : "?";
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  double sim_time = 0, reload_timer = 0;
  float time_scale = 1.0f;
  bool paused = false, show_log = false, want_screenshot = false, f12_was_down = false;
  int frame = 0;

  while (!(*window)->should_close()) {
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (!paused) sim_time += dt * static_cast<double>(time_scale);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    fly.update(handle, dt, io.WantCaptureKeyboard, io.WantCaptureMouse, camera);
    if (!io.WantCaptureMouse && io.MouseWheel != 0.0f) fly.on_scroll(io.MouseWheel);
    const bool f12 = glfwGetKey(handle, GLFW_KEY_F12) == GLFW_PRESS;
    if (f12 && !f12_was_down) want_screenshot = true;
    f12_was_down = f12;

    // Hot reload: poll the shader files a few times a second.
    reload_timer += dt;
    if (reload_timer > 0.25) {
      reload_timer = 0;
      if (lake.reload_shaders_if_changed()) log.info("view.shaders_reloaded", "shaders rebuilt");
    }

    int fb_w = 0, fb_h = 0;
    (*window)->framebuffer_size(fb_w, fb_h);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w, fb_h);
    gl::FrameStats stats{};
    if (fb_w > 0 && fb_h > 0) stats = lake.render(camera, settings, sim_time, fb_w, fb_h);
    times.push(static_cast<float>(dt * 1000.0), static_cast<float>(stats.cpu_ms));

    const bool last_frame = options.frames > 0 && frame + 1 >= options.frames;
    if (want_screenshot || (last_frame && !options.screenshot.empty())) {
      write_screenshot(last_frame && !options.screenshot.empty() ? options.screenshot : screenshot_name(), fb_w,
                       fb_h, log);
      want_screenshot = false;
    }

    // The panel.
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(340, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("marea");
    ImGui::Text("%s", renderer_name.c_str());
    const double mean_ms = static_cast<double>(times.mean_frame_ms());
    ImGui::Text("frame %.2f ms (%.0f fps), render CPU %.2f ms", mean_ms, 1000.0 / std::max(0.001, mean_ms),
                stats.cpu_ms);
    ImGui::PlotLines("frame ms", times.frame_ms.data(), static_cast<int>(times.frame_ms.size()),
                     static_cast<int>(times.next), nullptr, 0.0f, 50.0f, ImVec2(0, 40));
    ImGui::Text("shaders: %s", lake.shaders_ok() ? "ok" : "FALLBACK in use (see log)");
    if (ImGui::CollapsingHeader("Sun and sky", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::SliderFloat("elevation (deg)", &settings.sun_elevation_deg, -10.0f, 90.0f);
      ImGui::SliderFloat("azimuth (deg)", &settings.sun_azimuth_deg, 0.0f, 360.0f);
      ImGui::SliderFloat("turbidity", &settings.turbidity, 1.7f, 10.0f);
      ImGui::SliderFloat("exposure", &settings.exposure, 0.05f, 8.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
      if (lake.has_user_environment()) {
        ImGui::Text("environment: %s", options.env.c_str());
        if (ImGui::Button("use procedural sky")) lake.clear_environment();
      }
    }
    if (ImGui::CollapsingHeader("Water", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::SliderFloat("IOR n2/n1", &settings.ior, 1.0f, 2.0f, "%.3f");
      combo("Fresnel", settings.fresnel,
            {{gl::FresnelModel::schlick, "Schlick"}, {gl::FresnelModel::exact, "exact dielectric"}});
      ImGui::SliderFloat("ripple strength", &settings.ripple_strength, 0.0f, 4.0f);
      ImGui::SliderFloat("clarity (m)", &settings.water_clarity_m, 0.1f, 50.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
    }
    if (ImGui::CollapsingHeader("Reflection", ImGuiTreeNodeFlags_DefaultOpen)) {
      combo("technique", settings.reflection,
            {{gl::ReflectionMode::dynamic_cubemap, "dynamic cube map (scene)"},
             {gl::ReflectionMode::static_environment, "static environment (sky)"}});
      ImGui::SliderInt("update every N frames", &settings.reflection_update_every, 1, 120);
      ImGui::Text("reflection updated this frame: %s", stats.reflection_updated ? "yes" : "no");
    }
    if (ImGui::CollapsingHeader("Time and camera")) {
      ImGui::Checkbox("pause", &paused);
      ImGui::SliderFloat("time scale", &time_scale, 0.0f, 4.0f);
      ImGui::Text("t = %.2f s", sim_time);
      ImGui::Text("camera (%.1f, %.1f, %.1f) m, speed %.1f m/s", static_cast<double>(camera.position.x),
                  static_cast<double>(camera.position.y), static_cast<double>(camera.position.z),
                  static_cast<double>(fly.speed_mps));
      ImGui::SliderFloat("fov (deg)", &camera.fov_y_deg, 20.0f, 100.0f);
      ImGui::TextUnformatted("WASD move, Q/E down/up, Shift fast,\nright-drag look, wheel speed, F12 screenshot");
    }
    if (ImGui::Button("screenshot (F12)")) want_screenshot = true;
    ImGui::SameLine();
    ImGui::Checkbox("log", &show_log);
    ImGui::End();
    if (show_log) {
      ImGui::Begin("log", &show_log);
      for (const auto& line : app_log.lines()) ImGui::TextWrapped("[%s] %s", to_string(line.level), line.text.c_str());
      ImGui::End();
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    (*window)->swap_and_poll();
    ++frame;
    if (options.frames > 0 && frame >= options.frames) break;
  }

  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  return 0;
}

}  // namespace

void register_view(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* cmd = root.add_subcommand("view", "Open the interactive viewer (needs a display)");
  cmd->add_option("--scene", options->scene, "Scene to show: lake")->capture_default_str();
  cmd->add_option("--size", options->size, "Window size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--env", options->env,
                  "Environment replacing the procedural sky: an equirectangular panorama (HDR/PNG/JPG...) or a "
                  "folder of six faces px nx py ny pz nz");
  cmd->add_option("--shaders", options->shader_dir, "Shader directory overriding the embedded shaders (hot reload)");
  cmd->add_option("--frames", options->frames, "Quit after N frames (0 = run until closed)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--screenshot", options->screenshot, "With --frames: write the last frame to this PNG");
  cmd->callback([options, &exit_code] { exit_code = run_view(*options); });
}

}  // namespace marea::app
