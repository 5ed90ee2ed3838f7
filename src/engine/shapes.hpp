// Grain shapes as rigid sets of circles and capsules, and their mass properties.
//
// The thesis models grains as spheres confined between two frictionless planes one diameter
// apart (section 4.3), so a grain moves in the plane but has the mass and moment of inertia of a
// sphere. An elongated grain N_k of the PRE article is k such spheres glued in a line on one rigid
// body; the thesis keeps them straight with constraint forces, a rigid body is the exact limit.
#pragma once

#include <string>
#include <vector>

#include "engine/geometry/convex_polygon.hpp"
#include "engine/rounded_polygon.hpp"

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

/// A capsule (a rectangle with two semicircular caps; a spherocylinder in the quasi-2D sphere
/// model): its core segment, centred at (x, y) along `axis_rad` with half length h, and radius r.
/// Length L = 2 h + 2 r, width d = 2 r, elongation L / d.
struct Capsule {
  double x_m = 0, y_m = 0, axis_rad = 0;
  double half_length_m = 0;
  double radius_m = 0;
};

/// A rigid grain: circles, capsules, convex polygons (vertices in the body frame, counter-
/// clockwise, 3-8 of them) and rounded polygons (rounded_polygon.hpp) on one body. Parts of one
/// grain never interact.
struct GrainShape {
  std::vector<Circle> circles;
  std::vector<Capsule> capsules;
  std::vector<ConvexPolygon> polygons;
  std::vector<RoundedPolygon> rounded;
};

GrainShape circleGrain(double diameter_m);
/// k circles of diameter d touching in a line along the body x axis, centred on the middle one(s).
GrainShape gluedGrain(int k, double diameter_m);

struct MassProperties {
  double mass_kg = 0;
  double inertia_kg_m2 = 0;  // about the centre of mass, axis normal to the plane
};

/// A capsule of width d and elongation L / d >= 1, along the body x axis (elongation 1 is a circle).
GrainShape capsuleGrain(double elongation, double diameter_m);

/// A regular polygon of k sides (3 ... 8) with the area of the circle of diameter d, a vertex on the
/// body x axis; and a rectangle of length L = e d with the area of the capsule of the same
/// elongation (width (pi/4 + e - 1) d / e, a little less than d): the polygon grains,
/// sized to compare with circles and capsules.
GrainShape regularPolygonGrain(int sides, double diameter_m);
GrainShape rectangleGrain(double elongation, double diameter_m);
/// The regular rounded polygon of k sides and rounding radius f d with the circle's area
/// (rounded_polygon.hpp).
GrainShape roundedPolygonGrain(int sides, double rounding, double diameter_m);

/// Mass and moment of inertia of a grain of density rho: the sum over its parts with the
/// parallel-axis term m_i |r_i|^2 (parts are assumed not to overlap). A circle is a sphere (or a
/// disk of thickness d); a capsule a spherocylinder (or a stadium of thickness d):
///   sphere model: cylinder m_c (r^2/4 + Lc^2/12) plus two hemispheres m_h (83/320 r^2 + (Lc/2 + 3r/8)^2),
///   disk model: rectangle m_r (Lc^2 + 4 r^2)/12 plus two half disks m_s (r^2/2 - (4r/3pi)^2 + (Lc/2 + 4r/3pi)^2),
/// with Lc the core length; both reduce to the circle's values for Lc = 0. A polygon is a prism of
/// thickness t: t = 2 d_A / 3 in the sphere model (d_A the diameter of the circle of the same
/// area, so that a polygon has the mass of the sphere of the same area), t = d_A in the disk
/// model; I = rho t J, J the polar second moment of its area about the body origin. (Computed in
/// double precision; Box2D's b2PolygonShape::ComputeMass gives the same in float: shapes_test.)
MassProperties massProperties(const GrainShape& shape, double density_kg_m3, MassModel model);

/// Solid area of the grain in the plane (sum of pi r^2), the c0 A of the inertial number.
double planeArea_m2(const GrainShape& shape);

}  // namespace gc
