// Progress lines on stderr at most every 5 s of wall time: where the collapse stands (tau, h*, x*,
// Ek*, the fraction of the deposit still moving) and how long it may still take. A run ends when
// its deposit is at rest, which max_tau only bounds: the thesis columns measured here came to rest
// by tau = 24 (docs/end_of_collapse.md: tau 5.8-23.9 over Table 4.1's columns at 0.1-10 g0 and the
// default column's 12 seeds), so the time left is given to tau 24 while the run is before it, and
// to max_tau as the bound.
#pragma once

#include "experiments/column/collapse_observer.hpp"
#include "output/progress.hpp"

namespace gc {

class ProgressReport : public CollapseObserver {
 public:
  explicit ProgressReport(const std::string& label) : progress_(label, 5.0, true) {}
  void sample(const CollapseContext& c, const CollapseSample& s) override;

  /// The latest rest measured on thesis columns, in tau (see above).
  static constexpr double kLatestMeasuredRestTau = 24;

 private:
  Progress progress_;
  double first_tau_ = -1;
};

}  // namespace gc
