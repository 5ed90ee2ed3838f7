// Rolling slot: none, or the elastic-plastic spring torque of Ai, Chen, Rotter & Ooi (2011, Powder
// Technology 206, 269), "model type C" without its viscous part:
//   Mr <- Mr - kr (omega_a - omega_b) dt,  kr = 2.25 kn mu_r^2 R*^2,  |Mr| <= mu_r R* Fn.
// Unlike a constant torque opposed to the spin, the spring holds a resting grain still instead of
// making it chatter, and it stops grains rolling away from the deposit for ever.
#pragma once

#include <cmath>

#include "engine/contact/contact_input.hpp"

namespace gc {

struct RollingNone {
  static constexpr const char* kName = "none";
  static constexpr int kHistory = 0;
  static constexpr bool kTorque = false;
  [[gnu::always_inline]] static double torque(double* /*history*/, const ContactInput&, const NormalOutput&, double) { return 0.0; }
};

struct RollingElasticPlastic {
  static constexpr const char* kName = "elastic_plastic";
  static constexpr int kHistory = 1;  // the spring torque, N m
  static constexpr bool kTorque = true;
  /// Torque on grain a (grain b gets the opposite); `spring_N_m` is this contact's history.
  [[gnu::always_inline]] static double torque(double* spring_N_m, const ContactInput& c, const NormalOutput& n, double mu_r) {
    const double kr = 2.25 * n.kn_tangent_N_m * mu_r * mu_r * c.Rstar_m * c.Rstar_m;
    double mr = *spring_N_m - kr * c.spin_rad_s * c.dt_s;
    const double cap = mu_r * c.Rstar_m * (n.fn_N > 0 ? n.fn_N : 0.0);
    if (std::fabs(mr) > cap) mr = std::copysign(cap, mr);
    *spring_N_m = mr;
    return mr;
  }
};

}  // namespace gc
