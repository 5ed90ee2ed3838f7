// The definitions of the collapse's measurements that have no other test: the gate release, the
// inertial number of Eq. 7 (with its sign read as h0 - h), and reading a summary back.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/column/collapse_run.hpp"
#include "experiments/column/inertial_number.hpp"
#include "experiments/column/observers/sample_record.hpp"
#include "experiments/column/preparation.hpp"
#include "support/temp_files.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

TEST(InertialNumber, IsEquationSevenWithTheDropReadAsHZeroMinusH) {
  // d (x - x0)^(3/2) / ((h0 - h) t sqrt(c0A g)) at hand-picked values.
  const InertialNumberInput in{1e-3, 0.05, 0.01, 0.02, 0.04, 0.1, 2e-4, 9.81};
  const std::optional<double> I = inertialNumber(in);
  ASSERT_TRUE(I.has_value());
  EXPECT_NEAR(*I, 1e-3 * std::pow(0.04, 1.5) / (0.02 * 0.1 * std::sqrt(2e-4 * 9.81)), 1e-15);
  EXPECT_GT(*I, 0.0) << "the article's (h - h0) would make it negative while the column falls";
  // Undefined before the front moves, before the top falls, at t = 0.
  EXPECT_FALSE(inertialNumber({1e-3, 0.01, 0.01, 0.02, 0.04, 0.1, 2e-4, 9.81}));
  EXPECT_FALSE(inertialNumber({1e-3, 0.05, 0.01, 0.04, 0.04, 0.1, 2e-4, 9.81}));
  EXPECT_FALSE(inertialNumber({1e-3, 0.05, 0.01, 0.02, 0.04, 0.0, 2e-4, 9.81}));
}

TEST(GateRelease, TheBackWallStaysAndTheColumnFlowsOneWay) {
  const std::string dir = test::tempDir();
  ColumnScene s = test::smallColumnScene(150, 2.0);
  s.column.release = Release::Gate;
  s.run.max_tau = 6;
  const Packing p = prepareColumn(s);
  for (const PackedGrain& g : p.grains) ASSERT_GT(g.x_m, 0.0) << "poured between x = 0 and x0";
  EXPECT_NEAR(p.geometry().width_m(), p.half_width_m, 1e-15) << "a gate column is x0 wide";
  SampleRecord record;
  const CollapseSummary sum = runCollapse(s, p, dir, "gate", {&record});
  EXPECT_EQ(sum.release, "gate");
  const CollapseSample& last = record.samples.back();
  EXPECT_GT(last.x_left_m, -0.01 * s.column.diameter_m) << "no grain passes the back wall (beyond its contact overlap)";
  EXPECT_LT(last.x_left_m, 0.5 * s.column.diameter_m) << "the deposit still leans on it";
  EXPECT_NEAR(last.x_front_m, last.x_right_m, 1e-15) << "the front is the right edge, not the half extent";
  EXPECT_GT(sum.x_star, 0.5) << "the column spread beyond the gate";
}

TEST(Summary, ReadsBackWhatTheRunWrote) {
  const std::string dir = test::tempDir();
  ColumnScene s = test::smallColumnScene(60, 1.0);
  s.run.max_tau = 3;
  const CollapseSummary written = runCollapse(s, prepareColumn(s), dir);
  const CollapseSummary read = readSummary(dir + "/summary.csv");
  EXPECT_EQ(read.grains, 60);
  EXPECT_EQ(read.shape, "circle");
  EXPECT_EQ(read.steps, written.steps);
  EXPECT_EQ(read.at_rest, written.at_rest);
  EXPECT_DOUBLE_EQ(read.h_inf_over_h0, written.h_inf_over_h0);
  EXPECT_DOUBLE_EQ(read.x_star, written.x_star);
  EXPECT_DOUBLE_EQ(read.h0_m, written.h0_m);
  EXPECT_THROW(readSummary(test::writeFile(dir + "/empty.csv", "N,shape\n")), SceneError);
}

}  // namespace
}  // namespace gc
