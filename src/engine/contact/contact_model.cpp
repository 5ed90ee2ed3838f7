#include "engine/contact/contact_model.hpp"

namespace gc {

std::string describe(const ContactModel& m) {
  std::string s = m.normal == NormalLaw::Hertz ? "hertz" : "hooke";
  s += m.clamp_normal_force ? " (Fn clamped >= 0)" : "";
  s += m.tangential == TangentialLaw::History ? " + tangential history" : " + no tangential force";
  s += m.rolling == RollingLaw::ElasticPlastic ? " + rolling resistance (elastic-plastic)" : "";
  return s;
}

}  // namespace gc
