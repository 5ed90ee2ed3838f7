// snapshots/grains_<frame>.csv (columns: schema::snapshotColumns()), written at each snapshot time,
// and, with [output] pictures, snapshots/grains_<frame>.png: the grains coloured by speed (the
// thesis's Fig. 4.3). The pictures are drawn when the run ends, all on one frame (the union of the
// column and of every snapshot's deposit, deposit_frame.hpp) at one scale and one colour scale, so
// that a run's snapshots tile; the title gives the column (a, N, shape, mu, g) and its state (the
// fraction of the deposit still moving, or at rest); grains beyond the frame are counted at the edge.
// The released column and the deposit at rest also get a force-chain picture on the same frame,
// snapshots/force_chains_<frame>.png (figures.hpp: plotForceChains).
#pragma once

#include <string>
#include <vector>

#include "experiments/column/collapse_observer.hpp"
#include "output/figures.hpp"
#include "output/grain_frame.hpp"

namespace gc {

class SnapshotFiles : public CollapseObserver {
 public:
  /// one_frame: every picture on the run's frame; else each on its own deposit.
  SnapshotFiles(bool pictures, bool one_frame) : pictures_(pictures), one_frame_(one_frame) {}
  void start(const CollapseContext& c) override;
  void sample(const CollapseContext&, const CollapseSample& s) override { last_ = s; }
  void frame(const CollapseContext& c, const std::string& name) override;
  void finish(const CollapseContext& c, const CollapseSummary& s) override;
  void save(StateWriter& w) override;
  void resume(const CollapseContext& c, StateReader& r) override;

 private:
  struct Pending {  // a picture to draw at the end
    std::string name;
    double tau = 0, t_s = 0;
    double moving_fraction = 0;  // of the deposit, at that time
    FrameBox deposit;
    GrainOutlines grains;
    std::vector<ContactSegment> contacts;  // for the force chains (released column and final only)
  };
  bool pictures_, one_frame_;
  CollapseSample last_;
  std::vector<Pending> pending_;
};

}  // namespace gc
