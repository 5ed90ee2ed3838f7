// Measuring the deposit: its top near the axis, its main cluster and fronts, whether it is at rest.
//
// Without rolling resistance, grains that leave the front roll on the floor for a very long time,
// so the run-out and the end of the run are defined on the main deposit: the largest cluster of
// grains connected by touching contacts, not on the farthest grain.
#pragma once

#include <vector>

#include "engine/world.hpp"

namespace gc {

/// h_m: the top (highest point of any circle) of the grains whose circle centres lie within
/// `half_band_m` of x = axis_m; 0 when none does.
double topNearAxis(const World& world, double axis_m, double half_band_m);

/// Bodies of the largest cluster of grains connected by grain-grain contacts, where two circles
/// count as in contact when their gap is below `gap_m`. A small gap (the default collapse uses
/// 0.05 d) keeps the front of a flowing deposit from flickering as its grains touch and part;
/// with gap_m = 0 only touching grains connect.
std::vector<int> mainCluster(const World& world, double gap_m = 0);

struct Fronts {
  double left_m = 0, right_m = 0;  // outermost circle edges of the cluster
};
Fronts clusterFronts(const World& world, const std::vector<int>& bodies);

/// Translational kinetic energy of the listed bodies.
double translationalKineticEnergy_J(const World& world, const std::vector<int>& bodies);

/// The rest criterion: energy below a threshold continuously for a given time.
class RestDetector {
 public:
  RestDetector(double threshold_J, double hold_s) : threshold_J_(threshold_J), hold_s_(hold_s) {}
  /// Feeds the energy at time t; returns true once it has stayed below the threshold for hold_s.
  bool update(double t_s, double energy_J);
  /// When the energy last went below the threshold (the time to rest once update() is true).
  double since_s() const { return since_s_; }

 private:
  double threshold_J_, hold_s_;
  double since_s_ = -1;
};

/// The shape criterion: the deposit's top and front have each stayed within a tolerance of their
/// values at the start of a window for a given time. Without rolling resistance the edge grains of
/// a 2D deposit of disks keep rolling for a very long time (slowly, in small trains on the floor)
/// and its kinetic energy never falls below a strict threshold, while its shape has long stopped
/// changing at the scale of a grain; this criterion ends such runs.
class ShapeRestDetector {
 public:
  ShapeRestDetector(double top_tolerance_m, double front_tolerance_m, double hold_s)
      : top_tol_(top_tolerance_m), front_tol_(front_tolerance_m), hold_s_(hold_s) {}
  bool update(double t_s, double top_m, double front_m);
  double since_s() const { return since_s_; }

 private:
  double top_tol_, front_tol_, hold_s_;
  double since_s_ = -1, top_ = 0, front_ = 0;
};

}  // namespace gc
