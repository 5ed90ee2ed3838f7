// The end of a collapse: the deposit is at rest when, over a window of `window_s`,
//   - its surface profile h(x) (bins of one d) moved by at most `profile_tolerance_m` in any bin,
//   - its top near the axis by at most `top_tolerance_m` and its front by `front_tolerance_m`,
//     comparing the state now with the state at the start of the window, and
//   - at every sample of the window at most `moving_fraction` of its grains were faster than the
//     rest speed (deposit.hpp).
// Comparing the two ends of the window, not every sample, lets a roller that brushes the tip for
// one sample pass without restarting the window; a deposit that creeps changes between the ends.
// The collapse states these in dimensionless terms ([run] rest_* keys: tau, d, fractions of the
// grains, speeds in sqrt(g d)), so that one test holds at every gravity and column size.
#pragma once

#include <deque>

#include "engine/state_stream.hpp"
#include "experiments/column/surface_profile.hpp"

namespace gc {

struct RestRule {
  double window_s = 0;
  double profile_tolerance_m = 0, top_tolerance_m = 0, front_tolerance_m = 0;
  double moving_fraction = 0;
};

/// What the rest test reads of one sample.
struct DepositState {
  double t_s = 0;
  double top_m = 0, front_m = 0;
  double moving_fraction = 0;  // of the deposit's grains
  SurfaceProfile profile;
};

class DepositRestTest {
 public:
  explicit DepositRestTest(const RestRule& rule) : rule_(rule) {}
  /// Feeds the sample at now.t_s (times increasing); true once the deposit is at rest.
  bool update(DepositState now);
  /// The start of the window that ended the run: when the deposit took its final shape.
  double since_s() const { return window_.empty() ? -1 : window_.front().t_s; }
  /// Checkpoints (collapse_checkpoint.hpp): the samples of the window.
  void save(StateWriter& w) const;
  void restore(StateReader& r);

 private:
  RestRule rule_;
  std::deque<DepositState> window_;  // the samples since the last one at or before now - window
};

}  // namespace gc
