// A contact law: one normal, one tangential and one rolling slot, chosen by the scene and
// combined at compile time. Everything the engine needs to know about the law derives from what
// the slots declare about themselves:
//   kHistory  doubles of history per contact (tangential first, then rolling; 0 costs nothing),
//   kTorque   whether a contact between two centred circles makes a torque (then rotation is
//             integrated; off-centre and non-circular shapes make torques whatever the law),
//   energy, contact time: from the normal slot.
// visitLaw() turns the scene's runtime choice (ContactModel) into the one instantiation it needs.
#pragma once

#include <string>

#include "engine/contact/contact_model.hpp"
#include "engine/contact/normal_hertz.hpp"
#include "engine/contact/normal_hooke.hpp"
#include "engine/contact/rolling_resistance.hpp"
#include "engine/contact/tangential_history.hpp"
#include "engine/material.hpp"

namespace gc {

template <class N, class T, class R>
struct ContactLaw {
  using Normal = N;
  using Tangential = T;
  using Rolling = R;
  static constexpr int kHistory = T::kHistory + R::kHistory;
  static constexpr int kRollingOffset = T::kHistory;  // where the rolling history starts
  static constexpr bool kTorque = T::kTorque || R::kTorque;

  /// Everything a contact between two materials needs, evaluated once per step.
  struct Params {
    typename N::Params normal;
    double friction, rolling_friction;
  };
  static Params params(const PairMaterial& m, const ContactModel& model) {
    return {N::params(m, model), m.friction, m.rolling_friction};
  }

  static std::string name() {
    return std::string(N::kName) + " + tangential " + T::kName + " + rolling " + R::kName;
  }
};

/// Calls f(ContactLaw<N, T, R>{}) for the slots `m` names.
template <class F>
decltype(auto) visitLaw(const ContactModel& m, F&& f) {
  auto withRolling = [&](auto n, auto t) -> decltype(auto) {
    using N = decltype(n);
    using T = decltype(t);
    if (m.rolling == RollingLaw::ElasticPlastic) return f(ContactLaw<N, T, RollingElasticPlastic>{});
    return f(ContactLaw<N, T, RollingNone>{});
  };
  auto withTangential = [&](auto n) -> decltype(auto) {
    if (m.tangential == TangentialLaw::History) return withRolling(n, TangentialHistory{});
    return withRolling(n, TangentialNone{});
  };
  if (m.normal == NormalLaw::Hooke) return withTangential(NormalHooke{});
  return withTangential(NormalHertz{});
}

/// Contact time of the scene's normal slot for a pair of effective mass m* and radius R*.
inline double contactTime_s(const ContactModel& model, const PairMaterial& m, double mstar_kg, double Rstar_m,
                            double v_m_s) {
  if (model.normal == NormalLaw::Hooke) return NormalHooke::contactTime_s(m, model, mstar_kg, Rstar_m, v_m_s);
  return NormalHertz::contactTime_s(m, model, mstar_kg, Rstar_m, v_m_s);
}

}  // namespace gc
