// Tangential force slot (thesis Eqs. 4.11-4.12): none, or a spring with history capped by Coulomb.
//
// History: the tangential displacement xi of grain a relative to b accumulates while the grains
// touch, Ft = -kt xi - gamma_t vt. When |Ft| would exceed mu Fn the contact slides: Ft = mu Fn in
// the direction of the trial force, and xi is set back so that the spring alone holds that force
// (the LIGGGHTS rule). Friction needs compression: the cap uses max(Fn, 0), so the small pull of
// the normal damping at the end of a contact makes no grip (LIGGGHTS uses |Fn| there).
//
// A slot describes itself: kHistory doubles of history per contact, and whether its force makes a
// torque about a centred circle's centre (kTorque: it acts along t at the contact point).
#pragma once

#include <cmath>

#include "engine/contact/contact_input.hpp"

namespace gc {

struct TangentialNone {
  static constexpr const char* kName = "none";
  static constexpr int kHistory = 0;
  static constexpr bool kTorque = false;
  [[gnu::always_inline]] static double force(double* /*history*/, const ContactInput&, const NormalOutput&, double) { return 0.0; }
};

struct TangentialHistory {
  static constexpr const char* kName = "history";
  static constexpr int kHistory = 1;  // the tangential displacement xi of a relative to b, metres
  static constexpr bool kTorque = true;
  /// Force on grain a along t; `xi_m` is this contact's history.
  [[gnu::always_inline]] static double force(double* xi_m, const ContactInput& c, const NormalOutput& n, double friction) {
    double xi = *xi_m + c.slide_m_s * c.dt_s;
    double ft = -n.kt_N_m * xi - n.gamma_t_kg_s * c.slide_m_s;
    const double cap = friction * (n.fn_N > 0 ? n.fn_N : 0.0);
    if (std::fabs(ft) > cap) {
      ft = std::copysign(cap, ft);
      xi = -ft / n.kt_N_m;
    }
    *xi_m = xi;
    return ft;
  }
};

}  // namespace gc
