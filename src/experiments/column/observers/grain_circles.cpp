#include "experiments/column/observers/grain_circles.hpp"

#include <cmath>

#include "engine/units.hpp"

namespace gc {

std::vector<CircleSample> grainCircles(const World& world) {
  const GrainStore& gs = world.grains();
  std::vector<CircleSample> circles;
  circles.reserve(gs.shapeCount());
  for (std::size_t i = 0; i < gs.bodyCount(); ++i) {
    const double v = std::hypot(gs.vx_m_s[i], gs.vy_m_s[i]);
    for (int s = gs.first_shape[i]; s < gs.first_shape[i] + gs.shape_count[i]; ++s) {
      // A capsule is drawn as overlapping circles along its core, a quarter radius apart; a polygon
      // as the circle of its area (pictures only: every measurement uses its vertices).
      const double r = gs.isPolygon(s) ? std::sqrt(gs.shape_area_m2[s] / kPi) : gs.shape_radius_m[s];
      const double h = gs.shape_half_length_m[s];
      const int steps = h > 0 ? static_cast<int>(std::ceil(8 * h / r)) : 0;
      for (int k = 0; k <= steps; ++k) {
        const double f = steps > 0 ? 2.0 * k / steps - 1 : 0.0;
        circles.push_back({gs.shape_x_m[s] + f * gs.shape_hx_m[s], gs.shape_y_m[s] + f * gs.shape_hy_m[s], r, v,
                           static_cast<int>(i)});
      }
    }
  }
  return circles;
}

}  // namespace gc
