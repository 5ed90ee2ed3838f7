// Material constants of grains and walls, and the effective pair constants of the Hertz law.
#pragma once

#include <cmath>

namespace gc {

/// Elastic and frictional properties of one material (thesis section 4.3).
struct Material {
  // Thesis section 4.3 (glass beads). The gravity article prints the density as "rho = 0.9mm", a
  // typo (0.9 mm is the diameter); the physically meaningful value is the thesis's 2500 kg/m^3.
  double density_kg_m3 = 2500.0;
  double youngs_modulus_Pa = 4.0e6;
  double poisson_ratio = 0.5;     // dimensionless, [0, 0.5]
  double restitution = 0.5;       // dimensionless, (0, 1]
  double friction = 0.5;          // Coulomb coefficient, dimensionless, >= 0
  double rolling_friction = 0.0;  // rolling resistance coefficient, dimensionless, >= 0
};

/// Constants shared by every contact between two materials, in the LIGGGHTS form of the Hertz model
/// (the tool that ran the thesis's gravity study), so runs compare one to one with it.
struct PairMaterial {
  double Ystar_Pa = 0;  // 1/Y* = (1-nu1^2)/Y1 + (1-nu2^2)/Y2
  double Gstar_Pa = 0;  // 1/G* = 2(2-nu1)(1+nu1)/Y1 + 2(2-nu2)(1+nu2)/Y2
  double beta = 0;      // ln e / sqrt(ln^2 e + pi^2), dimensionless, <= 0 (0 for e = 1)
  double friction = 0;
  double rolling_friction = 0;
};

/// Pair constants of two materials. Restitution and friction of a mixed pair are those of `b`
/// (the wall, when `b` is a wall material): a wall section of a scene states what grains feel there.
PairMaterial combine(const Material& a, const Material& b);

/// The pair constants of a scene's two kinds of contact, from its grain and wall materials: the
/// world's contacts and the time step's contact times both take them from here, so that the two
/// cannot mix a pair differently.
struct ScenePairs {
  PairMaterial grain_grain;  // combine(grain, grain)
  PairMaterial grain_wall;   // combine(grain, wall): the wall's restitution and friction
};
ScenePairs scenePairs(const Material& grain, const Material& wall);

/// beta of the LIGGGHTS damping coefficient for restitution e.
double dampingBeta(double restitution);

}  // namespace gc
