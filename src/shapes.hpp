// Grain shapes as rigid sets of circles, and their mass properties.
//
// The thesis models grains as spheres confined between two frictionless planes one diameter
// apart (section 4.3), so a grain moves in the plane but has the mass and moment of inertia of a
// sphere. An elongated grain N_k of the PRE article is k such spheres glued in a line on one rigid
// body; the thesis keeps them straight with constraint forces, a rigid body is the exact limit.
#pragma once

#include <string>
#include <vector>

namespace gc {

/// How a circle of diameter d carries mass.
enum class MassModel {
  Sphere,  // m = rho pi d^3 / 6, I = m d^2 / 10: the thesis's quasi-2D spheres (default)
  Disk,    // a cylinder of thickness d: m = rho pi d^2 / 4 * d, I = m d^2 / 8
};

/// One circle of a grain, in the grain's body frame (origin at the centre of mass).
struct Circle {
  double x_m = 0;
  double y_m = 0;
  double radius_m = 0;
};

/// A rigid grain: one or more circles. Circles of one grain never interact with each other.
struct GrainShape {
  std::string name = "circle";  // "circle" or "N<k>"
  std::vector<Circle> circles;
};

GrainShape circleGrain(double diameter_m);
/// k circles of diameter d touching in a line along the body x axis, centred on the middle one(s).
GrainShape gluedGrain(int k, double diameter_m);

struct MassProperties {
  double mass_kg = 0;
  double inertia_kg_m2 = 0;  // about the centre of mass, axis normal to the plane
};

/// Mass and moment of inertia of a grain of density rho: the sum over its circles, each a sphere
/// (or a disk) with the parallel-axis term m_i |r_i|^2. Circles are assumed not to overlap.
MassProperties massProperties(const GrainShape& shape, double density_kg_m3, MassModel model);

/// Solid area of the grain in the plane (sum of pi r^2), the c0 A of the inertial number.
double planeArea_m2(const GrainShape& shape);

}  // namespace gc
