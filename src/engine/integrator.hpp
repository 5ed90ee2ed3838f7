// Velocity Verlet (thesis Eqs. 4.6-4.7), split as kick (half step) - drift - force - kick.
//
// Eq. 4.7 as printed, v^{k+1} = v^k + dt (f^k + f^{k+1})/2, lacks the mass: the velocity update is
// dt (f^k + f^{k+1}) / (2 m_i). The damping and friction forces depend on velocity, which is not
// known at t_{k+1} when f^{k+1} is computed; as LAMMPS and LIGGGHTS do, the forces see the half-step
// velocity v^{k+1/2} = v^k + dt f^k / (2 m). Rotation is integrated the same way (Eq. 4.2).
#pragma once

#include <vector>

#include "engine/grain_store.hpp"

namespace gc {

/// v += dt/2 F/m (and omega += dt/2 torque/I when `rotation`) for the bodies in `bodies` (the
/// grains not frozen: freezing.hpp), or for every body when it is null.
void halfKick(GrainStore& g, double dt_s, bool rotation, const std::vector<int>* bodies = nullptr);
/// x += dt v (and angle += dt omega when `rotation`), for the same bodies.
void drift(GrainStore& g, double dt_s, bool rotation, const std::vector<int>* bodies = nullptr);

}  // namespace gc
