// Tangential slot (thesis Eqs. 4.11-4.12): none, or a spring with history capped by Coulomb.
//
// The rule is LIGGGHTS 3.8's `tangential history` (src/tangential_model_history.h), the code that
// ran the thesis's gravity study, followed exactly:
//   xi <- xi + vt dt;  Fs = -kt xi  (the spring alone);
//   if |Fs| > mu |Fn|:  Ft = mu |Fn| sign(Fs),  xi = -Ft / kt  (sliding: no dashpot);
//   else:               Ft = Fs - gamma_t vt   (sticking: spring and dashpot).
// Fn is the whole normal force (elastic and damping), and LIGGGHTS takes its absolute value, so the
// small pull of the normal damping at the end of a contact also grips. (LAMMPS' older
// gran/hooke/history tests spring + dashpot against the cap and keeps the dashpot out of the
// spring; the two differ only while a contact slides.)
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
  static double force(double* /*history*/, const ContactInput&, const NormalOutput&, double) { return 0.0; }
};

struct TangentialHistory {
  static constexpr const char* kName = "history";
  static constexpr int kHistory = 1;  // the tangential displacement xi of a relative to b, metres
  static constexpr bool kTorque = true;
  /// Force on grain a along t; `xi_m` is this contact's history.
  static double force(double* xi_m, const ContactInput& c, const NormalOutput& n, double friction) {
    const double xi = *xi_m + c.slide_m_s * c.dt_s;
    const double spring = -n.kt_N_m * xi;
    const double cap = friction * std::fabs(n.fn_N);
    if (std::fabs(spring) > cap) {
      const double ft = std::copysign(cap, spring);
      *xi_m = -ft / n.kt_N_m;
      return ft;
    }
    *xi_m = xi;
    return spring - n.gamma_t_kg_s * c.slide_m_s;
  }
};

}  // namespace gc
