// marea/gl/gpu_timer.hpp -- non-blocking GPU timings of a frame's stages
// with GL_TIME_ELAPSED queries (GL 3.3 / ARB_timer_query).
//
// What it does NOT do: it never waits for the GPU. A query's result is read
// only once GL_QUERY_RESULT_AVAILABLE says so, frames later; until then the
// last known value stays. No nesting: one stage at a time (a GL rule for
// GL_TIME_ELAPSED).
//
// Software renderers: Mesa's llvmpipe runs compute dispatches on the CPU
// outside what its GL_TIME_ELAPSED queries measure (they read ~1 ns for a
// compute stage, and nonsense around glGenerateMipmap; measured, see
// docs/ocean_gpu.md). With cpu_clock = true the timers instead call
// glFinish() around each stage and read the CPU's steady clock: exact there,
// since the "GPU" is the CPU, but blocking -- never use it on real GPUs.
//
// Usage (GL thread):
//   auto timers = marea::gl::GpuStageTimers(3);   // 3 stages
//   timers.begin(0); dispatch_a(); timers.end();
//   timers.begin(1); dispatch_b(); timers.end();
//   timers.end_frame();                            // collects finished frames
//   double a_ms = timers.ms(0);                    // < 0 until a result arrived
//
// Thread safety: GL thread only.
#pragma once

#include <cstddef>
#include <vector>

#include "marea/gl/gl_object.hpp"

namespace marea::gl {

class GpuStageTimers {
 public:
  // `frames_in_flight` query sets are cycled (a frame's queries are reused
  // only after that many end_frame() calls). With no timer-query support
  // (GL < 3.3 without the extension), available() is false and every call
  // is a no-op.
  // cpu_clock: time stages with glFinish() and the CPU clock (see above).
  explicit GpuStageTimers(int stage_count = 0, int frames_in_flight = 4, bool cpu_clock = false);
  GpuStageTimers(GpuStageTimers&&) noexcept = default;
  GpuStageTimers& operator=(GpuStageTimers&&) noexcept = default;

  bool available() const { return available_; }
  bool cpu_clock() const { return cpu_clock_; }
  int stage_count() const { return stage_count_; }

  // Starts timing stage `stage` of the current frame (ends a running one).
  void begin(int stage);
  // Ends the running stage (no-op when none runs).
  void end();
  // Marks the end of a frame: reads every older frame whose results are
  // available (without waiting) and advances to the next query set.
  void end_frame();
  // The most recent measured GPU time of `stage`, milliseconds; -1 until
  // one is known. A stage not begun in a frame reads 0 for that frame.
  double ms(int stage) const;

 private:
  struct Frame {
    std::vector<GlObject> queries;  // one per stage
    std::vector<bool> used;         // began in this frame
    bool pending = false;           // issued, results not read yet
  };
  bool available_ = false;
  bool cpu_clock_ = false;
  double cpu_start_s_ = 0;      // cpu_clock: when the running stage began
  std::vector<double> cpu_ms_;  // cpu_clock: this frame's stage times
  int stage_count_ = 0;
  int running_ = -1;
  std::size_t current_ = 0;
  std::vector<Frame> frames_;
  std::vector<double> last_ms_;
};

}  // namespace marea::gl
