// The measurements of a collapse (docs/model.md, "Definitions"): what one sample of a run holds, the rest
// test the scene's [run] keys describe, and the summary of a run. They read a World, whichever code
// moved its grains: runCollapse measures its own world every output interval, and
// liggghts_compare measures the frames of a LIGGGHTS run with the same code (experiments/liggghts/).
#pragma once

#include <vector>

#include "engine/time_step.hpp"
#include "engine/world.hpp"
#include "experiments/column/collapse_observer.hpp"
#include "experiments/column/collapse_summary.hpp"
#include "experiments/column/column_scene.hpp"
#include "experiments/column/deposit.hpp"
#include "experiments/column/packing.hpp"
#include "experiments/column/rest_test.hpp"

namespace gc {

class CollapseMeter {
 public:
  /// `initial` is the released column before its first step: the energies are given as fractions
  /// of its total energy (potential and elastic; it starts at rest). t_unit_s = sqrt(2 h0 / g).
  CollapseMeter(const ColumnScene& scene, const Packing& packing, const World& initial, double t_unit_s);

  /// One sample of `w` (the grains in the packing's order, samples in time order); `state`
  /// receives what the rest test reads of it.
  CollapseSample measure(const World& w, DepositState* state);
  /// Checkpoints (collapse_checkpoint.hpp): the deposit tracker's memory of earlier samples.
  void save(StateWriter& w) const { tracker_.save(w); }
  void restore(StateReader& r) { tracker_.restore(r); }

 private:
  double t_unit_;  // sqrt(2 h0 / g)
  DepositTracker tracker_{DepositRule{}};
  double solid_area_ = 0, e0_ = 0, d_ = 0, d_eff_ = 0, h0_ = 0, x0_ = 0, g_ = 0;
  bool symmetric_ = false;
  std::vector<int> all_bodies_;  // every grain: the thickness run-out's profile takes them all
};

/// The rest test of the scene's [run] rest_* keys for a column whose time unit is t_unit_s.
RestRule collapseRestRule(const ColumnScene& scene, double t_unit_s);

/// The end of a collapse as a sampling loop sees it (runCollapse's own samples, or LIGGGHTS's
/// frames in liggghts_compare): the column cannot be at rest before its top had time to fall
/// (tau = 1); from then on the rest test decides, once.
class RestWatch {
 public:
  RestWatch(const ColumnScene& scene, double t_unit_s) : rest_(collapseRestRule(scene, t_unit_s)), t_unit_s_(t_unit_s) {}
  /// Feeds one sample and what the rest test reads of it; true for the sample at which the
  /// deposit comes to rest (the loop stops there when [run] stop_at_rest).
  bool update(const CollapseSample& s, DepositState state);
  bool atRest() const { return at_rest_; }
  /// The sample at which the deposit came to rest: what the summary reports of the deposit (h_inf,
  /// the run-outs, the energies), so that a run that goes on past its rest (--run-to-tau) reports
  /// the deposit the rest test saw, not grains that creep or roll in or out later; nullptr before.
  const CollapseSample* sampleAtRest() const { return at_rest_ ? &at_rest_sample_ : nullptr; }
  /// at_rest, end_reason ("deposit", or `otherwise` for a run that did not come to rest),
  /// t_rest_s (when the deposit took its final shape, or the end t_end_s) and tau_rest.
  void finish(CollapseSummary* s, const std::string& otherwise, double t_end_s) const;
  /// Checkpoints (collapse_checkpoint.hpp).
  void save(StateWriter& w) const;
  void restore(StateReader& r);

 private:
  DepositRestTest rest_;
  double t_unit_s_;
  bool at_rest_ = false;
  double since_s_ = 0;
  CollapseSample at_rest_sample_{};
};

/// The summary of a run of `packing` whose last sample is `last`, ended at t_end_s after `steps`
/// steps of dt (psi6, the rest time, the end reason and the cost are the caller's to fill).
CollapseSummary summariseCollapse(const ColumnScene& scene, const Packing& packing, const TimeStep& dt,
                                  const CollapseSample& last, double t_end_s, long long steps);

}  // namespace gc
