// The measurements of a collapse (README "Definitions"): what one sample of a run holds, the rest
// test the scene's [run] keys describe, and the summary of a run. They read a World, whichever code
// moved its grains: runCollapse measures its own world every output interval, and
// liggghts_compare measures the frames of a LIGGGHTS run with the same code (experiments/liggghts/).
#pragma once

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

 private:
  double t_unit_;  // sqrt(2 h0 / g)
  DepositTracker tracker_{DepositRule{}};
  double solid_area_ = 0, e0_ = 0, d_ = 0, d_eff_ = 0, h0_ = 0, x0_ = 0, g_ = 0;
  bool symmetric_ = false;
};

/// The rest test of the scene's [run] rest_* keys for a column whose time unit is t_unit_s.
RestRule collapseRestRule(const ColumnScene& scene, double t_unit_s);

/// The summary of a run of `packing` whose last sample is `last`, ended at t_end_s after `steps`
/// steps of dt (psi6, the rest time, the end reason and the cost are the caller's to fill).
CollapseSummary summariseCollapse(const ColumnScene& scene, const Packing& packing, const TimeStep& dt,
                                  const CollapseSample& last, double t_end_s, long long steps);

}  // namespace gc
