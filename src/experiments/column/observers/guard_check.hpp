// The numerical guard (engine/guard.hpp) every 500 steps and at the end: a run that goes bad stops
// with the step, the grain and the cause, and its files stay .part.
#pragma once

#include "engine/guard.hpp"
#include "experiments/column/collapse_observer.hpp"

namespace gc {

class GuardCheck : public CollapseObserver {
 public:
  explicit GuardCheck(double dt_bound_s) : dt_bound_s_(dt_bound_s) {}
  void start(const CollapseContext& c) override;
  long long checkInterval() const override { return 500; }
  void check(const CollapseContext& c) override { checkWorld(c.world, limits_); }
  /// Before any frame is written (the final one among them).
  void frame(const CollapseContext& c, const std::string&) override { checkWorld(c.world, limits_); }

 private:
  double dt_bound_s_;
  GuardLimits limits_;
};

}  // namespace gc
