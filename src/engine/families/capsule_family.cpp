#include "engine/families/capsule_family.hpp"

#include <stdexcept>

namespace gc {

GrainShape capsuleGrain(double elongation, double diameter_m) {
  GrainShape s;
  s.parts.push_back(capsulePart(0.0, 0.0, 0.0, 0.5 * (elongation - 1) * diameter_m, 0.5 * diameter_m));
  return s;
}

GrainKind capsuleKind(double e) {
  if (!(e >= 1 && e <= CapsuleKind::kMaxElongation))
    throw std::invalid_argument("capsule" + kindNumber(e) + ": " + grainKindForms());
  if (e == 1) return circleKind();
  return GrainKind(GrainFamily::Capsule, {e, 0}, e);
}

bool CapsuleKind::parse(const std::string& name, GrainKind* kind) {
  double e = 0;
  if (!readKindNumberAfter(name, "capsule", &e)) return false;
  *kind = kindOfName(name, [&] { return capsuleKind(e); });
  return true;
}

}  // namespace gc
