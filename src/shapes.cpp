#include "shapes.hpp"

#include "units.hpp"

namespace gc {

GrainShape circleGrain(double diameter_m) {
  GrainShape s;
  s.name = "circle";
  s.circles.push_back({0.0, 0.0, 0.5 * diameter_m});
  return s;
}

GrainShape gluedGrain(int k, double diameter_m) {
  GrainShape s;
  s.name = "N" + std::to_string(k);
  for (int i = 0; i < k; ++i) {
    const double x = (i - 0.5 * (k - 1)) * diameter_m;
    s.circles.push_back({x, 0.0, 0.5 * diameter_m});
  }
  return s;
}

MassProperties massProperties(const GrainShape& shape, double density_kg_m3, MassModel model) {
  MassProperties p;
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
  return p;
}

double planeArea_m2(const GrainShape& shape) {
  double a = 0;
  for (const Circle& c : shape.circles) a += kPi * c.radius_m * c.radius_m;
  return a;
}

}  // namespace gc
