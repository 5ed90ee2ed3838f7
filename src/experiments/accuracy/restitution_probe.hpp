// The restitution a time step actually gives: a head-on collision of two grains of the scene's
// material at a given number of steps per contact, measured like Chung & Ooi's benchmark 3.
#pragma once

#include "engine/contact/contact_model.hpp"
#include "engine/material.hpp"
#include "engine/shapes.hpp"

namespace gc {

/// Rebound ratio of two equal spheres of diameter d meeting at relative speed v, with
/// dt = t_c(v) / steps_per_contact.
double measuredRestitution(const Material& m, const ContactModel& law, MassModel model, double diameter_m,
                           double v_m_s, double steps_per_contact);

}  // namespace gc
