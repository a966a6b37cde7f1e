// gpu_timer.cpp -- GL_TIME_ELAPSED queries cycled over a few frames and read
// back only when available (marea/gl/gpu_timer.hpp).
#include "marea/gl/gpu_timer.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>

namespace marea::gl {

namespace {
double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

GpuStageTimers::GpuStageTimers(int stage_count, int frames_in_flight, bool cpu_clock)
    : cpu_clock_(cpu_clock), stage_count_(stage_count) {
  if (stage_count <= 0 || frames_in_flight <= 0) return;
  if (cpu_clock) {
    available_ = true;
    last_ms_.assign(static_cast<size_t>(stage_count), -1.0);
    cpu_ms_.assign(static_cast<size_t>(stage_count), -1.0);
    return;
  }
  // Timer queries are core since GL 3.3 (ARB_timer_query).
  available_ = epoxy_gl_version() >= 33 || epoxy_has_gl_extension("GL_ARB_timer_query");
  last_ms_.assign(static_cast<size_t>(stage_count), -1.0);
  if (!available_) return;
  frames_.resize(static_cast<size_t>(frames_in_flight));
  for (Frame& f : frames_) {
    std::vector<GLuint> ids(static_cast<size_t>(stage_count));
    glCreateQueries(GL_TIME_ELAPSED, stage_count, ids.data());
    for (GLuint id : ids) f.queries.emplace_back(id, GlObjectKind::query);
    f.used.assign(static_cast<size_t>(stage_count), false);
  }
}

void GpuStageTimers::begin(int stage) {
  if (!available_ || stage < 0 || stage >= stage_count_) return;
  end();
  if (cpu_clock_) {
    glFinish();  // earlier work is not this stage's
    cpu_start_s_ = now_s();
    running_ = stage;
    return;
  }
  Frame& f = frames_[current_];
  if (f.pending) return;  // still waiting for the GPU: skip timing this frame
  glBeginQuery(GL_TIME_ELAPSED, f.queries[static_cast<size_t>(stage)].id());
  f.used[static_cast<size_t>(stage)] = true;
  running_ = stage;
}

void GpuStageTimers::end() {
  if (!available_ || running_ < 0) return;
  if (cpu_clock_) {
    glFinish();
    double& ms = cpu_ms_[static_cast<size_t>(running_)];
    ms = std::max(ms, 0.0) + (now_s() - cpu_start_s_) * 1e3;
    running_ = -1;
    return;
  }
  glEndQuery(GL_TIME_ELAPSED);
  running_ = -1;
}

void GpuStageTimers::end_frame() {
  if (!available_) return;
  end();
  if (cpu_clock_) {
    for (size_t s = 0; s < cpu_ms_.size(); ++s) {
      last_ms_[s] = std::max(cpu_ms_[s], 0.0);
      cpu_ms_[s] = -1.0;
    }
    return;
  }
  Frame& cur = frames_[current_];
  bool any = false;
  for (bool u : cur.used) any = any || u;
  if (any) cur.pending = true;
  // Read every pending frame whose queries have all finished, oldest first
  // (frames_ is a ring; the oldest is the one after current_).
  for (size_t step = 1; step <= frames_.size(); ++step) {
    Frame& f = frames_[(current_ + step) % frames_.size()];
    if (!f.pending) continue;
    bool ready = true;
    for (size_t s = 0; s < f.queries.size() && ready; ++s) {
      if (!f.used[s]) continue;
      GLint available = 0;
      glGetQueryObjectiv(f.queries[s].id(), GL_QUERY_RESULT_AVAILABLE, &available);
      ready = available != 0;
    }
    if (!ready) continue;
    for (size_t s = 0; s < f.queries.size(); ++s) {
      if (f.used[s]) {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(f.queries[s].id(), GL_QUERY_RESULT, &ns);
        last_ms_[s] = static_cast<double>(ns) * 1e-6;
      } else {
        last_ms_[s] = 0.0;
      }
      f.used[s] = false;
    }
    f.pending = false;
  }
  current_ = (current_ + 1) % frames_.size();
}

double GpuStageTimers::ms(int stage) const {
  if (stage < 0 || stage >= stage_count_) return -1.0;
  return last_ms_[static_cast<size_t>(stage)];
}

}  // namespace marea::gl
