// accuracy_cost on a 30-grain column, end to end: its 18 runs, its probes and its table. What it
// must get right whatever the column: the reference compared with itself has no error, and the two
// probes of the time step behave as the integrator does, the restitution of a head-on Hertz
// collision converging to the scene's e and the energy of an elastic box drifting less for a
// smaller step (velocity Verlet: the drift falls as dt^2).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "csv_columns.hpp"
#include "support/expect_mentions.hpp"
#include "support/run_program.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

TEST(AccuracyCostEndToEnd, ItsTableOnAQuickColumn) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/quick.toml",
                                            "[simulation]\nseed = 11\n[material]\nrestitution = 0.5\nfriction = 0.5\n"
                                            "[column]\ngrains = 30\ndiameter_m = 0.9e-3\naspect_ratio = 2.0\n"
                                            "[run]\nmax_tau = 1.0\n[output]\nprogress = false\n");
  const auto r = test::runIn(dir, "scenarios/accuracy_cost", {scene, "--out", dir + "/out", "--threads", "2"}, 600);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  test::expectMentions(r.output, {"18 runs of 30 grains", "cheapest dt", "accuracy_cost.csv"});

  const std::string csv = dir + "/out/accuracy_cost.csv";
  std::map<std::string, std::map<std::string, std::string>> rows;  // variant -> column -> text
  for (const char* column : {"err_h_inf_over_h0", "err_x_star", "restitution_error", "box_energy_drift"})
    for (const auto& row : analysis::readColumns<2>(csv, {"variant", column}, {true, true}))
      rows[row.fields[0]][column] = row.fields[1];
  EXPECT_EQ(rows.size(), 18u);
  auto number = [&](const std::string& variant, const char* column) {
    const std::string& text = rows[variant][column];
    return text.empty() ? -1.0 : std::stod(text);
  };

  const std::string reference = "dt=tc/200 (reference)";
  ASSERT_TRUE(rows.count(reference)) << "no reference row";
  EXPECT_EQ(number(reference, "err_h_inf_over_h0"), 0.0);
  EXPECT_EQ(number(reference, "err_x_star"), 0.0);

  // The probes at every step, from the finest to the coarsest.
  const char* steps[] = {"dt=tc/200 (reference)", "dt=tc/100", "dt=tc/50", "dt=tc/20", "dt=tc/10", "dt=tc/5"};
  for (const char* v : steps) {
    ASSERT_TRUE(rows.count(v)) << v;
    EXPECT_GE(number(v, "restitution_error"), 0.0) << v << " was not probed";
  }
  // Restitution within 0.5% of e = 0.5 at t_c/200 (Hertz with the thesis's damping gives e exactly
  // in the limit of a small step); the coarsest step errs more than the finest.
  EXPECT_LT(number(steps[0], "restitution_error"), 5e-3);
  EXPECT_GT(number(steps[5], "restitution_error"), number(steps[0], "restitution_error"));
  // The elastic box: below 1e-4 of its energy at t_c/100, and more at every coarser step in turn
  // from t_c/50 on, where the drift is above rounding.
  EXPECT_LT(number("dt=tc/100", "box_energy_drift"), 1e-4);
  for (int i = 2; i + 1 < 6; ++i)
    EXPECT_GT(number(steps[i + 1], "box_energy_drift"), number(steps[i], "box_energy_drift")) << steps[i + 1];
  // Variants that are not time steps carry no probe.
  EXPECT_LT(number("hooke", "restitution_error"), 0.0);
}

}  // namespace
}  // namespace gc
