// marea/worker_pool.hpp -- a small, caller-sized pool of worker threads for
// data-parallel loops (FFT rows, spectrum evolution, batch queries).
//
// What it does NOT do: no task graph, no futures, no global pool. Whoever
// owns the pool decides its size; passing nullptr where a pool is accepted
// runs the loop on the calling thread.
//
// Usage:
//   marea::WorkerPool pool(2);                  // 2 threads in all
//   pool.parallel_for(rows, [&](size_t begin, size_t end) { ... });
//
// How a loop is split: into c = min(size(), count) chunks, chunk i being
// [i * count / c, (i + 1) * count / c) -- contiguous, sizes differing by at
// most one, the same for the same count and size (so results never depend
// on scheduling). The caller runs chunk 0, worker i chunk i.
//
// After a loop each thread watches for the next one (or the caller for
// the workers' chunks) for up to 100 us, yielding its core to any thread
// that waits for one, and then sleeps on a condition variable: a step's
// loops, microseconds apart, skip the wake-up, and an idle pool does not
// spin. The threads live as long as the pool.
//
// Errors: an exception thrown by `body` in any chunk is rethrown to the
// caller of parallel_for after all chunks have finished (the caller's own
// chunk's first, else the first worker's); the pool stays usable.
//
// Thread safety: parallel_for may be called from one thread at a time, and
// is not reentrant: `body` must not call parallel_for on the same pool.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace marea {

namespace detail {
struct WorkerPoolState;  // src/sim/worker_pool.cpp
}  // namespace detail

class WorkerPool {
 public:
  // `threads` counts the calling thread too: 1 means run inline, 0 means
  // std::thread::hardware_concurrency().
  explicit WorkerPool(unsigned threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned size() const;

  // Splits [0, count) into contiguous chunks (see above) and runs
  // body(begin, end) on them concurrently; returns when all are done. The
  // calling thread works too. count == 0 calls nothing.
  void parallel_for(size_t count, const std::function<void(size_t begin, size_t end)>& body);

 private:
  std::unique_ptr<detail::WorkerPoolState> impl_;
};

// Runs body over [0, count) on `pool`, or inline when pool is nullptr.
void parallel_for(WorkerPool* pool, size_t count, const std::function<void(size_t begin, size_t end)>& body);

}  // namespace marea
