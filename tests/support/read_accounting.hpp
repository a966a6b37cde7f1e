// How much a piece of code reads and how much memory it takes, measured from
// the outside: the bytes this process has read (Linux /proc/self/io,
// "rchar": every read(2)/pread(2), page cache or not) and its peak resident
// memory (getrusage ru_maxrss; on Windows the peak working set). Used to
// show that a loader turns a huge sparse file away after reading its first
// bytes, not the whole file. Each ctest case is its own process, so the
// peak starts near zero. On Windows the bytes read are not measured
// (nullopt): Wine's I/O counters stay at zero, which would pass any budget.
#pragma once

#if defined(_WIN32)
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#ifndef NOMINMAX
#define NOMINMAX
#endif
#include <windows.h>
// windows.h first: psapi.h needs its types.
#include <psapi.h>
#else
#include <sys/resource.h>
#endif

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>

namespace marea::test {

// Bytes read by this process so far; nullopt where /proc/self/io is missing.
inline std::optional<uint64_t> bytes_read_by_process() {
#if defined(_WIN32)
  return std::nullopt;
#else
  std::ifstream io("/proc/self/io");
  std::string key;
  uint64_t value = 0;
  while (io >> key >> value)
    if (key == "rchar:") return value;
  return std::nullopt;
#endif
}

// Peak resident set size of this process so far, in bytes.
inline uint64_t peak_rss_bytes() {
#if defined(_WIN32)
  PROCESS_MEMORY_COUNTERS counters{};
  counters.cb = sizeof counters;
  K32GetProcessMemoryInfo(GetCurrentProcess(), &counters, sizeof counters);
  return static_cast<uint64_t>(counters.PeakWorkingSetSize);
#else
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<uint64_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
#endif
}

// Runs `f` and reports what it read and how much the peak RSS grew.
struct ReadCost {
  std::optional<uint64_t> bytes_read;
  uint64_t peak_rss_growth = 0;
};
template <class F>
ReadCost measure_reads(F&& f) {
  const auto read0 = bytes_read_by_process();
  const uint64_t rss0 = peak_rss_bytes();
  f();
  const auto read1 = bytes_read_by_process();
  ReadCost cost;
  if (read0 && read1) cost.bytes_read = *read1 - *read0;
  cost.peak_rss_growth = peak_rss_bytes() - rss0;
  return cost;
}

}  // namespace marea::test
