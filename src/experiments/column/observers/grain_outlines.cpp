#include "experiments/column/observers/grain_outlines.hpp"

#include <cmath>

namespace gc {

GrainOutlines grainOutlines(const World& world) {
  const GrainStore& gs = world.grains();
  GrainOutlines out;
  out.circles.reserve(gs.shapeCount());
  for (std::size_t i = 0; i < gs.bodyCount(); ++i) {
    const double v = std::hypot(gs.vx_m_s[i], gs.vy_m_s[i]);
    for (int s = gs.first_shape[i]; s < gs.first_shape[i] + gs.shape_count[i]; ++s) {
      if (gs.isPolygon(s)) {
        PolygonSample p;
        p.speed_m_s = v;
        p.grain = static_cast<int>(i);
        for (int k = gs.shape_poly_first[s]; k < gs.shape_poly_first[s] + gs.shape_poly_count[s]; ++k) {
          p.x_m.push_back(gs.poly_x_m[k]);
          p.y_m.push_back(gs.poly_y_m[k]);
        }
        out.polygons.push_back(std::move(p));
        continue;
      }
      // A capsule is drawn as overlapping circles along its core, a quarter radius apart.
      const double r = gs.shape_radius_m[s];
      const double h = gs.shape_half_length_m[s];
      const int steps = h > 0 ? static_cast<int>(std::ceil(8 * h / r)) : 0;
      for (int k = 0; k <= steps; ++k) {
        const double f = steps > 0 ? 2.0 * k / steps - 1 : 0.0;
        out.circles.push_back({gs.shape_x_m[s] + f * gs.shape_hx_m[s], gs.shape_y_m[s] + f * gs.shape_hy_m[s], r, v,
                               static_cast<int>(i)});
      }
    }
  }
  return out;
}

void saveOutlines(StateWriter& w, const GrainOutlines& o) {
  w.putVector(o.circles);
  w.put<std::uint64_t>(o.polygons.size());
  for (const PolygonSample& p : o.polygons) {
    w.putVector(p.x_m);
    w.putVector(p.y_m);
    w.put(p.speed_m_s);
    w.put(p.grain);
  }
}

GrainOutlines restoreOutlines(StateReader& r) {
  GrainOutlines o;
  o.circles = r.getVector<CircleSample>();
  const std::uint64_t polygons = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < polygons; ++k) {
    PolygonSample p;
    p.x_m = r.getVector<double>();
    p.y_m = r.getVector<double>(p.x_m.size(), "a polygon's vertices");
    p.speed_m_s = r.get<double>();
    p.grain = r.get<int>();
    o.polygons.push_back(std::move(p));
  }
  return o;
}

}  // namespace gc
