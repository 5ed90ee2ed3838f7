// The experiments' one loop: each part looks after every step its interval divides, in the order
// given; a part ends the loop after the step it returned true (the later parts of that step still
// look); the world stops at max_steps otherwise; before_step runs before every step.
#include <gtest/gtest.h>

#include <vector>

#include "engine/families/registry.hpp"
#include "experiments/step_loop.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

World fallingGrain() {
  World w(test::settings(test::thesisMaterial(0.5, 0.5), 9.81, 1e-5));
  w.addGrain(circleGrain(test::kDiameter_m), 0, 1.0);  // a metre above nothing: it falls freely
  w.prepare();
  return w;
}

TEST(StepLoop, EachPartLooksAtTheStepsItsIntervalDividesInOrder) {
  World w = fallingGrain();
  std::vector<std::pair<char, long long>> seen;
  FunctionPart three(3, [&](World& x) {
    seen.push_back({'3', x.steps()});
    return false;
  });
  FunctionPart five(5, [&](World& x) {
    seen.push_back({'5', x.steps()});
    return false;
  });
  FunctionPart never(0, [&](World&) {
    ADD_FAILURE() << "an interval of 0 never looks";
    return true;
  });
  int before = 0;
  const LoopEnd end = runStepLoop(w, 15, {&three, &five, &never}, [&] { ++before; });
  EXPECT_EQ(end.steps, 15);
  EXPECT_FALSE(end.by_part);
  EXPECT_EQ(before, 15);
  const std::vector<std::pair<char, long long>> expected = {{'3', 3},  {'5', 5},  {'3', 6},  {'3', 9}, {'5', 10},
                                                            {'3', 12}, {'3', 15}, {'5', 15}};
  EXPECT_EQ(seen, expected);
  EXPECT_NEAR(w.time_s(), 15 * 1e-5, 1e-15);
}

TEST(StepLoop, APartEndsTheLoopAfterItsStepAndTheLaterPartsOfThatStepStillLook) {
  World w = fallingGrain();
  long long last_seen_by_later = 0;
  FunctionPart stop_at_8(4, [](World& x) { return x.steps() == 8; });
  FunctionPart later(1, [&](World& x) {
    last_seen_by_later = x.steps();
    return false;
  });
  const LoopEnd end = runStepLoop(w, 1000, {&stop_at_8, &later});
  EXPECT_EQ(end.steps, 8);
  EXPECT_TRUE(end.by_part);
  EXPECT_EQ(w.steps(), 8);
  EXPECT_EQ(last_seen_by_later, 8);
  // A second loop goes on from where the world is.
  EXPECT_EQ(runStepLoop(w, 10, {&later}).steps, 10);
}

}  // namespace
}  // namespace gc
