#include "engine/material.hpp"

#include "engine/units.hpp"

namespace gc {

double dampingBeta(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + kPi * kPi);
}

PairMaterial combine(const Material& a, const Material& b) {
  PairMaterial p;
  const double inv_y = (1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus_Pa +
                       (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus_Pa;
  const double inv_g = 2 * (2 - a.poisson_ratio) * (1 + a.poisson_ratio) / a.youngs_modulus_Pa +
                       2 * (2 - b.poisson_ratio) * (1 + b.poisson_ratio) / b.youngs_modulus_Pa;
  p.Ystar_Pa = 1.0 / inv_y;
  p.Gstar_Pa = 1.0 / inv_g;
  p.beta = dampingBeta(b.restitution);
  p.friction = b.friction;
  p.rolling_friction = b.rolling_friction;
  return p;
}

ScenePairs scenePairs(const Material& grain, const Material& wall) {
  return {combine(grain, grain), combine(grain, wall)};
}

}  // namespace gc
