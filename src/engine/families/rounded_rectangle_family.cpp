#include "engine/families/rounded_rectangle_family.hpp"

#include <cmath>
#include <stdexcept>

namespace gc {

namespace {

// The core's length and width over d.
struct Core {
  double length, width;
};
Core coreOf(double e, double f) { return {e - 2 * f, 1 - 2 * f}; }

}  // namespace

GrainShape roundedRectangleGrain(double e, double f, double d) {
  const Core c = coreOf(e, f);
  GrainShape s;
  s.parts.push_back(roundedPolygonPart({rectangle(c.length * d, c.width * d), f * d}));
  return s;
}

GrainKind roundedRectangleKind(double e, double f) {
  if (!(e > 1 && e <= CapsuleKind::kMaxElongation) || !(f > 0 && f < 0.5))
    throw std::invalid_argument("roundrect" + kindNumber(e) + "r" + kindNumber(f) + ": " + grainKindForms());
  return GrainKind(GrainFamily::RoundedRectangle, {e, f}, e);
}

double RoundedRectangleKind::boundingInDiameters(const GrainKind& k) {
  const Core c = coreOf(k.lengthInDiameters(), rounding(k));
  return std::hypot(c.length, c.width) + 2 * rounding(k);
}

double RoundedRectangleKind::planeArea_m2(const GrainKind& k, double d) {
  const Core c = coreOf(k.lengthInDiameters(), rounding(k));
  const double f = rounding(k);
  return (c.length * c.width + 2 * f * (c.length + c.width) + kPi * f * f) * d * d;
}

bool RoundedRectangleKind::parse(const std::string& name, GrainKind* kind) {
  // "roundrect", a number, "r", a number.
  if (name.compare(0, 9, "roundrect") != 0) return false;
  const std::size_t r = name.find('r', 9);
  double e = 0, f = 0;
  if (r == std::string::npos || !readKindNumber(name.substr(9, r - 9), &e) || !readKindNumber(name.substr(r + 1), &f))
    refuseGrainKind(name);
  *kind = kindOfName(name, [&] { return roundedRectangleKind(e, f); });
  return true;
}

}  // namespace gc
