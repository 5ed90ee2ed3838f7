// How well a time step conserves energy: a closed box of elastic (e = 1), frictionless grains
// under gravity, run for a number of steps at a given number of steps per contact.
#pragma once

#include "engine/material.hpp"

namespace gc {

/// The largest |E(t) - E(0)| / E(0) over `steps` steps (checked every 100) of 30 grains of
/// diameter d moving at up to `speed_m_s` in a 12 d box, at dt = t_c(3 speed) / steps_per_contact.
double elasticBoxDrift(const Material& m, double diameter_m, double speed_m_s, double steps_per_contact,
                       int steps);

}  // namespace gc
