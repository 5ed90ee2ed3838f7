#include "experiments/column/observers/guard_check.hpp"

#include "experiments/column/column_world.hpp"

namespace gc {

void GuardCheck::start(const CollapseContext& c) {
  limits_ = columnGuardLimits(c.packing, dt_bound_s_);
  // The total energy may not rise by more than 1% of what the column can release.
  limits_.energy_ceiling_J = energyCeiling(c.world, 0.01);
}

}  // namespace gc
