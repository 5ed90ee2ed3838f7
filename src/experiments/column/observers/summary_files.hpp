// summary.csv (one row: schema::summaryColumns()) and, with [output] pictures,
// height_runout.png (h*(tau) with the free fall 1 - tau^2, and x*(tau)).
#pragma once

#include "experiments/column/collapse_observer.hpp"

namespace gc {

class SummaryFiles : public CollapseObserver {
 public:
  explicit SummaryFiles(bool pictures) : pictures_(pictures) {}
  void finish(const CollapseContext& c, const CollapseSummary& s) override;

 private:
  bool pictures_;
};

}  // namespace gc
