// The state of every grain, as flat arrays (structure of arrays) that the step walks in order.
//
// A grain is a rigid body (double precision: Box2D's float positions would freeze slow grains
// high in a column, measured on Box2D 2.4.1: a float step there is 7.6e-6 d) carrying one or more shapes: circles,
// capsules and convex polygons (shapes.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "engine/families/family_names.hpp"
#include "engine/shapes.hpp"
#include "engine/units.hpp"

namespace gc {

struct GrainStore {
  // Bodies (one per grain), SI units.
  std::vector<double> x_m, y_m, angle_rad;
  std::vector<double> vx_m_s, vy_m_s, omega_rad_s;
  std::vector<double> fx_N, fy_N, torque_N_m;
  std::vector<double> mass_kg, inv_mass_1_kg, inv_inertia_1_kg_m2;
  std::vector<int> first_shape, shape_count;
  std::vector<double> reach_m;  // farthest point of the grain from its centre (a spinning grain's tip)

  // Shapes (each of a family: circle, capsule, polygon, rounded polygon; family_names.hpp);
  // shape_x_m/shape_y_m are their world centres, refreshed after each drift. A capsule's core
  // segment is centre +- (shape_hx_m, shape_hy_m), its half vector; for a circle it is zero.
  std::vector<int> shape_body;
  std::vector<double> shape_lx_m, shape_ly_m, shape_radius_m;
  std::vector<double> shape_half_length_m, shape_axis_rad;  // capsules; 0 for circles
  std::vector<double> shape_x_m, shape_y_m;
  std::vector<double> shape_hx_m, shape_hy_m;

  std::vector<ShapeFamily> shape_family;  // families/family_names.hpp

  // Polygons and rounded polygons' cores: shape s's vertices are poly_*[shape_poly_first[s] ...] (shape_poly_count[s] of them,
  // counter-clockwise), in the body frame (poly_lx/ly) and in the world (poly_x/y, refreshed with
  // the shape positions); shape_poly_first is -1 for circles and capsules. A polygon's
  // shape_radius_m is its circumscribed radius about its centre (its bounding circle); a rounded
  // polygon's, its core's circumradius plus its rounding radius shape_rounding_m (0 for the others).
  std::vector<int> shape_poly_first, shape_poly_count;
  std::vector<double> shape_rounding_m;
  std::vector<double> poly_lx_m, poly_ly_m, poly_x_m, poly_y_m;
  // The solid area of every shape in the plane (pi r^2, a capsule's pi r^2 + 4 h r, a polygon's),
  // and a polygon's longest edge (0 for circles and capsules): constants the area law, the guard,
  // the inertial number and the pictures read.
  std::vector<double> shape_area_m2, shape_longest_edge_m;

  /// True when some grain has a shape off its centre of mass (normal forces then make torques).
  bool has_offset_shapes = false;
  /// True when some shape is a capsule (the general contact kernel is then used).
  bool has_capsules = false;
  /// True when some shape is a polygon (the area law, polygon_contact.hpp).
  bool has_polygons = false;
  /// True when some shape touches as a core of segments (a rounded polygon: ContactKind::Segments).
  bool has_segment_cores = false;

  /// Normal forces make torques (rotation must be integrated whatever the contact law): some
  /// shape is off its body's centre or is not a circle.
  bool normalForcesMakeTorque() const { return has_offset_shapes || has_capsules || has_polygons || has_segment_cores; }

  bool isCapsule(std::size_t shape) const { return shape_family[shape] == ShapeFamily::Capsule; }
  bool isPolygon(std::size_t shape) const { return shape_family[shape] == ShapeFamily::Polygon; }

  /// The radius of the circle of shape s's solid area: the size the area law's stiffness and the
  /// numerical guard give a polygon.
  double areaRadius_m(std::size_t s) const { return std::sqrt(shape_area_m2[s] / kPi); }
  // A shape's top, x-extent and depth behind a wall: shape_geometry.hpp.
  /// Shape s (a polygon) in the world.
  ConvexPolygon worldPolygon(std::size_t s) const {
    ConvexPolygon p;
    for (int i = shape_poly_first[s]; i < shape_poly_first[s] + shape_poly_count[s]; ++i) p.add({poly_x_m[i], poly_y_m[i]});
    return p;
  }

  /// Wall contact slots: wall_ends per shape, the most ends any shape has (shape_geometry.hpp's
  /// endCount: 1 for a circle, 2 for a capsule, a rounded polygon's corners), slot e of shape s at
  /// wallSlot(s, e).
  std::size_t wallSlot(std::size_t s, int e) const { return wall_ends * s + e; }
  std::size_t wallSlotCount() const { return wall_ends * shapeCount(); }
  std::size_t wall_ends = 1;

  std::size_t bodyCount() const { return x_m.size(); }
  std::size_t shapeCount() const { return shape_body.size(); }

  /// Adds a grain at rest at (x, y) with the given angle; returns its id.
  int addGrain(const GrainShape& shape, const MassProperties& mass, double x_m, double y_m,
               double angle_rad);

  /// Recomputes the world positions of the shapes of every body from its position and angle, or
  /// of the bodies in `bodies` only (the grains not frozen, which alone move).
  void updateShapePositions(const std::vector<int>* bodies = nullptr);

 private:
  std::vector<double> shape_axis_cos_, shape_axis_sin_;  // of shape_axis_rad, for updateShapePositions
};

}  // namespace gc
