// The state of every grain, as flat arrays (structure of arrays) that the step walks in order.
//
// A grain is a rigid body (double precision: Box2D's float positions would freeze slow grains
// high in a column, see shared/design/measurements.md) carrying one or more circle shapes.
#pragma once

#include <cstddef>
#include <vector>

#include "shapes.hpp"

namespace gc {

struct GrainStore {
  // Bodies (one per grain), SI units.
  std::vector<double> x_m, y_m, angle_rad;
  std::vector<double> vx_m_s, vy_m_s, omega_rad_s;
  std::vector<double> fx_N, fy_N, torque_N_m;
  std::vector<double> mass_kg, inv_mass_1_kg, inv_inertia_1_kg_m2;
  std::vector<int> first_shape, shape_count;

  // Circle shapes; shape_x_m/shape_y_m are their world positions, refreshed after each drift.
  std::vector<int> shape_body;
  std::vector<double> shape_lx_m, shape_ly_m, shape_radius_m;
  std::vector<double> shape_x_m, shape_y_m;

  /// True when some grain has a circle off its centre of mass (normal forces then make torques).
  bool has_offset_shapes = false;

  std::size_t bodyCount() const { return x_m.size(); }
  std::size_t shapeCount() const { return shape_body.size(); }

  /// Adds a grain at rest at (x, y) with the given angle; returns its id.
  int addGrain(const GrainShape& shape, const MassProperties& mass, double x_m, double y_m,
               double angle_rad);

  /// Recomputes the world positions of the shapes of every body from its position and angle.
  void updateShapePositions();
};

}  // namespace gc
