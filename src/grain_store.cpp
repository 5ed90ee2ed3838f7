#include "grain_store.hpp"

#include <cmath>

namespace gc {

int GrainStore::addGrain(const GrainShape& shape, const MassProperties& mass, double x, double y,
                         double angle) {
  const int id = static_cast<int>(bodyCount());
  x_m.push_back(x);
  y_m.push_back(y);
  angle_rad.push_back(angle);
  vx_m_s.push_back(0);
  vy_m_s.push_back(0);
  omega_rad_s.push_back(0);
  fx_N.push_back(0);
  fy_N.push_back(0);
  torque_N_m.push_back(0);
  mass_kg.push_back(mass.mass_kg);
  inv_mass_1_kg.push_back(1.0 / mass.mass_kg);
  inv_inertia_1_kg_m2.push_back(1.0 / mass.inertia_kg_m2);
  first_shape.push_back(static_cast<int>(shapeCount()));
  shape_count.push_back(static_cast<int>(shape.circles.size()));
  const double c = std::cos(angle), s = std::sin(angle);
  for (const Circle& circle : shape.circles) {
    shape_body.push_back(id);
    shape_lx_m.push_back(circle.x_m);
    shape_ly_m.push_back(circle.y_m);
    shape_radius_m.push_back(circle.radius_m);
    shape_x_m.push_back(x + c * circle.x_m - s * circle.y_m);
    shape_y_m.push_back(y + s * circle.x_m + c * circle.y_m);
    if (circle.x_m != 0 || circle.y_m != 0) has_offset_shapes = true;
  }
  return id;
}

void GrainStore::updateShapePositions() {
  if (!has_offset_shapes) {
    // One centred circle per body: shape i belongs to body i.
    shape_x_m = x_m;
    shape_y_m = y_m;
    return;
  }
  const std::size_t n = shapeCount();
  for (std::size_t i = 0; i < n; ++i) {
    const int b = shape_body[i];
    const double c = std::cos(angle_rad[b]), s = std::sin(angle_rad[b]);
    shape_x_m[i] = x_m[b] + c * shape_lx_m[i] - s * shape_ly_m[i];
    shape_y_m[i] = y_m[b] + s * shape_lx_m[i] + c * shape_ly_m[i];
  }
}

}  // namespace gc
