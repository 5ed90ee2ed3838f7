// The forces one contact puts on its two bodies, kept apart from the bodies until they are added:
// what lets contacts be computed on several threads and still give the serial loop's sums.
#pragma once

#include "engine/grain_store.hpp"

namespace gc {

/// What one contact does to its two bodies: the force on a (its opposite acts on b) and the
/// torque on each. The assembler fills it; the caller adds it to the bodies (addTo), at once in a
/// serial loop, or later, in pair order, when the contacts were computed by several threads: the
/// same additions in the same order, so the result does not depend on the thread count.
struct BodyForces {
  double fx_N = 0, fy_N = 0;
  double torque_a_N_m = 0, torque_b_N_m = 0;

  /// b < 0: a wall (nothing to push on).
  void addTo(GrainStore& g, int a, int b, bool rotation) const {
    g.fx_N[a] += fx_N;
    g.fy_N[a] += fy_N;
    if (rotation) g.torque_N_m[a] += torque_a_N_m;
    if (b >= 0) {
      g.fx_N[b] -= fx_N;
      g.fy_N[b] -= fy_N;
      if (rotation) g.torque_N_m[b] -= torque_b_N_m;
    }
  }
};

}  // namespace gc
