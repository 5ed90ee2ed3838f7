// Normal slot: Hertz force with restitution-derived damping (thesis Eq. 4.10 with the Hertz
// stiffness of section 4.2), in the form LIGGGHTS' `model hertz` uses:
//   Sn = 2 Y* sqrt(R* dn),  St = 8 G* sqrt(R* dn),  kn = 4/3 Y* sqrt(R* dn),
//   gamma_n = -2 sqrt(5/6) beta sqrt(Sn m*),  gamma_t = -2 sqrt(5/6) beta sqrt(St m*),
//   Fn = kn dn + gamma_n vn,  kt = St.
// By default Fn is not clamped (LIGGGHTS' limitForce is off by default): the damping may pull at
// the end of a contact, and then the rebound ratio equals the input e at any impact speed.
// With `clamp` (Fn >= 0) the effective restitution is higher (about 0.55 for e = 0.5).
//
// A normal slot describes itself: its force, its elastic energy and its contact time (which the
// time-step chooser divides by steps_per_contact).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/contact/contact_input.hpp"
#include "engine/contact/contact_model.hpp"
#include "engine/material.hpp"

namespace gc {

/// Hertz contact duration of an undamped impact at relative speed v:
/// t_c = 2 (delta_max / v) * integral_0^1 dx / sqrt(1 - x^(5/2)) = 2.868 (m*^2 / (R* Y*^2 v))^(1/5),
/// the "2.87" of the literature (normal_hertz.cpp).
double hertzContactTime_s(double mstar_kg, double Rstar_m, double Ystar_Pa, double v_m_s);

/// Largest overlap of that impact: (15 m* v^2 / (16 Y* sqrt(R*)))^(2/5).
double hertzMaxOverlap_m(double mstar_kg, double Rstar_m, double Ystar_Pa, double v_m_s);

struct NormalHertz {
  static constexpr const char* kName = "hertz";

  struct Params {
    double Ystar_Pa, Gstar_Pa, beta;
    // The least normal force: 0 with `clamp`, -infinity without (std::max(fn, -inf) is fn, to the
    // bit). A number, not a flag: a flag's branch in the force kept a loop of contacts from being
    // vectorised by GCC 12 ("no vectype" for the flag, docs/performance.md).
    double fn_floor_N;
    double st_over_sn_sqrt;  // sqrt(St / Sn) = sqrt(4 G* / Y*): saves a square root per contact
  };

  static Params params(const PairMaterial& m, const ContactModel& model) {
    return {m.Ystar_Pa, m.Gstar_Pa, m.beta,
            model.clamp_normal_force ? 0.0 : -std::numeric_limits<double>::infinity(),
            std::sqrt(4 * m.Gstar_Pa / m.Ystar_Pa)};
  }

  [[gnu::always_inline]] static NormalOutput force(const Params& p, const ContactInput& c) {
    constexpr double k = 1.8257418583505538;  // 2 sqrt(5/6)
    const double sqrt_rd = std::sqrt(c.Rstar_m * c.overlap_m);
    const double sn = 2.0 * p.Ystar_Pa * sqrt_rd;
    const double st = 8.0 * p.Gstar_Pa * sqrt_rd;
    const double kn = (4.0 / 3.0) * p.Ystar_Pa * sqrt_rd;
    const double gamma_n = -k * p.beta * std::sqrt(sn * c.mstar_kg);
    const double fn = std::max(kn * c.overlap_m + gamma_n * c.approach_m_s, p.fn_floor_N);
    return {fn, sn, st, gamma_n * p.st_over_sn_sqrt};
  }

  /// Elastic energy stored in a contact: the integral of kn dn d(dn) = 8/15 Y* sqrt(R*) dn^(5/2).
  static double energy(const Params& p, double overlap_m, double Rstar_m, double /*mstar*/) {
    return (8.0 / 15.0) * p.Ystar_Pa * std::sqrt(Rstar_m) * std::pow(overlap_m, 2.5);
  }

  /// Duration of an undamped impact at relative speed v (hertzContactTime_s above).
  static double contactTime_s(const PairMaterial& m, const ContactModel& model, double mstar_kg,
                              double Rstar_m, double v_m_s);
};

}  // namespace gc
