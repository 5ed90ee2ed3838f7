// [output] paraview = true: at every snapshot time and at the end, and with [output]
// paraview_interval_tau > 0 one frame that often besides (named step_<step>, at the first sample
// past each multiple), three files in paraview/, collected in paraview/collapse.pvd (a time series,
// one entry per time and part):
//   grains_<frame>.vtp (part 0): a point per shape (a circle's centre, a capsule's or polygon's
//     centre) with radius_m, half_length_m, axis_rad (a capsule's core direction), grain, kind,
//     velocity_m_s, omega_rad_s, speed_m_s, force_N and torque_N_m (the grain's, gravity included);
//   contacts_<frame>.vtp (part 1): a line per contact between the shapes (or from a shape to the
//     wall) with fn_N, ft_N, overlap_m, normal, contact_point_m, normal_force_N and
//     tangential_force_N (vectors), branch_m, grain_i and grain_j;
//   outlines_<frame>.vtp (part 2): each shape's boundary as a polygon (shape_boundary.hpp) with
//     grain, kind, kind_name, velocity_m_s, speed_m_s and omega_rad_s per polygon.
// kind: 0 circle, 1 circle of a glued grain, 2 capsule, 3 rounded polygon, 4 polygon (each
// family's kParaviewKind), kind_name its name.
#pragma once

#include <vector>

#include "experiments/column/collapse_observer.hpp"
#include "output/paraview_writer.hpp"

namespace gc {

class ParaViewFrames : public CollapseObserver {
 public:
  explicit ParaViewFrames(double interval_tau = 0) : interval_tau_(interval_tau) {}
  void start(const CollapseContext& c) override;
  void sample(const CollapseContext& c, const CollapseSample& s) override;
  void frame(const CollapseContext& c, const std::string& name) override;
  void finish(const CollapseContext& c, const CollapseSummary& s) override;
  void save(StateWriter& w) override;
  void resume(const CollapseContext& c, StateReader& r) override;

 private:
  void write(const CollapseContext& c, const std::string& name, bool interval);
  double interval_tau_;
  double next_tau_ = 0;
  std::vector<PvdEntry> entries_;
};

inline constexpr int kGluedCircleKind = 1;
inline constexpr int kParts = 3;
inline const char* const kPartPrefix[kParts] = {"grains_", "contacts_", "outlines_"};

/// The grains, contacts and grain boundaries of a world as ParaView data (also used by tests).
VtpData grainPoints(const World& world);
VtpData contactLines(const World& world);
VtpData grainBoundaries(const World& world);

}  // namespace gc
