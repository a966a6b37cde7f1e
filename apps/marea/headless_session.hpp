// The headless half of `marea render`, shared by the lake and the ocean: a
// Logger to stderr, an EGL surfaceless context with KHR_debug routed to it,
// the shader library (embedded, optionally overridden from a directory), an
// offscreen RenderTarget, and writing that target to a PNG.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "marea/gl/program.hpp"
#include "marea/gl/render_target.hpp"
#include "marea/log.hpp"
#include "marea/output_file.hpp"
#include "marea/platform/headless_context.hpp"

namespace marea::app {

class HeadlessSession {
 public:
  struct Options {
    int width = 960, height = 540;
    std::string shader_dir;        // empty: embedded shaders only
    bool verbose = false;          // also print info and debug messages
    std::string_view always_show;  // an info message id printed even when not verbose
  };
  // Prints why and returns nullptr when no context or target can be made
  // (the caller exits 1).
  static std::unique_ptr<HeadlessSession> open(const Options& options);
  ~HeadlessSession();

  const Logger& log() const { return log_; }
  // Whether the library logged a warning or an error (a fallback) so far.
  bool warned() const { return *warned_; }
  const gl::ShaderLibrary& shaders() const { return shaders_; }
  // Binds the offscreen target for drawing (framebuffer + viewport).
  void bind_target() const { target_.bind(); }
  // Reads the target back (waits for the GPU) and writes it as PNG through
  // the atomic writer (png_output.hpp); logs why and returns false on failure.
  bool write_png(const std::string& path, const OutputOptions& options) const;

 private:
  HeadlessSession() = default;
  Logger log_;
  std::shared_ptr<bool> warned_;
  // Declared first, destroyed last: every GL object below needs it current.
  std::unique_ptr<platform::HeadlessContext> context_;
  std::shared_ptr<void> debug_;
  gl::ShaderLibrary shaders_;
  gl::RenderTarget target_;
};

}  // namespace marea::app
