#include "engine/shapes.hpp"

#include <cmath>

#include "engine/units.hpp"

namespace gc {

GrainShape circleGrain(double diameter_m) {
  GrainShape s;
  s.circles.push_back({0.0, 0.0, 0.5 * diameter_m});
  return s;
}

GrainShape gluedGrain(int k, double diameter_m) {
  GrainShape s;
  for (int i = 0; i < k; ++i) {
    const double x = (i - 0.5 * (k - 1)) * diameter_m;
    s.circles.push_back({x, 0.0, 0.5 * diameter_m});
  }
  return s;
}

GrainShape capsuleGrain(double elongation, double diameter_m) {
  GrainShape s;
  s.capsules.push_back({0.0, 0.0, 0.0, 0.5 * (elongation - 1) * diameter_m, 0.5 * diameter_m});
  return s;
}

GrainShape regularPolygonGrain(int sides, double diameter_m) {
  // Area (k/2) R^2 sin(2 pi / k) = pi d^2 / 4.
  const double R = 0.5 * diameter_m * std::sqrt(2 * kPi / (sides * std::sin(2 * kPi / sides)));
  GrainShape s;
  s.polygons.push_back(regularPolygon(sides, R));
  return s;
}

GrainShape rectangleGrain(double elongation, double diameter_m) {
  const double length = elongation * diameter_m;
  const double area = (kPi / 4 + elongation - 1) * diameter_m * diameter_m;  // the capsule's
  GrainShape s;
  s.polygons.push_back(rectangle(length, area / length));
  return s;
}

GrainShape roundedPolygonGrain(int sides, double rounding, double diameter_m) {
  GrainShape s;
  s.rounded.push_back(regularRoundedPolygon(sides, rounding, diameter_m));
  return s;
}

namespace {

// A prism of thickness t over an area A of polar moment J: t = 2 d_A / 3 in the sphere model, so
// that the grain has the mass of the sphere of its area, t = d_A in the disk model.
void addPrism(MassProperties* p, double area_m2, double polar_m4, double rho, MassModel model) {
  const double dA = 2 * std::sqrt(area_m2 / kPi);
  const double t = model == MassModel::Sphere ? 2.0 * dA / 3.0 : dA;
  p->mass_kg += rho * t * area_m2;
  p->inertia_kg_m2 += rho * t * polar_m4;
}

MassProperties capsuleMass(const Capsule& c, double rho, MassModel model) {
  const double r = c.radius_m, lc = 2 * c.half_length_m;
  MassProperties p;
  if (model == MassModel::Sphere) {
    const double mc = rho * kPi * r * r * lc, mh = rho * 2.0 / 3.0 * kPi * r * r * r;
    const double arm = 0.5 * lc + 3.0 * r / 8.0;
    p.mass_kg = mc + 2 * mh;
    p.inertia_kg_m2 = mc * (r * r / 4 + lc * lc / 12) + 2 * mh * (83.0 / 320.0 * r * r + arm * arm);
  } else {
    const double t = 2 * r;  // thickness d
    const double mr = rho * t * 2 * r * lc, ms = rho * t * kPi * r * r / 2;
    const double e = 4 * r / (3 * kPi), arm = 0.5 * lc + e;
    p.mass_kg = mr + 2 * ms;
    p.inertia_kg_m2 = mr * (lc * lc + 4 * r * r) / 12 + 2 * ms * (r * r / 2 - e * e + arm * arm);
  }
  return p;
}

}  // namespace

MassProperties massProperties(const GrainShape& shape, double density_kg_m3, MassModel model) {
  MassProperties p;
  for (const Capsule& c : shape.capsules) {
    const MassProperties q = capsuleMass(c, density_kg_m3, model);
    p.mass_kg += q.mass_kg;
    p.inertia_kg_m2 += q.inertia_kg_m2 + q.mass_kg * (c.x_m * c.x_m + c.y_m * c.y_m);
  }
  for (const Circle& c : shape.circles) {
    const double d = 2 * c.radius_m;
    double m = 0, i = 0;
    if (model == MassModel::Sphere) {
      m = density_kg_m3 * kPi * d * d * d / 6.0;
      i = m * d * d / 10.0;
    } else {
      m = density_kg_m3 * kPi * d * d / 4.0 * d;
      i = m * d * d / 8.0;
    }
    p.mass_kg += m;
    p.inertia_kg_m2 += i + m * (c.x_m * c.x_m + c.y_m * c.y_m);
  }
  for (const ConvexPolygon& poly : shape.polygons)
    addPrism(&p, polygonArea_m2(poly), polygonPolarMoment_m4(poly), density_kg_m3, model);
  for (const RoundedPolygon& rp : shape.rounded)
    addPrism(&p, roundedPolygonArea_m2(rp), roundedPolygonPolarMoment_m4(rp), density_kg_m3, model);
  return p;
}

double planeArea_m2(const GrainShape& shape) {
  double a = 0;
  for (const Circle& c : shape.circles) a += kPi * c.radius_m * c.radius_m;
  for (const ConvexPolygon& poly : shape.polygons) a += polygonArea_m2(poly);
  for (const RoundedPolygon& rp : shape.rounded) a += roundedPolygonArea_m2(rp);
  for (const Capsule& c : shape.capsules)
    a += kPi * c.radius_m * c.radius_m + 4 * c.half_length_m * c.radius_m;
  return a;
}

}  // namespace gc
