#include "engine/families/polygon_family.hpp"

#include <algorithm>
#include <stdexcept>

namespace gc {

GrainShape regularPolygonGrain(int sides, double diameter_m) {
  // Area (k/2) R^2 sin(2 pi / k) = pi d^2 / 4.
  const double R = 0.5 * diameter_m * std::sqrt(2 * kPi / (sides * std::sin(2 * kPi / sides)));
  GrainShape s;
  s.parts.push_back(polygonPart(regularPolygon(sides, R)));
  return s;
}

GrainShape rectangleGrain(double elongation, double diameter_m) {
  const double length = elongation * diameter_m;
  const double area = (kPi / 4 + elongation - 1) * diameter_m * diameter_m;  // the capsule's
  GrainShape s;
  s.parts.push_back(polygonPart(rectangle(length, area / length)));
  return s;
}

GrainKind polygonKind(int sides) {
  if (sides < 3 || sides > 8) throw std::invalid_argument("polygon" + std::to_string(sides) + ": " + grainKindForms());
  // The circumscribed circle of the polygon of the circle's area (regularPolygonGrain).
  return GrainKind(GrainFamily::Polygon, {static_cast<double>(sides), 0},
                   std::sqrt(2 * kPi / (sides * std::sin(2 * kPi / sides))));
}

GrainKind rectangleKind(double e) {
  if (!(e > 1 && e <= CapsuleKind::kMaxElongation))
    throw std::invalid_argument("rectangle" + kindNumber(e) + ": " + grainKindForms());
  return GrainKind(GrainFamily::Rectangle, {e, 0}, e);
}

double highestCorner_m(const GrainShape& shape, double x_m, double y_m, double angle_rad) {
  double top = -1e300;
  for (const ShapePart& part : shape.parts) {
    const ConvexPolygon at = placed(part.core, {x_m, y_m}, angle_rad);
    for (int i = 0; i < at.count; ++i) top = std::max(top, at.v[i].y + part.radius_m);
  }
  return top;
}

bool PolygonKind::parse(const std::string& name, GrainKind* kind) {
  // "polygon" and one digit.
  if (name.size() != 8 || name.compare(0, 7, "polygon") != 0 || name[7] < '0' || name[7] > '9') return false;
  *kind = kindOfName(name, [&] { return polygonKind(name[7] - '0'); });
  return true;
}

bool RectangleKind::parse(const std::string& name, GrainKind* kind) {
  double e = 0;
  if (!readKindNumberAfter(name, "rectangle", &e)) return false;
  *kind = kindOfName(name, [&] { return rectangleKind(e); });
  return true;
}

}  // namespace gc
