// How far each grain may have moved since a common reference pose (its anchor): a bound on the
// displacement of every point of the grain, used to skip the narrow phase of pairs that are
// known to be apart.
//
// A point at distance r from a grain's centre moves by at most |dx| + |dy| + r |d angle| when the
// grain moves by (dx, dy) and turns by d angle (a rotation moves it along a chord of length
// 2 r |sin(d angle / 2)| <= r |d angle|). With reach = the grain's farthest point from its centre,
//   moved_i = |x_i - X_i| + |y_i - Y_i| + reach_i |angle_i - A_i|
// bounds the displacement of all its points from the anchor pose (X_i, Y_i, A_i).
//
// A pair found apart by a separation s (a lower bound on the gap between the two shapes) with its
// grains at moved_a', moved_b' stores  s - moved_a' - moved_b'  (PairList::apart_m). Each point of
// grain i has since moved by at most moved_i' + moved_i (triangle inequality through the anchor),
// so while moved_a + moved_b < the stored value the gap is still open: the pair does not touch and
// its contact is skipped, with the same result as computing it. Any change of position counts,
// however it was made, since the bound is measured from the anchor, not summed over steps.
//
// When some grain has moved farther than `limit` from its anchor every anchor is reset to the
// current pose (and every stored value becomes stale, so the caller forgets them): the stored
// margins of a long epoch would otherwise shrink to nothing.
#pragma once

#include "engine/state_stream.hpp"

#include <vector>

#include "engine/grain_store.hpp"

namespace gc {

class MotionBound {
 public:
  /// Anchors every grain at its current pose; `limit_m` is the largest bound before the anchors
  /// are reset.
  void reset(const GrainStore& g, double limit_m);
  /// Recomputes every grain's bound from its anchor. When the largest exceeds the limit, resets
  /// the anchors and returns true: the caller must then forget every stored separation.
  bool update(const GrainStore& g);
  /// The bound of every grain, m (indexed by body).
  const double* moved_m() const { return moved_m_.data(); }

  /// Checkpoints (world_state.cpp): the anchors, bounds and limit.
  void save(StateWriter& w) const;
  void restore(StateReader& r);

 private:
  std::vector<double> anchor_x_m_, anchor_y_m_, anchor_angle_rad_, moved_m_;
  double limit_m_ = 0;
};

}  // namespace gc
