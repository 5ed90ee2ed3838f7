// What the engine asks of a rounded polygon in a world (the interface of circle_family.hpp; the
// shape itself: rounded_polygon.hpp, its contacts: segment_core_contact.hpp, as every family of ContactKind Segments): its ends are its
// core's world vertices, each a disk of the rounding radius against a wall; its top is made of
// the tops of its corners; its overlap radius is the rounding radius (corners and faces touch as
// disks of that radius); its bounding circle; its outline the core polygon and circles of the
// rounding radius along every edge, as a capsule's.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/families/circle_family.hpp"

namespace gc {

struct RoundedPolygonFamily {
  static constexpr ShapeFamily kId = ShapeFamily::RoundedPolygon;
  static constexpr ContactKind kContact = ContactKind::Segments;
  static constexpr int kParaviewKind = 3;

  static int endCount(const GrainStore& g, std::size_t s) { return g.shape_poly_count[s]; }
  static Vec2 end(const GrainStore& g, std::size_t s, int e) {
    const int v = g.shape_poly_first[s] + e;
    return {g.poly_x_m[v], g.poly_y_m[v]};
  }
  static double contactRadius_m(const GrainStore& g, std::size_t s) { return g.shape_rounding_m[s]; }
  /// Its core's edges, swept by the rounding radius.
  static int coreSegments(const GrainStore& g, std::size_t s, CoreSegment* out) { return polygonEdges(g, s, out); }
  static BoundingCapsule bounds(const GrainStore& g, std::size_t s) { return boundingCircle(g, s); }
  template <class F>
  static void topPoints(const GrainStore& g, std::size_t s, F&& f) {
    for (int e = 0; e < endCount(g, s); ++e) {
      const Vec2 p = end(g, s, e);
      f(p.x, p.y + g.shape_rounding_m[s]);
    }
  }
  static void xRange(const GrainStore& g, std::size_t s, double* lo_m, double* hi_m) {
    const double r = g.shape_rounding_m[s];
    *lo_m = 1e300;
    *hi_m = -1e300;
    for (int i = g.shape_poly_first[s]; i < g.shape_poly_first[s] + g.shape_poly_count[s]; ++i) {
      *lo_m = std::min(*lo_m, g.poly_x_m[i] - r);
      *hi_m = std::max(*hi_m, g.poly_x_m[i] + r);
    }
  }
  /// The overlap of its deepest corner.
  static double wallDepth_m(const Wall& w, const GrainStore& g, std::size_t s) {
    double depth = 0;
    for (int e = 0; e < endCount(g, s); ++e) {
      const Vec2 p = end(g, s, e);
      depth = std::max(depth, planeOverlap(w, p.x, p.y, g.shape_rounding_m[s]));
    }
    return depth;
  }
  static double overlapRadius_m(const GrainStore& g, std::size_t s) { return g.shape_rounding_m[s]; }
  template <class C, class P>
  static void outline(const GrainStore& g, std::size_t s, C&& circle, P&& polygon) {
    const int first = g.shape_poly_first[s], n = g.shape_poly_count[s];
    polygon(&g.poly_x_m[first], &g.poly_y_m[first], n);
    const double r = g.shape_rounding_m[s];
    for (int i = 0; i < n; ++i) {
      const int j = first + (i + 1) % n;
      const double x0 = g.poly_x_m[first + i], y0 = g.poly_y_m[first + i];
      const double ex = g.poly_x_m[j] - x0, ey = g.poly_y_m[j] - y0;
      const int steps = static_cast<int>(std::ceil(4 * std::hypot(ex, ey) / r));
      for (int k = 0; k < steps; ++k) circle(x0 + ex * k / steps, y0 + ey * k / steps, r);
    }
  }
};

}  // namespace gc
