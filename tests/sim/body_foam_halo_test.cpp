// The foam halo (docs/bodies.md, "The foam halo"): a floating box on a
// beaufort 4 sea scatters steep waves next to its hull (the coupling's
// radiated waves); they are no breakers, and the scenario's breaking-crest
// foam (marea/wave_foam.hpp) is read from the waves without them. Measured:
// the flow's foam around the box, and the steepness the breaker criterion
// sees there with and without the bodies' waves taken out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "marea/scenario.hpp"
#include "marea/wave_foam.hpp"

namespace {

TEST(BodyFoamHalo, AFloatingBoxOnABeaufort4SeaMakesNoFoamOfItsOwnWaves) {
  auto s = marea::parse_scenario(R"({"water": {"scene": "ocean", "sea": "beaufort4"},
      "waves": {"window_m": 32, "resolution": 128},
      "bodies": [{"name": "box", "shape": "box", "size_m": [2, 1, 2], "density_kgm3": 500, "position_m": [0, 0.0, 0]}]})",
                                 "halo.json");
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto run = marea::ScenarioRunner::create(*s);
  ASSERT_TRUE(run.ok());
  double foam_near = 0, steep_all = 0;
  for (int k = 1; k <= 16; ++k) {
    ASSERT_TRUE(run->advance_to(0.5 * k).ok());
    const marea::BodyState b = *run->bodies()->state(run->bodies()->bodies()[0]);
    // The flow's foam and the field's steepness within 3 m of the box's centre.
    for (int j = -12; j <= 12; ++j)
      for (int i = -12; i <= 12; ++i) {
        const double x = b.position_m[0] + 0.25 * i, z = b.position_m[2] + 0.25 * j;
        if (std::hypot(x - b.position_m[0], z - b.position_m[2]) > 3.0) continue;
        foam_near = std::max(foam_near, static_cast<double>(run->flow().sample(x, z).foam));
      }
    const int n = run->field().window().resolution;
    std::vector<float> st(static_cast<size_t>(n) * static_cast<size_t>(n));
    ASSERT_TRUE(marea::wave_steepness(run->field(), st).ok());
    steep_all = std::max(steep_all, static_cast<double>(*std::max_element(st.begin(), st.end())));
  }
  std::printf("beaufort 4 box, 8 s: foam within 3 m %.4f; steepest dynamic wave (bodies' waves included) %.3f\n",
              foam_near, steep_all);
  EXPECT_GT(steep_all, 0.443) << "the scattered near field is steeper than a breaker can be: the halo's cause";
  EXPECT_LT(foam_near, 0.01) << "but it is no breaker: no foam";
}

TEST(BodyFoamHalo, TheExcludedFieldMustShareTheWindow) {
  auto a = marea::WaveField::create({.size_m = 32, .resolution = 64});
  auto b = marea::WaveField::create({.size_m = 16, .resolution = 64});
  ASSERT_TRUE(a.ok() && b.ok());
  std::vector<float> out(64 * 64);
  const auto r = marea::wave_steepness(*a, out, {}, &*b);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().id, "wave_foam.bad_span");
  EXPECT_NE(r.error().message.find("excluded"), std::string::npos);
  // The field less itself is flat: no steepness anywhere.
  ASSERT_TRUE(a->add_impulse({.x_m = 0, .z_m = 0, .radius_m = 1, .strength_m = 0.5}).ok());
  ASSERT_TRUE(a->advance(1.0).ok());
  ASSERT_TRUE(marea::wave_steepness(*a, out, {}, &*a).ok());
  EXPECT_EQ(*std::max_element(out.begin(), out.end()), 0.0f);
}

}  // namespace
