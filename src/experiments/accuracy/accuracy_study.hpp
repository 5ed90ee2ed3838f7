// The accuracy-cost study: what accuracy costs in time. One reference column collapses with a very
// fine step (t_c/200, the reference) and under every variant: dt = t_c/100 ... t_c/5, Hooke
// instead of Hertz, no tangential force, rolling resistance, the clamped normal force, resting
// grains frozen; the same column from 5 other seeds, whose scatter is the error budget that
// matters; and N3 grains against capsules of elongation 3 in the box of N3. Each variant's
// h_inf/h0, x* and final Ep* are compared with the reference's, and each time step's restitution
// error of a binary collision and energy drift of an elastic box are measured beside them.
//
// The plan (accuracyPlan), the probes (measureStepProbes) and the table (tabulateAccuracy) are
// separate, so that the table is tested on summaries made up for it (tests/unit) and the
// accuracy_cost executable only runs, prints and plots.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/time_step.hpp"
#include "experiments/column/collapse_summary.hpp"
#include "experiments/study/study.hpp"

namespace gc {

/// One variant of the reference collapse: its name in the table, its group ("dt", "law",
/// "saving", "seed", "shape"), its steps per contact time, the column it collapses and what it
/// changes in that column's scene.
struct AccuracyVariant {
  std::string name, group;
  double steps_per_contact = kDefaultStepsPerContact;
  std::string column;
  std::function<void(ColumnScene&)> change;
};

struct AccuracyPlan {
  std::vector<StudyColumn> columns;  // reference, seed1 ... seed5, N3, capsule3
  std::vector<AccuracyVariant> variants;
  std::vector<StudyRun> runs;  // one per variant, in the same order; the first is the reference
};

/// The columns, variants and runs of the study of `base` (its packings under out_dir/packings).
AccuracyPlan accuracyPlan(const ColumnScene& base, const std::string& out_dir);

/// The binary-collision restitution error |e_measured / e - 1| and the elastic-box energy drift
/// of every "dt" variant's step, for the reference scene's material; -1 for the other variants.
struct StepProbes {
  std::vector<double> restitution_error, box_drift;
};
StepProbes measureStepProbes(const std::vector<AccuracyVariant>& variants, const ColumnScene& base);

/// One row of accuracy_cost.csv. The errors are against the reference run, and only for the
/// variants of the reference packing (`comparable`; another packing's comparison is the seed
/// scatter); the probes only for the "dt" variants (`probed`). Dimensionless.
struct AccuracyRow {
  const AccuracyVariant* variant = nullptr;
  const CollapseSummary* summary = nullptr;
  bool comparable = false, probed = false;
  double err_h_inf_over_h0 = 0, err_x_star = 0, err_Ep_star = 0;
  double restitution_error = 0, box_drift = 0;
};

struct AccuracyTable {
  std::vector<AccuracyRow> rows;
  /// The seed scatter: the sample standard deviation over the "seed" variants and the default
  /// step of the reference packing (dt = t_c/20), dimensionless.
  double seed_sd_h_inf_over_h0 = 0, seed_sd_x_star = 0;
  /// The cheapest "dt" variant (fewest steps per contact) whose |h_inf/h0 error| is below a quarter
  /// of the seed scatter, whose restitution error is below 2% and whose box drift is below 0.1%;
  /// 200 (the reference's) when none is.
  double chosen_steps_per_contact = 200;
};

/// The table of `results` (one summary per variant, in the plan's order, the reference first).
/// Throws std::invalid_argument when the counts differ or fewer than two runs make the scatter.
AccuracyTable tabulateAccuracy(const std::vector<AccuracyVariant>& variants,
                               const std::vector<CollapseSummary>& results, const StepProbes& probes);

/// accuracy_cost.csv: one row per variant (written to a temporary file and renamed).
void writeAccuracyCsv(const AccuracyTable& table, const std::string& path);

}  // namespace gc
