// The forces one contact puts on its two bodies, kept apart from the bodies until they are added:
// what lets contacts be computed on several threads and still give the serial loop's sums.
#pragma once

#include "engine/grain_store.hpp"

namespace gc {

/// What one contact does to its two bodies: the force on a (its opposite acts on b) and the
/// torque on each. The assembler hands it to a sink below: added to the bodies at once in a
/// serial loop, or kept and added later, in pair order, when the contacts were computed by several
/// threads: the same additions in the same order, so the result does not depend on the thread count.
struct BodyForces {
  double fx_N = 0, fy_N = 0;
  double torque_a_N_m = 0, torque_b_N_m = 0;
};

/// Where a contact's forces go: straight onto its bodies (the serial loop) ...
template <bool kRotation, bool kWall = false>
struct AddToBodies {
  GrainStore& g;
  int a, b;  // b is not read for a wall
  void take(const BodyForces& f) const {
    g.fx_N[a] += f.fx_N;
    g.fy_N[a] += f.fy_N;
    if constexpr (kRotation) g.torque_N_m[a] += f.torque_a_N_m;
    if constexpr (!kWall) {
      g.fx_N[b] -= f.fx_N;
      g.fy_N[b] -= f.fy_N;
      if constexpr (kRotation) g.torque_N_m[b] -= f.torque_b_N_m;
    }
  }
};

/// ... or into the pair's slot, added later in pair order (several threads).
struct KeepInSlot {
  BodyForces& slot;
  void take(const BodyForces& f) const { slot = f; }
};

}  // namespace gc
