// Worker pool: persistent threads that split each loop into the same
// contiguous chunks every time, so results never depend on scheduling.
//
// Waking a thread through a condition variable costs tens of microseconds
// on a virtual machine (measured: a 256^2 FFT of 85 us took 153 us on two
// threads, two loops of ~40 us of work each), more than many of the loops
// of a simulation step hold. So both sides first spin for a short while:
// a worker that finished a loop watches for the next one for up to
// kSpinUs before it sleeps on the condition variable (a step's loops come
// microseconds apart), and the caller watches for the workers' chunks the
// same way before it sleeps. Spinning is bounded: an idle pool sleeps.
//
// The handshake, without the mutex on the fast path: the caller publishes
// the loop (body, count, chunks) and then bumps the atomic `generation`;
// a worker that sees a new generation reads the loop, runs its chunk (or
// none) and decrements `pending`. Every worker acknowledges every loop,
// chunk or not, so no worker can still be reading a loop when the caller,
// having seen pending reach 0, publishes the next. Sleeping uses the
// Dekker pattern on sequentially consistent atomics: the sleeper counts
// itself in `sleepers` and re-checks the condition under the mutex; the
// waker changes the condition first and then, if anyone counts as asleep,
// notifies under the mutex. Either the sleeper sees the change or the
// waker sees the sleeper.
#include "marea/worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
#include <immintrin.h>
#endif

namespace marea {
namespace {

// How long a thread spins for the other side before it sleeps, us.
constexpr double kSpinUs = 100.0;

void cpu_relax() {
#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
  _mm_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// Spins until done() holds or kSpinUs have passed; returns done().
template <class Done>
bool spin_until(Done&& done) {
  using clock = std::chrono::steady_clock;
  const auto deadline = clock::now() + std::chrono::duration<double, std::micro>(kSpinUs);
  for (;;) {
    for (int k = 0; k < 32; ++k) {
      if (done()) return true;
      cpu_relax();
    }
    if (clock::now() >= deadline) return done();
    // Let another thread have this core if one waits for it (on a machine
    // with more threads than cores the one we wait for may be that one);
    // on an idle core this returns at once.
    std::this_thread::yield();
  }
}

}  // namespace

struct detail::WorkerPoolState {
  unsigned size = 1;  // threads in all, the caller included
  std::vector<std::thread> threads;

  // The loop in flight: written by the caller before it bumps `generation`,
  // read by the workers after they see the new generation.
  const std::function<void(size_t, size_t)>* body = nullptr;
  size_t count = 0;
  unsigned chunks = 0;  // chunks of this loop (<= size)

  std::atomic<unsigned long> generation{0};  // bumped once per loop
  std::atomic<unsigned> pending{0};          // workers that have not finished this loop
  std::atomic<bool> stopping{false};
  std::atomic<unsigned> sleepers{0};         // workers asleep (or about to be) on work_ready
  std::atomic<bool> caller_asleep{false};    // the caller asleep (or about to be) on work_done

  std::mutex mutex;
  std::condition_variable work_ready;  // workers sleep here for a new loop
  std::condition_variable work_done;   // the caller sleeps here for the end
  std::exception_ptr error;            // first exception thrown by a worker's chunk, under `mutex`

  // Chunk i of `chunks` over [0, count): contiguous, sizes differ by <= 1.
  static void chunk_range(size_t count, unsigned chunks, unsigned i, size_t* begin, size_t* end) {
    *begin = count * i / chunks;
    *end = count * (i + 1) / chunks;
  }

  void worker_main(unsigned index) {
    unsigned long seen = 0;
    for (;;) {
      const auto ready = [&] { return stopping.load() || generation.load() != seen; };
      if (!spin_until(ready)) {
        std::unique_lock lock(mutex);
        sleepers.fetch_add(1);
        work_ready.wait(lock, ready);
        sleepers.fetch_sub(1);
      }
      if (stopping.load()) return;
      seen = generation.load();
      // Worker `index` (1..size-1) owns chunk `index`; chunk 0 is the caller's.
      if (index < chunks) {
        size_t begin = 0, end = 0;
        chunk_range(count, chunks, index, &begin, &end);
        try {
          (*body)(begin, end);
        } catch (...) {
          std::lock_guard lock(mutex);
          if (!error) error = std::current_exception();
        }
      }
      if (pending.fetch_sub(1) == 1 && caller_asleep.load()) {
        std::lock_guard lock(mutex);
        work_done.notify_one();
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
  impl_->stopping.store(true);
  {
    std::lock_guard lock(impl_->mutex);
    impl_->work_ready.notify_all();
  }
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
  detail::WorkerPoolState& m = *impl_;
  // Publish the loop, then wake whoever sleeps.
  m.body = &body;
  m.count = count;
  m.chunks = chunks;
  m.pending.store(m.size - 1);
  m.generation.fetch_add(1);
  if (m.sleepers.load() > 0) {
    std::lock_guard lock(m.mutex);
    m.work_ready.notify_all();
  }

  // The caller runs chunk 0 while the workers run theirs.
  size_t begin = 0, end = 0;
  detail::WorkerPoolState::chunk_range(count, chunks, 0, &begin, &end);
  std::exception_ptr caught;
  try {
    body(begin, end);
  } catch (...) {
    caught = std::current_exception();
  }

  const auto done = [&] { return m.pending.load() == 0; };
  if (!spin_until(done)) {
    std::unique_lock lock(m.mutex);
    m.caller_asleep.store(true);
    m.work_done.wait(lock, done);
    m.caller_asleep.store(false);
  }
  {
    std::lock_guard lock(m.mutex);
    if (!caught) caught = m.error;
    m.error = nullptr;
  }
  m.body = nullptr;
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
