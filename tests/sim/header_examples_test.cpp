// The "Usage" lines of the public headers, compiled and run: a header whose
// example stops compiling (an API renamed, an overload removed) breaks this
// test instead of misleading a reader. Keep each block in step with its
// header's comment.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "marea/log.hpp"
#include "marea/ocean.hpp"
#include "marea/result.hpp"
#include "marea/terrain.hpp"

namespace {

TEST(HeaderExamples, LogResultAndTerrainUsageCompileAndRun) {
  const marea::OceanDesc desc{.resolution = 32, .cascade_count = 1};
  int lines = 0;
  // marea/log.hpp
  marea::Logger log{[&](const marea::LogMessage& m) {
    std::fprintf(stderr, "[%s] %s: %s\n", marea::to_string(m.level), std::string(m.id).c_str(),
                 std::string(m.text).c_str());
    ++lines;
  }};
  auto ocean = marea::Ocean::create(desc, log);  // components keep a copy of the Logger
  ASSERT_TRUE(ocean.ok());
  // marea/result.hpp
  const double t = 1.5;
  marea::Result<marea::Ocean> r = marea::Ocean::create(desc, log);
  if (!r) FAIL() << r.error().message;
  r->update(t);
  marea::Result<void> ok = marea::validate(desc.spectrum);
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(r->time_s(), t);
  // marea/terrain.hpp
  marea::Heightfield hf = marea::make_lake_basin({.resolution = 192});
  float h = hf.height_at(10.0f, -5.0f);  // m, < 0 under water
  EXPECT_LT(h, 0.0f) << "10 m from the centre of the basin is under water";
  EXPECT_GT(lines, 0) << "the Logger saw the library's messages";
}

}  // namespace
