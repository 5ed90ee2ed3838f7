#include "engine/motion_bound.hpp"

#include <algorithm>
#include <cmath>

namespace gc {

void MotionBound::reset(const GrainStore& g, double limit_m) {
  limit_m_ = limit_m;
  anchor_x_m_ = g.x_m;
  anchor_y_m_ = g.y_m;
  anchor_angle_rad_ = g.angle_rad;
  moved_m_.assign(g.bodyCount(), 0.0);
}

bool MotionBound::update(const GrainStore& g) {
  const std::size_t n = g.bodyCount();
  double largest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = std::fabs(g.x_m[i] - anchor_x_m_[i]) + std::fabs(g.y_m[i] - anchor_y_m_[i]) +
                     g.reach_m[i] * std::fabs(g.angle_rad[i] - anchor_angle_rad_[i]);
    moved_m_[i] = m;
    largest = std::max(largest, m);
  }
  if (largest <= limit_m_) return false;
  reset(g, limit_m_);
  return true;
}

void MotionBound::save(StateWriter& w) const {
  w.tag("motion bound");
  w.putVector(anchor_x_m_);
  w.putVector(anchor_y_m_);
  w.putVector(anchor_angle_rad_);
  w.putVector(moved_m_);
  w.put(limit_m_);
}

void MotionBound::restore(StateReader& r) {
  r.expectTag("motion bound");
  const std::size_t n = anchor_x_m_.size();
  anchor_x_m_ = r.getVector<double>(n, "the anchors' x");
  anchor_y_m_ = r.getVector<double>(n, "the anchors' y");
  anchor_angle_rad_ = r.getVector<double>(n, "the anchors' angles");
  moved_m_ = r.getVector<double>(n, "the motion bounds");
  limit_m_ = r.get<double>();
}

}  // namespace gc
