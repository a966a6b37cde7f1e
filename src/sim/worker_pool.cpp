// Worker pool: persistent threads that sleep on a condition variable between
// loops (no busy spinning when idle) and split each loop into the same
// contiguous chunks every time, so results never depend on scheduling.
#include "marea/worker_pool.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace marea {

struct detail::WorkerPoolState {
  unsigned size = 1;  // threads in all, the caller included
  std::vector<std::thread> threads;

  std::mutex mutex;
  std::condition_variable work_ready;  // workers wait here for a new loop
  std::condition_variable work_done;   // the caller waits here for the end
  // State of the loop in flight, guarded by `mutex`.
  const std::function<void(size_t, size_t)>* body = nullptr;
  size_t count = 0;
  unsigned chunks = 0;           // chunks of this loop (<= size)
  unsigned long generation = 0;  // bumped once per loop
  unsigned pending = 0;          // worker chunks not finished yet
  bool stopping = false;
  std::exception_ptr error;  // first exception thrown by a worker's chunk

  // Chunk i of `chunks` over [0, count): contiguous, sizes differ by <= 1.
  static void chunk_range(size_t count, unsigned chunks, unsigned i, size_t* begin, size_t* end) {
    *begin = count * i / chunks;
    *end = count * (i + 1) / chunks;
  }

  void worker_main(unsigned index) {
    unsigned long seen = 0;
    for (;;) {
      const std::function<void(size_t, size_t)>* job = nullptr;
      size_t job_count = 0;
      unsigned job_chunks = 0;
      {
        std::unique_lock lock(mutex);
        work_ready.wait(lock, [&] { return stopping || generation != seen; });
        if (stopping) return;
        seen = generation;
        job = body;
        job_count = count;
        job_chunks = chunks;
      }
      // Worker `index` (1..size-1) owns chunk `index`; chunk 0 is the caller's.
      if (index < job_chunks) {
        size_t begin = 0, end = 0;
        chunk_range(job_count, job_chunks, index, &begin, &end);
        std::exception_ptr caught;
        try {
          (*job)(begin, end);
        } catch (...) {
          caught = std::current_exception();
        }
        std::lock_guard lock(mutex);
        if (caught && !error) error = caught;
        if (--pending == 0) work_done.notify_one();
      }
    }
  }
};

WorkerPool::WorkerPool(unsigned threads) : impl_(std::make_unique<detail::WorkerPoolState>()) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  impl_->size = threads;
  impl_->threads.reserve(threads - 1);
  for (unsigned i = 1; i < threads; ++i) impl_->threads.emplace_back([this, i] { impl_->worker_main(i); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->work_ready.notify_all();
  for (auto& t : impl_->threads) t.join();
}

unsigned WorkerPool::size() const { return impl_->size; }

void WorkerPool::parallel_for(size_t count, const std::function<void(size_t begin, size_t end)>& body) {
  if (count == 0) return;
  // Never more chunks than items: a chunk is at least one item.
  const unsigned chunks = static_cast<unsigned>(std::min<size_t>(impl_->size, count));
  if (chunks == 1) {
    body(0, count);
    return;
  }
  {
    std::lock_guard lock(impl_->mutex);
    impl_->body = &body;
    impl_->count = count;
    impl_->chunks = chunks;
    impl_->pending = chunks - 1;
    impl_->error = nullptr;
    ++impl_->generation;
  }
  impl_->work_ready.notify_all();

  // The caller runs chunk 0 while the workers run theirs.
  size_t begin = 0, end = 0;
  detail::WorkerPoolState::chunk_range(count, chunks, 0, &begin, &end);
  std::exception_ptr caught;
  try {
    body(begin, end);
  } catch (...) {
    caught = std::current_exception();
  }

  std::unique_lock lock(impl_->mutex);
  impl_->work_done.wait(lock, [&] { return impl_->pending == 0; });
  impl_->body = nullptr;
  if (!caught) caught = impl_->error;
  impl_->error = nullptr;
  lock.unlock();
  if (caught) std::rethrow_exception(caught);
}

void parallel_for(WorkerPool* pool, size_t count, const std::function<void(size_t begin, size_t end)>& body) {
  if (pool) {
    pool->parallel_for(count, body);
  } else if (count > 0) {
    body(0, count);
  }
}

}  // namespace marea
