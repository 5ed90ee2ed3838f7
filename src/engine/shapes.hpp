// Grain shapes as rigid sets of parts (circles, capsules, polygons), and their mass properties.
//
// The thesis models grains as spheres confined between two frictionless planes one diameter
// apart (section 4.3), so a grain moves in the plane but has the mass and moment of inertia of a
// sphere. An elongated grain N_k of the PRE article is k such spheres glued in a line on one rigid
// body; the thesis keeps them straight with constraint forces, a rigid body is the exact limit.
#pragma once

#include <vector>

#include "engine/families/family_names.hpp"
#include "engine/geometry/convex_polygon.hpp"

namespace gc {

/// How a circle of diameter d carries mass.
enum class MassModel {
  Sphere,  // m = rho pi d^3 / 6, I = m d^2 / 10: the thesis's quasi-2D spheres (default)
  Disk,    // a cylinder of thickness d: m = rho pi d^2 / 4 * d, I = m d^2 / 8
};

/// One part of a grain, in the grain's body frame (origin at the centre of mass), described the
/// same way for every family of shapes: a core (a point, a segment or a convex polygon) swept by a
/// radius. A circle is its centre (x, y) swept by radius_m; a capsule (a rectangle with two
/// semicircular caps; a spherocylinder in the quasi-2D sphere model) the segment centred at (x, y)
/// along axis_rad with half length h, swept by radius_m (length L = 2 h + 2 r, width d = 2 r,
/// elongation L / d); a sharp polygon its vertices `core` (counter-clockwise, 3-8 of them) with
/// radius 0; a rounded polygon its core swept by radius_m, the rounding (rounded_polygon.hpp).
/// The factories of parts and their mass and area are their family's (families/).
struct ShapePart {
  ShapeFamily family = ShapeFamily::Circle;
  double x_m = 0, y_m = 0, axis_rad = 0;
  double half_length_m = 0;
  double radius_m = 0;
  ConvexPolygon core;  // no vertices for circles and capsules
};

/// A rigid grain: its parts on one body, in the order they were added. Parts of one grain never
/// interact. The grain of a kind: GrainKind::shape; single parts: the factories of families/.
struct GrainShape {
  std::vector<ShapePart> parts;
};

struct MassProperties {
  double mass_kg = 0;
  double inertia_kg_m2 = 0;  // about the centre of mass, axis normal to the plane
};

/// Mass and moment of inertia of a grain of density rho: the sum over its parts, each its
/// family's partMass about the body origin (parts are assumed not to overlap). A circle is a
/// sphere (or a disk of thickness d), a capsule a spherocylinder (or a stadium of thickness d), a
/// polygon a prism (prismMass): the formulas are in each family's unit.
MassProperties massProperties(const GrainShape& shape, double density_kg_m3, MassModel model);

/// Solid area of the grain in the plane (the sum of its parts'), the c0 A of the inertial number.
double planeArea_m2(const GrainShape& shape);

/// A prism of thickness t over an area A of polar moment J about the body origin: t = 2 d_A / 3 in
/// the sphere model (d_A the diameter of the circle of area A, so that the grain has the mass of
/// the sphere of its area), t = d_A in the disk model; m = rho t A, I = rho t J. The mass of the
/// polygon families. (Computed in double precision; Box2D's b2PolygonShape::ComputeMass gives the
/// same in float: shapes_test.)
MassProperties prismMass(double area_m2, double polar_m4, double density_kg_m3, MassModel model);

}  // namespace gc
