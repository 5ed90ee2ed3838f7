#include "engine/families/rounded_polygon_family.hpp"

#include <stdexcept>

namespace gc {

GrainShape roundedPolygonGrain(int sides, double rounding, double diameter_m) {
  GrainShape s;
  s.parts.push_back(roundedPolygonPart(regularRoundedPolygon(sides, rounding, diameter_m)));
  return s;
}

GrainKind roundedPolygonKind(int sides, double f) {
  if (sides < 3 || sides > 8 || !(f > 0 && f < 0.5))
    throw std::invalid_argument("rounded" + std::to_string(sides) + "r" + kindNumber(f) + ": " + grainKindForms());
  // The bounding circle: the core's circumradius plus the rounding (rounded_polygon.cpp).
  const RoundedPolygon p = regularRoundedPolygon(sides, f, 1.0);
  return GrainKind(GrainFamily::RoundedPolygon, {static_cast<double>(sides), f},
                   2 * (std::hypot(p.core.v[0].x, p.core.v[0].y) + p.radius_m));
}

bool RoundedPolygonKind::parse(const std::string& name, GrainKind* kind) {
  // "rounded", one digit of sides, "r", a number.
  if (name.compare(0, 7, "rounded") != 0) return false;
  double f = 0;
  if (name.size() < 10 || name[7] < '0' || name[7] > '9' || name[8] != 'r' || !readKindNumber(name.substr(9), &f))
    refuseGrainKind(name);
  *kind = kindOfName(name, [&] { return roundedPolygonKind(name[7] - '0', f); });
  return true;
}

}  // namespace gc
