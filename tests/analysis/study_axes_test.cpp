// Study plots colour by what varies and name what is fixed.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "output/figures.hpp"
#include "scaling_plots.hpp"
#include "support/temp_files.hpp"
#include "time_series.hpp"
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

// Two runs whose Ek* = exp(-tau / T) falls to 1% at tau = T ln 100 (T = 1: 4.605; T = 2: 9.21),
// written to tau = 30: the time axis ends at the slower run's 9.3 (the first sample past 9.21),
// with a note; a run whose energy never falls that far keeps the whole axis.
TEST(TimeSeriesPlot, CutsTheTimeAxisWhereTheSlowestRunsKineticEnergyHasFallenTo1Percent) {
  const std::string dir = test::tempDir();
  auto series = [&](const std::string& name, double T) {
    std::ostringstream s;
    s << "tau,dh_star,I,Ek_star\n";
    for (int k = 0; k <= 300; ++k) s << 0.1 * k << ",0,0.01," << (T > 0 ? std::exp(-0.1 * k / T) : 1.0) << "\n";
    return test::writeFile(dir + "/" + name + ".csv", s.str());
  };
  RunResult fast = run(2, 0.5, 1), slow = run(6, 0.5, 1), creeping = run(9, 0.5, 1);
  fast.timeseries = series("fast", 1);
  slow.timeseries = series("slow", 2);
  creeping.timeseries = series("creeping", 0);
  // The axis end of some runs' series, each read as `scaling` reads it.
  auto axisEnd = [](const std::vector<RunResult>& runs) {
    TimeAxisEnd end(0.01);
    for (const RunResult& r : runs) end.add(readTimeSeries(r.timeseries));
    return end.tau();
  };
  const double end = axisEnd({fast, slow});
  EXPECT_NEAR(end, 9.3, 1e-9);
  const std::string script = timeSeriesScript({fast, slow}, {"Ek_star"}, "E", false, false, end);
  EXPECT_NE(script.find("set xrange [0:9.3]"), std::string::npos) << script;
  EXPECT_NE(script.find("time axis cut at τ = 9.3, where E_k* of the slowest run has fallen to 1% of its peak"),
            std::string::npos) << script;
  EXPECT_TRUE(std::isnan(axisEnd({fast, creeping})));
  EXPECT_EQ(timeSeriesScript({fast, creeping}, {"Ek_star"}, "E", false, false).find("set xrange"), std::string::npos);
}

// One palette everywhere: the colour bars are viridis, and the discrete colours (shapes, a few
// values of mu) are samples of it from its dark end to 0.9 of the way.
TEST(StudyPlots, UseOnePaletteViridis) {
  EXPECT_EQ(viridisColour(0, 5), "#440154");
  EXPECT_EQ(viridisColour(4, 5), "#bddf26");
  // Half-way of 0.9 is 0.45, the mean of the tenths 0.4 (#2a788e) and 0.5 (#21918c), rounded.
  EXPECT_EQ(viridisColour(1, 3), "#26858d");
  EXPECT_EQ(viridisColour(0, 1), "#440154");
  EXPECT_NE(viridisPalette().find("0.0 '#440154'"), std::string::npos);
  EXPECT_NE(viridisPalette().find("1.0 '#fde725'"), std::string::npos);
  RunResult circle = run(3.15, 0.5, 1), n3 = run(3.38, 0.5, 1), wide = run(6, 0.5, 1);
  n3.shape = "N3";
  circle.timeseries = "c/timeseries.csv", n3.timeseries = "n/timeseries.csv", wide.timeseries = "w/timeseries.csv";
  const std::string shapes = timeSeriesScript({circle, n3}, {"Ek_star"}, "E", false, false);
  EXPECT_NE(shapes.find("lc rgb '" + viridisColour(0, 2) + "' title 'circle'"), std::string::npos) << shapes;
  EXPECT_NE(shapes.find("lc rgb '" + viridisColour(1, 2) + "' title 'N3'"), std::string::npos) << shapes;
  const std::string by_a = timeSeriesScript({circle, wide}, {"Ek_star"}, "E", false, false);
  EXPECT_NE(by_a.find(viridisPalette()), std::string::npos) << by_a;
}

}  // namespace
}  // namespace gc::analysis
