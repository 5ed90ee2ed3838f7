// The accuracy-cost study's plan and table (accuracy_study.hpp), on summaries made up for the test:
// the errors against the reference, the seed scatter, the choice of step and the CSV's empty cells.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "engine/families/registry.hpp"
#include "experiments/accuracy/accuracy_study.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

ColumnScene smallBase() {
  ColumnScene s;
  s.column.grains = 50;
  s.column.diameter_m = 0.9e-3;
  s.engine.seed = 11;
  return s;
}

TEST(AccuracyPlan, EighteenVariantsOnEightColumnsWithTheReferenceFirst) {
  const AccuracyPlan p = accuracyPlan(smallBase(), "/out");
  ASSERT_EQ(p.variants.size(), 18u);
  ASSERT_EQ(p.runs.size(), p.variants.size());
  ASSERT_EQ(p.columns.size(), 8u);
  EXPECT_EQ(p.variants[0].name, "dt=tc/200 (reference)");
  EXPECT_EQ(p.runs[0].scene.engine.steps_per_contact, 200);
  EXPECT_EQ(p.runs[0].packing_path, "/out/packings/reference.csv");
  for (const StudyRun& r : p.runs) EXPECT_EQ(r.name.find_first_of("/ ()="), std::string::npos) << r.name;
  // The seeds' packings differ by their seed only; N3 and capsule3 share the box of N3.
  const StudyColumn& seed3 = p.columns[3];
  EXPECT_EQ(seed3.name, "seed3");
  EXPECT_EQ(seed3.scene.engine.seed, 11u + 3000u);
  EXPECT_EQ(p.columns[6].scene.column.grain, gluedKind(3));
  EXPECT_EQ(p.columns[7].scene.column.grain, capsuleKind(3));
  EXPECT_GT(p.columns[6].scene.column.half_width_m, 0);
  EXPECT_EQ(p.columns[6].scene.column.half_width_m, p.columns[7].scene.column.half_width_m);
  // A law variant gives the walls the grains' changed material.
  for (std::size_t i = 0; i < p.variants.size(); ++i) {
    if (p.variants[i].name != "rolling resistance mu_r=0.1") continue;
    EXPECT_EQ(p.runs[i].scene.engine.world.grain.rolling_friction, 0.1);
    EXPECT_EQ(p.runs[i].scene.engine.world.wall.rolling_friction, 0.1);
    EXPECT_EQ(p.runs[i].scene.engine.world.contact.rolling, RollingLaw::ElasticPlastic);
  }
}

// Summaries for the plan's 18 variants: the reference at h = 0.5, x* = 2, Ep* = 0.1; the default
// step and the 5 seeds at h = 0.50, 0.52, 0.48, 0.54, 0.46, 0.50, whose sample sd is
// sqrt(0.004 / 5) = 0.028284 (a quarter of it 0.00707).
struct MadeUp {
  AccuracyPlan plan = accuracyPlan(smallBase(), "/out");
  std::vector<CollapseSummary> results;
  StepProbes probes;
  MadeUp() {
    const std::vector<double> seed_h = {0.52, 0.48, 0.54, 0.46, 0.50};
    int seed = 0;
    for (const AccuracyVariant& v : plan.variants) {
      CollapseSummary s;
      s.h_inf_over_h0 = 0.5;
      s.x_star = 2;
      s.Ep_star = 0.1;
      if (v.name == "dt=tc/100") s.h_inf_over_h0 = 0.501;
      if (v.name == "dt=tc/50") s.h_inf_over_h0 = 0.498;
      if (v.name == "dt=tc/20") s.h_inf_over_h0 = 0.50, s.x_star = 2.3;
      if (v.name == "dt=tc/10") s.h_inf_over_h0 = 0.52;  // outside a quarter of the scatter
      if (v.name == "dt=tc/5") s.h_inf_over_h0 = 0.5;
      if (v.name == "hooke") s.h_inf_over_h0 = 0.45, s.Ep_star = 0.12;
      if (v.group == "seed") s.h_inf_over_h0 = seed_h[seed++], s.x_star = 2.1;
      if (v.group == "shape") s.h_inf_over_h0 = 0.7;
      results.push_back(s);
    }
    // Restitution errors 0.1% ... 6% and drifts 1e-6 ... 3e-2 for tc/200 ... tc/5.
    const std::vector<double> e_err = {0.001, 0.002, 0.005, 0.014, 0.048, 0.056};
    const std::vector<double> drift = {1e-7, 1e-6, 6e-5, 6e-4, 5e-3, 3e-2};
    probes.restitution_error.assign(plan.variants.size(), -1);
    probes.box_drift.assign(plan.variants.size(), -1);
    for (std::size_t i = 0; i < 6; ++i) probes.restitution_error[i] = e_err[i], probes.box_drift[i] = drift[i];
  }
};

TEST(AccuracyTable, ErrorsAgainstTheReferenceAndTheSeedScatter) {
  const MadeUp m;
  const AccuracyTable t = tabulateAccuracy(m.plan.variants, m.results, m.probes);
  ASSERT_EQ(t.rows.size(), 18u);
  EXPECT_NEAR(t.seed_sd_h_inf_over_h0, std::sqrt(0.004 / 5), 1e-12);
  // x*: 2.3 (default step) and 2.1 five times: mean 2.1333, sd sqrt((0.1667^2 + 5 * 0.0333^2) / 5).
  EXPECT_NEAR(t.seed_sd_x_star, std::sqrt((std::pow(2.3 - 12.8 / 6, 2) + 5 * std::pow(2.1 - 12.8 / 6, 2)) / 5), 1e-12);
  const AccuracyRow& hooke = t.rows[6];
  EXPECT_EQ(hooke.variant->name, "hooke");
  EXPECT_TRUE(hooke.comparable);
  EXPECT_FALSE(hooke.probed);
  EXPECT_NEAR(hooke.err_h_inf_over_h0, 0.05, 1e-15);
  EXPECT_NEAR(hooke.err_Ep_star, 0.02, 1e-15);
  EXPECT_NEAR(t.rows[3].err_x_star, 0.3, 1e-15);  // dt=tc/20
  // Another packing has no error against the reference.
  EXPECT_FALSE(t.rows[12].comparable);  // seed2
  EXPECT_FALSE(t.rows[17].comparable);  // capsule3
  EXPECT_TRUE(t.rows[5].probed);        // dt=tc/5
}

TEST(AccuracyTable, TheCheapestStepPassingAllThreeTests) {
  MadeUp m;
  // tc/5 has h right but restitution 5.6% and drift 3%; tc/10 is outside a quarter of the scatter.
  EXPECT_EQ(tabulateAccuracy(m.plan.variants, m.results, m.probes).chosen_steps_per_contact, 20);
  m.probes.box_drift[3] = 2e-3;  // tc/20 now drifts 0.2%
  EXPECT_EQ(tabulateAccuracy(m.plan.variants, m.results, m.probes).chosen_steps_per_contact, 50);
  m.results[2].h_inf_over_h0 = 0.49;  // tc/50 now 0.01 off: outside sd/4
  EXPECT_EQ(tabulateAccuracy(m.plan.variants, m.results, m.probes).chosen_steps_per_contact, 100);
  m.probes.restitution_error[1] = 0.03;  // and tc/100's collision is 3% off: only the reference is left
  EXPECT_EQ(tabulateAccuracy(m.plan.variants, m.results, m.probes).chosen_steps_per_contact, 200);
}

TEST(AccuracyTable, RefusesSummariesThatDoNotMatchTheVariants) {
  MadeUp m;
  m.results.pop_back();
  EXPECT_THROW(tabulateAccuracy(m.plan.variants, m.results, m.probes), std::invalid_argument);
}

TEST(AccuracyTable, TheCsvLeavesTheCellsOfOtherPackingsAndUnprobedStepsEmpty) {
  const MadeUp m;
  const std::string path = test::tempDir() + "/accuracy_cost.csv";
  writeAccuracyCsv(tabulateAccuracy(m.plan.variants, m.results, m.probes), path);
  std::istringstream in(test::readFile(path));
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.substr(0, header.find(",err_h")), "variant,group,steps_per_contact,dt_s,steps,wall_s,us_per_grain_step,a,"
                                                     "h_inf_over_h0,x_star,Ep_star_final");
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 18u);
  auto fields = [](const std::string& row) {
    std::vector<std::string> f;
    std::istringstream s(row);
    std::string x;
    while (std::getline(s, x, ',')) f.push_back(x);
    if (!row.empty() && row.back() == ',') f.push_back("");
    return f;
  };
  const std::vector<std::string> hooke = fields(rows[6]), seed2 = fields(rows[12]), dt5 = fields(rows[5]);
  ASSERT_EQ(hooke.size(), 18u);
  ASSERT_EQ(seed2.size(), 18u);
  EXPECT_EQ(hooke[0], "hooke");
  EXPECT_NEAR(std::stod(hooke[11]), 0.05, 1e-12);  // err_h_inf_over_h0
  EXPECT_EQ(hooke[14], "");                        // no restitution probe for a law variant
  EXPECT_EQ(seed2[11], "");                        // another packing: no error against the reference
  EXPECT_EQ(seed2[13], "");
  EXPECT_NEAR(std::stod(dt5[14]), 0.056, 1e-12);
  EXPECT_NEAR(std::stod(seed2[16]), std::sqrt(0.004 / 5), 1e-9);
}

}  // namespace
}  // namespace gc
