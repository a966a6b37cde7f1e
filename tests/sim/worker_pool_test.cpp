// WorkerPool: every index runs exactly once, chunks are contiguous and the
// same every time, the caller works too, workers sleep when idle, and an
// exception in a chunk reaches the caller without losing the pool.
#include <gtest/gtest.h>

#ifdef _WIN32
#include <windows.h>
#endif

#include <atomic>
#include <chrono>
#include <ctime>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "marea/worker_pool.hpp"

namespace {

using Chunks = std::set<std::pair<size_t, size_t>>;

Chunks chunks_of(marea::WorkerPool* pool, size_t count) {
  std::mutex m;
  Chunks chunks;
  marea::parallel_for(pool, count, [&](size_t b, size_t e) {
    std::lock_guard lock(m);
    chunks.insert({b, e});
  });
  return chunks;
}

TEST(WorkerPool, SizeCountsTheCaller) {
  EXPECT_EQ(marea::WorkerPool(1).size(), 1u);
  EXPECT_EQ(marea::WorkerPool(3).size(), 3u);
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  EXPECT_EQ(marea::WorkerPool(0).size(), hw);
}

TEST(WorkerPool, EveryIndexRunsExactlyOnce) {
  for (unsigned threads : {1u, 2u, 3u, 4u, 7u}) {
    marea::WorkerPool pool(threads);
    for (size_t count : {size_t{0}, size_t{1}, size_t{2}, size_t{5}, size_t{64}, size_t{1000}, size_t{1023}}) {
      std::vector<std::atomic<int>> hits(count);
      pool.parallel_for(count, [&](size_t b, size_t e) {
        ASSERT_LE(b, e);
        ASSERT_LE(e, count);
        for (size_t i = b; i < e; ++i) hits[i].fetch_add(1);
      });
      for (size_t i = 0; i < count; ++i) EXPECT_EQ(hits[i].load(), 1) << "threads " << threads << " count " << count;
    }
  }
}

TEST(WorkerPool, ChunksAreContiguousBalancedAndDeterministic) {
  marea::WorkerPool pool(4);
  const Chunks first = chunks_of(&pool, 10);
  // 10 items on 4 threads: four contiguous chunks of sizes 2 or 3.
  ASSERT_EQ(first.size(), 4u);
  size_t next = 0;
  for (const auto& [b, e] : first) {
    EXPECT_EQ(b, next);
    EXPECT_GE(e - b, 2u);
    EXPECT_LE(e - b, 3u);
    next = e;
  }
  EXPECT_EQ(next, 10u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(chunks_of(&pool, 10), first);
  // Fewer items than threads: one item per chunk, no empty chunks.
  const Chunks small = chunks_of(&pool, 3);
  EXPECT_EQ(small, (Chunks{{0, 1}, {1, 2}, {2, 3}}));
}

TEST(WorkerPool, NullPoolRunsInlineAsOneChunk) {
  const auto caller = std::this_thread::get_id();
  std::vector<std::pair<size_t, size_t>> seen;
  marea::parallel_for(nullptr, 17, [&](size_t b, size_t e) {
    EXPECT_EQ(std::this_thread::get_id(), caller);
    seen.emplace_back(b, e);
  });
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0], (std::pair<size_t, size_t>{0, 17}));
  marea::parallel_for(nullptr, 0, [&](size_t, size_t) { ADD_FAILURE() << "empty range must not call the body"; });
}

TEST(WorkerPool, UsesSeveralThreadsAndTheCaller) {
  marea::WorkerPool pool(3);
  std::mutex m;
  std::set<std::thread::id> ids;
  // Each chunk waits until all three have started, so three threads must
  // really run at once (a pool that ran chunks one by one would time out).
  std::atomic<int> started{0};
  pool.parallel_for(3, [&](size_t, size_t) {
    started.fetch_add(1);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (started.load() < 3 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    std::lock_guard lock(m);
    ids.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(started.load(), 3);
  EXPECT_EQ(ids.size(), 3u);
  EXPECT_EQ(ids.count(std::this_thread::get_id()), 1u);
}

TEST(WorkerPool, ExceptionReachesTheCallerAndThePoolStillWorks) {
  marea::WorkerPool pool(4);
  EXPECT_THROW(pool.parallel_for(8,
                                 [&](size_t b, size_t) {
                                   if (b >= 4) throw std::runtime_error("chunk failed");
                                 }),
               std::runtime_error);
  std::atomic<size_t> sum{0};
  pool.parallel_for(100, [&](size_t b, size_t e) {
    for (size_t i = b; i < e; ++i) sum += i;
  });
  EXPECT_EQ(sum.load(), 4950u);
}

// CPU time of the whole process, s. std::clock() is CPU time on POSIX but
// wall time in Windows' C runtime, so Windows asks the kernel.
double process_cpu_seconds() {
#ifdef _WIN32
  FILETIME created, exited, kernel, user;
  GetProcessTimes(GetCurrentProcess(), &created, &exited, &kernel, &user);
  auto ticks = [](const FILETIME& t) {
    return static_cast<double>((static_cast<unsigned long long>(t.dwHighDateTime) << 32) | t.dwLowDateTime);
  };
  return (ticks(kernel) + ticks(user)) * 1e-7;  // 100 ns units
#else
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
#endif
}

// Idle workers must sleep, not spin: the process's CPU time while a
// 4-thread pool sits idle for 200 ms stays far below the wall time.
TEST(WorkerPool, IdleWorkersDoNotSpin) {
  marea::WorkerPool pool(4);
  pool.parallel_for(4, [](size_t, size_t) {});  // workers started and back to waiting
  const double c0 = process_cpu_seconds();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const double cpu_s = process_cpu_seconds() - c0;
  // A spinning worker alone would burn ~0.2 s; three of them ~0.6 s.
  EXPECT_LT(cpu_s, 0.05) << "CPU seconds used while idle: " << cpu_s;
}

TEST(WorkerPool, ManyShortLoopsInARow) {
  marea::WorkerPool pool(3);
  std::atomic<long> total{0};
  for (int loop = 0; loop < 2000; ++loop) {
    pool.parallel_for(7, [&](size_t b, size_t e) { total += static_cast<long>(e - b); });
  }
  EXPECT_EQ(total.load(), 2000L * 7);
}

}  // namespace
