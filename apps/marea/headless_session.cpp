#include "headless_session.hpp"

#include <cstdio>
#include <vector>

#include "marea/platform/gl_debug.hpp"
#include "png_output.hpp"

namespace marea::app {

std::unique_ptr<HeadlessSession> HeadlessSession::open(const Options& options) {
  std::unique_ptr<HeadlessSession> s(new HeadlessSession());
  // Everything the library says goes to stderr; info and debug only with
  // --verbose (or the one id the caller always wants to see).
  const bool verbose = options.verbose;
  const std::string always(options.always_show);
  s->warned_ = std::make_shared<bool>(false);
  s->log_ = Logger([verbose, always, warned = s->warned_](const LogMessage& m) {
    if (m.level >= LogLevel::warning) *warned = true;
    if (!verbose && m.level <= LogLevel::info && !(m.level == LogLevel::info && !always.empty() && m.id == always))
      return;
    std::fprintf(stderr, "[%s] %.*s: %.*s\n", to_string(m.level), static_cast<int>(m.id.size()), m.id.data(),
                 static_cast<int>(m.text.size()), m.text.data());
  });
  auto ctx = platform::HeadlessContext::create(s->log_);
  if (!ctx) {
    std::fprintf(stderr, "marea render: no headless OpenGL 4.5 context: %s\n", ctx.error().message.c_str());
    return nullptr;
  }
  s->context_ = std::move(*ctx);
  s->debug_ = platform::install_gl_debug_output(s->log_);
  std::printf("marea render: GL renderer %s, %s\n", s->context_->renderer().c_str(), s->context_->version().c_str());
  s->shaders_ = gl::ShaderLibrary(s->log_);
  if (!options.shader_dir.empty()) s->shaders_.set_override_dir(options.shader_dir);
  auto target = gl::RenderTarget::create(options.width, options.height, s->log_);
  if (!target) {
    std::fprintf(stderr, "marea render: %s\n", target.error().message.c_str());
    return nullptr;
  }
  s->target_ = std::move(*target);
  return s;
}

HeadlessSession::~HeadlessSession() {
  // GL objects go while the context is still current.
  target_ = gl::RenderTarget();
}

bool HeadlessSession::write_png(const std::string& path, const OutputOptions& options) const {
  const std::vector<uint8_t> pixels = target_.read_rgba8();
  return write_png_file(path, target_.width(), target_.height(), pixels, /*bottom_up=*/false, options, log_);
}

}  // namespace marea::app
