#include "experiments/column/observers/grain_outlines.hpp"

#include <cmath>

#include "engine/shape_geometry.hpp"

namespace gc {

GrainOutlines grainOutlines(const World& world) {
  const GrainStore& gs = world.grains();
  GrainOutlines out;
  out.circles.reserve(gs.shapeCount());
  for (std::size_t i = 0; i < gs.bodyCount(); ++i) {
    const double v = std::hypot(gs.vx_m_s[i], gs.vy_m_s[i]);
    for (int s = gs.first_shape[i]; s < gs.first_shape[i] + gs.shape_count[i]; ++s)
      forEachOutlinePart(
          gs, s,
          [&](double x_m, double y_m, double r_m) { out.circles.push_back({x_m, y_m, r_m, v, static_cast<int>(i)}); },
          [&](const double* x_m, const double* y_m, int count) {
            PolygonSample p;
            p.speed_m_s = v;
            p.grain = static_cast<int>(i);
            p.x_m.assign(x_m, x_m + count);
            p.y_m.assign(y_m, y_m + count);
            out.polygons.push_back(std::move(p));
          });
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
