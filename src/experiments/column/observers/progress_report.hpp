// Progress lines on stderr at most every 5 s of wall time: where the collapse stands (tau, h*, x*,
// Ek*, the fraction of the deposit still moving) and how long it may still take. A run ends when
// its deposit is at rest, which max_tau only bounds, and when that comes depends on the grains:
// disks roll on long after the flow, elongated grains and polygons stop with it. Over the at-rest
// rows of the kept studies (data/results/*/summary*.csv, tau_rest), 90% of the 1341 columns of
// circles had come to rest by tau 15.0 and 90% of the 97 columns of other shapes by tau 8.6; so the
// time left is given to that tau of the run's own shape while the run is before it, from the
// run's own wall time per unit of tau so far, and to max_tau as the bound. (One tau for every
// shape, 24, told a capsule column 118 s where it took 27.)
#pragma once

#include "experiments/column/collapse_observer.hpp"
#include "output/progress.hpp"

namespace gc {

class ProgressReport : public CollapseObserver {
 public:
  explicit ProgressReport(const std::string& label) : progress_(label, 5.0, true) {}
  void sample(const CollapseContext& c, const CollapseSample& s) override;

  /// The tau by which 90% of the measured columns of circles, and of other shapes, were at rest.
  static constexpr double kCircleRestTau = 15, kOtherShapeRestTau = 9;
  static double typicalRestTau(const GrainKind& kind) {
    return kind.family() == GrainFamily::Circle ? kCircleRestTau : kOtherShapeRestTau;
  }

 private:
  Progress progress_;
  double first_tau_ = -1;
};

}  // namespace gc
