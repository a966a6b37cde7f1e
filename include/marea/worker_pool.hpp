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
// Thread safety: parallel_for may be called from one thread at a time.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>

namespace marea {

class WorkerPool {
 public:
  // `threads` counts the calling thread too: 1 means run inline, 0 means
  // std::thread::hardware_concurrency().
  explicit WorkerPool(unsigned threads = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned size() const;

  // Splits [0, count) into contiguous chunks and runs body(begin, end) on
  // them concurrently; returns when all are done. The calling thread works
  // too. Deterministic partitioning: the same count and size give the same
  // chunks.
  void parallel_for(size_t count, const std::function<void(size_t begin, size_t end)>& body);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Runs body over [0, count) on `pool`, or inline when pool is nullptr.
void parallel_for(WorkerPool* pool, size_t count, const std::function<void(size_t begin, size_t end)>& body);

}  // namespace marea
