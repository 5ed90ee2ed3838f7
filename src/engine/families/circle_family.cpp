#include "engine/families/circle_family.hpp"

#include <stdexcept>

namespace gc {

GrainShape circleGrain(double diameter_m) {
  GrainShape s;
  s.parts.push_back(circlePart(0.0, 0.0, 0.5 * diameter_m));
  return s;
}

GrainShape gluedGrain(int k, double diameter_m) {
  GrainShape s;
  for (int i = 0; i < k; ++i) {
    const double x = (i - 0.5 * (k - 1)) * diameter_m;
    s.parts.push_back(circlePart(x, 0.0, 0.5 * diameter_m));
  }
  return s;
}

GrainKind gluedKind(int k) {
  if (k < 1 || k > GluedKind::kMaxSpheres) throw std::invalid_argument("N" + std::to_string(k) + ": " + grainKindForms());
  if (k == 1) return circleKind();
  return GrainKind(GrainFamily::Glued, {static_cast<double>(k), 0}, k);
}

bool CircleKind::parse(const std::string& name, GrainKind* kind) {
  if (name != "circle") return false;
  *kind = circleKind();
  return true;
}

bool GluedKind::parse(const std::string& name, GrainKind* kind) {
  // "N" and one to three digits.
  if (name.size() < 2 || name[0] != 'N') return false;
  for (std::size_t i = 1; i < name.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  if (name.size() > 4) refuseGrainKind(name);
  *kind = gluedKind(std::stoi(name.substr(1)));
  return true;
}

}  // namespace gc
