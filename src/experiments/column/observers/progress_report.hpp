// Progress lines on stderr at most every 5 s of wall time: simulated time, fraction done, time
// left, and where the collapse stands (tau, h*, x*, Ek*).
#pragma once

#include "experiments/column/collapse_observer.hpp"
#include "output/progress.hpp"

namespace gc {

class ProgressReport : public CollapseObserver {
 public:
  explicit ProgressReport(const std::string& label) : progress_(label, 5.0, true) {}
  void sample(const CollapseContext& c, const CollapseSample& s) override;

 private:
  Progress progress_;
};

}  // namespace gc
