// What the measurements, the guard and the pictures ask of one shape's geometry, answered here for
// each kind of shape the grain store holds (a circle, a capsule, a convex polygon, a rounded
// polygon) and nowhere else:
// its top points, its x-extent, how deep it is behind a wall, the radius its overlaps are measured
// against, and its outline. A new kind of shape answers these here; the deposit, the surface
// profile, the numerical guard and the grain outlines ask only these functions.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/grain_store.hpp"
#include "engine/walls.hpp"

namespace gc {

/// The points a shape's top is made of, each as (x, top): a circle's centre with its top; a
/// capsule's two core ends, each with the top of its cap (the top of a capsule is at one of its
/// ends); a polygon's centre with its highest vertex; a rounded polygon's core vertices, each with
/// the top of its corner. The deposit's height near the axis and the surface profile bin these by x.
template <class F>
void forEachTopPoint(const GrainStore& g, std::size_t s, F&& f) {
  if (g.isPolygon(s)) {
    double top = -1e300;
    for (int i = g.shape_poly_first[s]; i < g.shape_poly_first[s] + g.shape_poly_count[s]; ++i)
      top = std::max(top, g.poly_y_m[i]);
    f(g.shape_x_m[s], top);
    return;
  }
  for (int e = 0; e < g.endCount(s); ++e) f(g.endX(s, e), g.endY(s, e) + g.contactRadius_m(s));
}

/// The highest point of shape s.
inline double shapeTop_m(const GrainStore& g, std::size_t s) {
  double top = -1e300;
  forEachTopPoint(g, s, [&](double, double y_m) { top = std::max(top, y_m); });
  return top;
}

/// The leftmost and rightmost x of shape s.
inline void shapeXRange(const GrainStore& g, std::size_t s, double* lo_m, double* hi_m) {
  if (!g.isPolygon(s) && !g.isRounded(s)) {
    const double reach = std::fabs(g.shape_hx_m[s]) + g.shape_radius_m[s];
    *lo_m = g.shape_x_m[s] - reach;
    *hi_m = g.shape_x_m[s] + reach;
    return;
  }
  *lo_m = 1e300;
  *hi_m = -1e300;
  const double r = g.shape_rounding_m[s];  // 0 for a sharp polygon
  for (int i = g.shape_poly_first[s]; i < g.shape_poly_first[s] + g.shape_poly_count[s]; ++i) {
    *lo_m = std::min(*lo_m, g.poly_x_m[i] - r);
    *hi_m = std::max(*hi_m, g.poly_x_m[i] + r);
  }
}

/// How deep shape s is behind wall w (> 0 when they touch): a circle's, a capsule end's or a rounded
/// polygon corner's overlap, the depth of a polygon's deepest vertex.
inline double wallDepth_m(const Wall& w, const GrainStore& g, std::size_t s) {
  if (g.isPolygon(s)) {
    double depth = 0;
    for (int v = g.shape_poly_first[s]; v < g.shape_poly_first[s] + g.shape_poly_count[s]; ++v)
      depth = std::max(depth, w.offset_m - (w.nx * g.poly_x_m[v] + w.ny * g.poly_y_m[v]));
    return depth;
  }
  double depth = wallOverlap(w, g, s, 0);
  for (int e = 1; e < g.endCount(s); ++e) depth = std::max(depth, wallOverlap(w, g, s, e));
  return depth;
}

/// The radius an overlap of shape s is measured against: its radius, but for a polygon the radius
/// of the circle of its area (its bounding radius would let a rectangle sink by half its length;
/// its overlap is the area law's depth S / L); a rounded polygon's, its rounding radius (its corners
/// and faces touch as disks of that radius).
inline double overlapRadius_m(const GrainStore& g, std::size_t s) {
  return g.isPolygon(s) ? g.areaRadius_m(s) : g.contactRadius_m(s);
}

/// The outline of shape s for pictures, as circles (circle(x_m, y_m, radius_m): a circle; a capsule
/// as overlapping circles along its core, a quarter radius apart) or as a polygon
/// (polygon(x_m, y_m, count): its world vertices, counter-clockwise); a rounded polygon as its core
/// polygon and circles of its rounding radius along every edge, as a capsule's.
template <class Circle, class Polygon>
void forEachOutlinePart(const GrainStore& g, std::size_t s, Circle&& circle, Polygon&& polygon) {
  if (g.isPolygon(s) || g.isRounded(s)) {
    const int first = g.shape_poly_first[s], n = g.shape_poly_count[s];
    polygon(&g.poly_x_m[first], &g.poly_y_m[first], n);
    if (!g.isRounded(s)) return;
    const double r = g.shape_rounding_m[s];
    for (int i = 0; i < n; ++i) {
      const int j = first + (i + 1) % n;
      const double x0 = g.poly_x_m[first + i], y0 = g.poly_y_m[first + i];
      const double ex = g.poly_x_m[j] - x0, ey = g.poly_y_m[j] - y0;
      const int steps = static_cast<int>(std::ceil(4 * std::hypot(ex, ey) / r));
      for (int k = 0; k < steps; ++k) circle(x0 + ex * k / steps, y0 + ey * k / steps, r);
    }
    return;
  }
  const double r = g.shape_radius_m[s];
  const double h = g.shape_half_length_m[s];
  const int steps = h > 0 ? static_cast<int>(std::ceil(8 * h / r)) : 0;
  for (int k = 0; k <= steps; ++k) {
    const double f = steps > 0 ? 2.0 * k / steps - 1 : 0.0;
    circle(g.shape_x_m[s] + f * g.shape_hx_m[s], g.shape_y_m[s] + f * g.shape_hy_m[s], r);
  }
}

}  // namespace gc
