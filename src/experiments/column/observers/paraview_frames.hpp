// [output] paraview = true: paraview/grains_<frame>.vtp and contacts_<frame>.vtp at every
// snapshot time and at the end, and with [output] paraview_interval_tau > 0 one frame that often
// besides (named step_<step>, at the first sample past each multiple), collected in paraview/collapse.pvd (a time series; the grains are
// part 0, the contacts part 1). Grains are points, one per shape (circle or capsule core centre),
// with radius_m, half_length_m, axis_rad (a capsule's core direction), grain, kind (0 circle,
// 1 sphere of a glued grain, 2 capsule, 3 rounded polygon: radius_m its bounding radius; polygons
// read as 0), velocity_m_s, omega_rad_s, speed_m_s; contacts are lines
// between the shapes (or from a shape to the wall) with fn_N, ft_N, overlap_m and normal.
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
  void write(const CollapseContext& c, const std::string& name);
  double interval_tau_;
  double next_tau_ = 0;
  std::vector<PvdEntry> entries_;
};

/// The grains and contacts of a world as ParaView data (also used by tests).
VtpData grainPoints(const World& world);
VtpData contactLines(const World& world);

}  // namespace gc
