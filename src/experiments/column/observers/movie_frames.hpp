// With [output] movie = true, collapse.gif: an animation of the collapse, one frame every
// [output] movie_interval_tau, drawn by gnuplot's animated GIF terminal at the end of the run. The
// frame is fixed for the whole movie (every sample's deposit, deposit_frame.hpp) and the colour
// scale too; grains beyond the frame are counted in each frame's title. The frames' data is kept
// beside it (collapse_movie.dat, and collapse_movie_polygons.dat when there are polygon grains,
// with collapse.gp) so that the movie can be restyled.
#pragma once

#include <vector>

#include "experiments/column/collapse_observer.hpp"
#include "output/figures.hpp"

namespace gc {

class MovieFrames : public CollapseObserver {
 public:
  explicit MovieFrames(double interval_tau) : interval_tau_(interval_tau) {}
  void sample(const CollapseContext& c, const CollapseSample& s) override;
  void finish(const CollapseContext& c, const CollapseSummary& s) override;
  void save(StateWriter& w) override;
  void resume(const CollapseContext& c, StateReader& r) override;

 private:
  struct Frame {
    double tau;
    GrainOutlines grains;
  };
  double interval_tau_;
  double next_tau_ = 0;
  std::vector<Frame> frames_;
  FrameBox box_{1e300, -1e300, 0, 0};  // the union of the samples' deposits
};

}  // namespace gc
