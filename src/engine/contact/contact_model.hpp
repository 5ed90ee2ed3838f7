// Which effect fills each slot of the contact law: the scene's choice.
#pragma once

#include <string>

namespace gc {

enum class NormalLaw { Hertz, Hooke };
enum class TangentialLaw { None, History };
enum class RollingLaw { None, ElasticPlastic };

struct ContactModel {
  NormalLaw normal = NormalLaw::Hertz;
  TangentialLaw tangential = TangentialLaw::History;
  RollingLaw rolling = RollingLaw::None;
  bool clamp_normal_force = false;  // Fn >= 0; raises the effective restitution, see normal_hertz.hpp
  double hooke_velocity_m_s = 1.0;  // characteristic impact speed of the Hooke stiffness
};

std::string describe(const ContactModel& m);

}  // namespace gc
