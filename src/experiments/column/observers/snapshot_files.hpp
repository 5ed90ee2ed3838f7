// snapshots/grains_<frame>.csv (columns: schema::snapshotColumns()) and, with [output] pictures,
// snapshots/grains_<frame>.png: the grains coloured by speed (the thesis's Fig. 4.3), framed on the
// deposit of the latest sample (deposit_frame.hpp), the grains beyond it counted at the edge.
#pragma once

#include "experiments/column/collapse_observer.hpp"

namespace gc {

class SnapshotFiles : public CollapseObserver {
 public:
  explicit SnapshotFiles(bool pictures) : pictures_(pictures) {}
  void start(const CollapseContext& c) override;
  void sample(const CollapseContext&, const CollapseSample& s) override { last_ = s; }
  void frame(const CollapseContext& c, const std::string& name) override;

 private:
  bool pictures_;
  CollapseSample last_;
};

}  // namespace gc
