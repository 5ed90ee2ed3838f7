#include "engine/families/rounded_polygon.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/units.hpp"

namespace gc {

RoundedPolygon regularRoundedPolygon(int k, double f, double d) {
  if (k < 3 || k > 8) throw std::invalid_argument("a rounded polygon has 3 ... 8 sides, not " + std::to_string(k));
  if (!(f > 0 && f < 0.5)) throw std::invalid_argument("a rounded polygon's rounding r/d is in (0, 0.5)");
  const double r = f * d;
  const double a = 0.5 * k * std::sin(2 * kPi / k), b = 2 * k * std::sin(kPi / k) * r;
  const double c = kPi * r * r - 0.25 * kPi * d * d;  // < 0 for r < d/2: one positive root
  const double R = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
  return {regularPolygon(k, R), r};
}

double roundedPolygonArea_m2(const RoundedPolygon& p) {
  double perimeter = 0;
  for (int i = 0; i < p.core.count; ++i) {
    const Vec2 e = p.core.v[(i + 1) % p.core.count] - p.core.v[i];
    perimeter += std::sqrt(dot(e, e));
  }
  return polygonArea_m2(p.core) + perimeter * p.radius_m + kPi * p.radius_m * p.radius_m;
}

double roundedPolygonPolarMoment_m4(const RoundedPolygon& p) {
  const int n = p.core.count;
  const double r = p.radius_m;
  double j = polygonPolarMoment_m4(p.core);
  auto outward = [&](int i) {  // unit outward normal of edge i (v_i -> v_i+1), counter-clockwise core
    const Vec2 e = p.core.v[(i + 1) % n] - p.core.v[i];
    return (1.0 / std::sqrt(dot(e, e))) * Vec2{e.y, -e.x};
  };
  for (int i = 0; i < n; ++i) {
    const Vec2 v0 = p.core.v[i], v1 = p.core.v[(i + 1) % n], nrm = outward(i);
    ConvexPolygon face;  // counter-clockwise: along the edge's outside
    face.add(v0);
    face.add(v0 + r * nrm);
    face.add(v1 + r * nrm);
    face.add(v1);
    j += polygonPolarMoment_m4(face);
    // The corner at v1, between the normals of edges i and i + 1: a sector of angle theta about
    // v1, whose moment about v1 is theta r^4 / 4 and whose centroid lies 4 r sin(theta/2) / (3 theta)
    // from v1 along the bisector; moved to the origin: + A (|v1|^2 + 2 v1 . c).
    const Vec2 n0 = nrm, n1 = outward((i + 1) % n);
    // In [0, pi] (a convex core turns one way; pi at a two-vertex core's ends, where the sign of a
    // zero cross product is rounding's).
    const double theta = std::atan2(std::fabs(cross(n0, n1)), dot(n0, n1));
    if (theta <= 0) continue;
    // n0 turned by theta / 2 (counter-clockwise, as the normals turn along the boundary).
    const Vec2 bis = std::cos(0.5 * theta) * n0 + std::sin(0.5 * theta) * Vec2{-n0.y, n0.x};
    const double area = 0.5 * theta * r * r;
    const Vec2 c = (4 * r * std::sin(0.5 * theta) / (3 * theta)) * bis;
    j += 0.25 * theta * r * r * r * r + area * (dot(v1, v1) + 2 * dot(v1, c));
  }
  return j;
}

}  // namespace gc
