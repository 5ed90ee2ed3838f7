// A run-out that holds after rest: a column run on to twice its rest time (--run-to-tau) reports
// the deposit the rest test saw when it passed, so every run-out of its summary.csv is the one of
// the run that stopped at rest, within 0.05 x0 (it is the same sample): grains that creep or roll
// into or out of the deposit later moved the front by 0.36 x0 on this column (101 grains in the
// deposit at rest, 95 at twice the time), and by 0.13 x0 on the default column.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csv_columns.hpp"
#include "support/run_program.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

double field(const std::string& summary, const std::string& column) {
  const auto rows = analysis::readColumns<1>(summary, {column}, {true});
  return rows.empty() ? NAN : std::stod(rows.front().fields[0]);
}

TEST(RunoutAfterRest, EveryRunoutHoldsWhenTheRunGoesOnToTwiceItsRestTime) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(
      dir + "/column.toml", "[column]\ngrains = 200\naspect_ratio = 4\n[output]\npictures = false\nprogress = false\n");
  const auto rest = test::runIn(dir, "scenarios/collapse", {scene, "--out", dir + "/rest"}, 300);
  ASSERT_EQ(rest.exit_code, 0) << rest.output;
  ASSERT_EQ(field(dir + "/rest/summary.csv", "at_rest"), 1);
  const double tau_rest = field(dir + "/rest/summary.csv", "tau_rest");
  const auto twice = test::runIn(dir, "scenarios/collapse",
                                 {scene, "--packing", dir + "/rest/packing.csv", "--run-to-tau",
                                  std::to_string(2 * tau_rest), "--out", dir + "/twice"},
                                 300);
  ASSERT_EQ(twice.exit_code, 0) << twice.output;
  for (const char* runout : {"x_star", "x_star_thickness", "x_star_cluster", "h_inf_over_h0"})
    EXPECT_NEAR(field(dir + "/twice/summary.csv", runout), field(dir + "/rest/summary.csv", runout), 0.05) << runout;
  // The run went on: its time series reaches twice the rest time.
  EXPECT_GT(field(dir + "/twice/summary.csv", "t_end_s"), 1.9 * field(dir + "/rest/summary.csv", "t_rest_s"));
}

}  // namespace
}  // namespace gc
