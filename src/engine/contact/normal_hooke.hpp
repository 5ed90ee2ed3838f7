// Normal slot: linear spring-dashpot, the alternative to Hertz (thesis section 4.2, "Hooke").
//
// As in LIGGGHTS' `model hooke`, the stiffness is that of a Hertz contact at a characteristic
// impact speed V, so that both laws give the same largest overlap at V:
//   kn = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5),
//   gamma_n = -2 beta sqrt(m* kn)   (the exact restitution e of a linear damped oscillator),
// and a tangential spring kt = 2/7 kn with the same damping ratio. 2/7 makes the tangential
// oscillation of a sphere (effective mass 2/7 m) as fast as the normal one, so one dt resolves both.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/contact/contact_input.hpp"
#include "engine/contact/contact_model.hpp"
#include "engine/material.hpp"

namespace gc {

struct NormalHooke {
  static constexpr const char* kName = "hooke";

  struct Params {
    double Ystar_Pa, beta, velocity_m_s;
    bool clamp;
  };

  static Params params(const PairMaterial& m, const ContactModel& model) {
    return {m.Ystar_Pa, m.beta, model.hooke_velocity_m_s, model.clamp_normal_force};
  }

  static double stiffness(const Params& p, double Rstar_m, double mstar_kg) {
    // The pow() is most of a Hooke contact's arithmetic, and in a column of one grain size every
    // pair has the same R* and m*: the last result is kept per thread and returned when the same
    // inputs come again (the same bits, so runs are unchanged).
    struct Last {
      double Rstar_m = -1, mstar_kg = -1, Ystar_Pa = -1, velocity_m_s = -1, k = 0;
    };
    thread_local Last last;
    if (Rstar_m == last.Rstar_m && mstar_kg == last.mstar_kg && p.Ystar_Pa == last.Ystar_Pa &&
        p.velocity_m_s == last.velocity_m_s)
      return last.k;
    const double sr = std::sqrt(Rstar_m);
    const double k = 16.0 / 15.0 * sr * p.Ystar_Pa *
                     std::pow(15.0 * mstar_kg * p.velocity_m_s * p.velocity_m_s / (16.0 * sr * p.Ystar_Pa), 0.2);
    last = {Rstar_m, mstar_kg, p.Ystar_Pa, p.velocity_m_s, k};
    return k;
  }

  [[gnu::always_inline]] static NormalOutput force(const Params& p, const ContactInput& c) {
    const double kn = stiffness(p, c.Rstar_m, c.mstar_kg);
    const double kt = 2.0 / 7.0 * kn;
    double fn = kn * c.overlap_m - 2.0 * p.beta * std::sqrt(c.mstar_kg * kn) * c.approach_m_s;
    if (p.clamp) fn = std::max(fn, 0.0);
    return {fn, kn, kt, -2.0 * p.beta * std::sqrt(c.mstar_kg * kt)};
  }

  static double energy(const Params& p, double overlap_m, double Rstar_m, double mstar_kg) {
    return 0.5 * stiffness(p, Rstar_m, mstar_kg) * overlap_m * overlap_m;
  }

  /// Half period of the damped oscillator: pi sqrt(m* / kn) / sqrt(1 - beta^2), at any speed.
  static double contactTime_s(const PairMaterial& m, const ContactModel& model, double mstar_kg,
                              double Rstar_m, double /*v_m_s*/) {
    const double kn = stiffness(params(m, model), Rstar_m, mstar_kg);
    return 3.14159265358979323846 * std::sqrt(mstar_kg / kn) / std::sqrt(1 - m.beta * m.beta);
  }
};

}  // namespace gc
