// Measuring the deposit: its top near the axis, which grains are the deposit and which left it,
// and its fronts.
//
// Without rolling resistance disks that leave the front roll on the floor for ever, alone or as
// trains (often two layers: floor grains with grains in their hollows, counter-rotating like gears
// and slipping, so that two-layer trains slow down and stop), and trains join and leave the main
// contact cluster as they brush its tip, knock its grains or stop against it. So the
// deposit is followed in time, sample after sample (DepositTracker):
//   - grains closer than a gap (0.05 d) are connected; while the deposit flows it is the largest
//     connected group of the grains that have not escaped (during the flow nothing escapes: a tall
//     column's falling grains and a thin current part and touch again);
//   - it has stopped when at most `stopped_fraction` of its grains are faster than the rest speed;
//     its grains that still move are then trains pulling away from its tip or grains a train
//     knocked, and are taken out of it (the still grains beyond a knocked one stay in it);
//   - once it has stopped, a grain outside it in a small group (a train or a lone grain: at most 1%
//     of the grains or 20) for longer than the escape time (0.5 tau) has escaped: a train that
//     touches the tip later, stops against it or leans on it does not count, nor does anything
//     beyond it;
//   - if the deposit flows again (a knock), an escaped grain that is still and pressed against
//     (overlapping) a grain of the deposit is buried in it and comes back;
//   - the front x_f is the edge of the deposit's settled grains: those that have been in it without
//     a break for the settle time (0.5 tau) once it had stopped (the grains of the flow count from
//     the start). A train that stops against the tip or brushes it, and the tip grains that a
//     creeping tip sets moving one sample and still the next, move the front only once they have
//     stayed (without it the front of a 2000-grain a = 6 column flickered by 4 d between
//     samples while its tip crept, and the run ended on a front that later lost those grains).
// Everything that is not the deposit is reported (number, mass fraction, farthest edge), and the
// main cluster's front (the front of earlier versions, with whatever touches it) is kept for
// comparison.
#pragma once

#include <vector>

#include "engine/world.hpp"

namespace gc {

/// h_m: the top (highest point of any circle) of the grains whose circle centres lie within
/// `half_band_m` of x = axis_m; 0 when none does.
double topNearAxis(const World& world, double axis_m, double half_band_m);

struct DepositRule {
  double gap_m = 0;           // grains closer than this are connected (the collapse uses 0.05 d)
  double rest_speed_m_s = 0;  // a grain slower than this is still
  double escape_time_s = 0;   // outside the deposit for longer than this: escaped
  double settle_time_s = 0;   // in the deposit without a break for this long: counts for the front
  double stopped_fraction = 0;  // at most this fraction of the deposit moves: it has stopped
  // Only grains in groups of at most max(small_group_grains, small_group_fraction N) grains can
  // leave: trains and lone grains, not a piece of a thin deposit that parted from the main one.
  int small_group_grains = 20;
  double small_group_fraction = 0.01;
};

/// The left and right outermost grain edges of a group of grains.
struct Extent {
  double left_m = 0, right_m = 0;
  /// The front measured from x0 = 0: the half extent when the column spread to both sides, the
  /// right edge when it spread from a wall at x = 0 (gate release).
  double front_m(bool symmetric) const { return symmetric ? 0.5 * (right_m - left_m) : right_m; }
};

struct Deposit {
  std::vector<int> bodies;  // the deposit's grains (body indices, ascending)
  Extent deposit;           // the edges of its settled grains: the run-out x_f
  int settled_grains = 0;   // the grains of the deposit that count for its front
  Extent cluster;           // the largest connected group of all grains, escaped ones included
  Extent all;               // every grain
  int cluster_grains = 0;
  int escaped_grains = 0;   // grains not in the deposit
  double escaped_mass_fraction = 0;
  int moving_grains = 0;    // grains of the deposit (before the moving ones are taken out) faster than the rest speed
  double moving_fraction = 1;  // ... and their fraction
  bool stopped = false;     // moving_fraction <= stopped_fraction: the moving grains were taken out
};

/// Follows the deposit through a run: call update() at every sample, in time order.
class DepositTracker {
 public:
  explicit DepositTracker(const DepositRule& rule) : rule_(rule) {}
  Deposit update(const World& world);
  /// Checkpoints (collapse_checkpoint.hpp): what the tracker remembers of the earlier samples.
  void save(StateWriter& w) const;
  void restore(StateReader& r);

 private:
  DepositRule rule_;
  std::vector<double> outside_since_s_;  // per body: since when it is outside the deposit (< 0: in it)
  std::vector<char> escaped_;
  std::vector<double> in_since_s_;  // per body: since when it is in the deposit without a break (NaN: out)
  bool first_sample_ = true;
  bool stopped_ = false;  // the deposit of the last sample had stopped
};

/// The outermost grain edges of the listed bodies (every sphere of a glued grain, both caps of a
/// capsule).
Extent extentOf(const World& world, const std::vector<int>& bodies);

}  // namespace gc
