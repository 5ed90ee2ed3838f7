// Study plots colour by what varies and name what is fixed.
#include <gtest/gtest.h>

#include "study_axes.hpp"

namespace gc::analysis {
namespace {

RunResult run(double a, double mu, double g) {
  RunResult r;
  r.a = a, r.mu = mu, r.g_over_g0 = g, r.shape = "circle";
  return r;
}

TEST(StudyAxes, ColoursByTheAspectRatioWhenItVaries) {
  const StudyAxes x = studyAxes({run(1.5, 0.5, 1), run(3, 0.5, 1), run(6, 0.5, 1)});
  EXPECT_EQ(x.colour_column, "a");
  EXPECT_TRUE(x.log_colour);
  EXPECT_EQ(x.fixed, "μ = 0.5, g/g0 = 1, circle grains");
}

TEST(StudyAxes, ColoursByFrictionOrGravityWhenOnlyThatVaries) {
  const StudyAxes m = studyAxes({run(2, 0.5, 1), run(2, 0.95, 1)});
  EXPECT_EQ(m.colour_column, "mu");
  EXPECT_FALSE(m.log_colour);
  EXPECT_EQ(m.fixed, "g/g0 = 1, a = 2, circle grains");
  EXPECT_DOUBLE_EQ(colourValue(m, run(2, 0.95, 1)), 0.95);
  const StudyAxes g = studyAxes({run(2, 0.5, 0.1), run(2, 0.5, 10)});
  EXPECT_EQ(g.colour_column, "g_over_g0");
  EXPECT_EQ(g.fixed, "μ = 0.5, a = 2, circle grains");
}

TEST(StudyAxes, SaysNothingIsFixedWhenEverythingVaries) {
  RunResult capsule = run(3, 0.95, 10);
  capsule.shape = "capsule3";
  const StudyAxes x = studyAxes({run(1.5, 0.5, 1), capsule});
  EXPECT_EQ(x.colour_column, "a");
  EXPECT_EQ(x.fixed, "");
}

}  // namespace
}  // namespace gc::analysis
