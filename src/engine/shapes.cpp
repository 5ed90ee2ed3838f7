#include "engine/shapes.hpp"

#include <cmath>

#include "engine/families/registry.hpp"
#include "engine/units.hpp"

namespace gc {

MassProperties prismMass(double area_m2, double polar_m4, double rho, MassModel model) {
  const double dA = 2 * std::sqrt(area_m2 / kPi);
  const double t = model == MassModel::Sphere ? 2.0 * dA / 3.0 : dA;
  return {rho * t * area_m2, rho * t * polar_m4};
}

MassProperties massProperties(const GrainShape& shape, double density_kg_m3, MassModel model) {
  MassProperties p;
  for (const ShapePart& part : shape.parts) {
    const MassProperties q =
        visitFamily(part.family, [&](auto family) { return decltype(family)::partMass(part, density_kg_m3, model); });
    p.mass_kg += q.mass_kg;
    p.inertia_kg_m2 += q.inertia_kg_m2;
  }
  return p;
}

double planeArea_m2(const GrainShape& shape) {
  double a = 0;
  for (const ShapePart& part : shape.parts)
    a += visitFamily(part.family, [&](auto family) { return decltype(family)::partArea_m2(part); });
  return a;
}

}  // namespace gc
