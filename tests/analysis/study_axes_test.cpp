// Study plots colour by what varies and name what is fixed.
#include <gtest/gtest.h>

#include "scaling_plots.hpp"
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

TEST(StudyAxes, ListsTheShapesOnlyWhenThereAreSeveral) {
  EXPECT_TRUE(studyAxes({run(1.5, 0.5, 1), run(3, 0.5, 1)}).shapes.empty());
  RunResult n3 = run(3.4, 0.5, 1), capsule = run(3.6, 0.5, 1);
  n3.shape = "N3";
  capsule.shape = "capsule3";
  const StudyAxes x = studyAxes({run(3.2, 0.5, 1), n3, capsule, run(6, 0.5, 1)});
  EXPECT_EQ(x.shapes, (std::vector<std::string>{"circle", "N3", "capsule3"})) << "in the order of the runs";
}

TEST(TimeSeriesPlot, ColoursByShapeWithAKeyEntryPerShapeWhenTheyDiffer) {
  // A circle, an N3 and a capsule column of one target a stand at different a: coloured by a,
  // the energy plot could not tell them apart.
  RunResult circle = run(3.15, 0.5, 1), n3 = run(3.38, 0.5, 1);
  n3.shape = "N3";
  circle.timeseries = "c/timeseries.csv";
  n3.timeseries = "n/timeseries.csv";
  const std::string two = timeSeriesScript({circle, n3}, {"Ep_star", "Ek_star"}, "E", false, false);
  EXPECT_NE(two.find("title 'circle'"), std::string::npos) << two;
  EXPECT_NE(two.find("title 'N3'"), std::string::npos) << two;
  EXPECT_NE(two.find("unset colorbox"), std::string::npos);
  EXPECT_EQ(two.find("lc palette"), std::string::npos) << "no colour by a";
  // One shape: the colour bar of a, as before.
  RunResult circle2 = run(6, 0.5, 1);
  circle2.timeseries = "d/timeseries.csv";
  const std::string one = timeSeriesScript({circle, circle2}, {"Ep_star"}, "E", false, false);
  EXPECT_NE(one.find("lc palette cb 6"), std::string::npos) << one;
  EXPECT_EQ(one.find("title 'circle'"), std::string::npos);
  EXPECT_TRUE(timeSeriesScript({run(2, 0.5, 1)}, {"I"}, "I", true, false).empty()) << "no time series, no plot";
}

// Against a, a is the x axis: the colour is what else varies (mu first, then g), by a only when
// nothing else does (the friction study at g0 was coloured by a, its x axis).
TEST(StudyAxes, AgainstAColoursByWhatElseVaries) {
  EXPECT_EQ(studyAxesAgainstA({run(1.5, 0.5, 1), run(3, 0.95, 1), run(6, 0.7, 1)}).colour_column, "mu");
  const StudyAxes g = studyAxesAgainstA({run(1.5, 0.5, 0.1), run(3, 0.5, 10)});
  EXPECT_EQ(g.colour_column, "g_over_g0");
  EXPECT_TRUE(g.log_colour);
  EXPECT_EQ(studyAxesAgainstA({run(1.5, 0.5, 0.1), run(3, 0.7, 10)}).colour_column, "mu") << "mu before g";
  EXPECT_EQ(studyAxesAgainstA({run(1.5, 0.5, 1), run(3, 0.5, 1)}).colour_column, "a") << "nothing else varies";
  // A few values: a discrete key (each value its colour), not a colour bar; many: the bar.
  EXPECT_EQ(g.colour_values, (std::vector<double>{0.1, 10}));
  std::vector<RunResult> many;
  for (int i = 0; i < 12; ++i) many.push_back(run(2, 0.5 + 0.04 * i, 1));
  EXPECT_TRUE(studyAxesAgainstA(many).colour_values.empty());
}

}  // namespace
}  // namespace gc::analysis
