// ocean_impl.hpp (internal) -- the state behind marea::Ocean, shared by
// ocean.cpp (creation, update) and query.cpp (surface queries).
#pragma once

#include <atomic>
#include <memory>
#include <vector>

#include "cascade.hpp"
#include "marea/ocean.hpp"
#include "marea/worker_pool.hpp"

namespace marea {

struct detail::OceanState {
  OceanDesc desc;
  Logger log;
  std::vector<detail::Cascade> cascades;
  std::unique_ptr<WorkerPool> pool;  // null when threads == 1
  double time_s = 0;
  mutable std::atomic<bool> no_velocity_logged{false};  // "ocean.no_velocity" said once
};

}  // namespace marea
