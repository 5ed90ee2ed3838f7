// What the engine asks of a sharp convex polygon in a world (the interface of circle_family.hpp):
// its top (its centre with its highest vertex), x-extent and depth behind a wall from its world
// vertices, the radius of the circle of its area as its overlap radius (its bounding radius would
// let a rectangle sink by half its length; its overlap is the area law's depth S / L), its
// bounding circle, and its vertices as outline. It meets a wall through the area law
// (polygon_contact.hpp), not at ends: its one "end" is its centre, for the contact lists.
#pragma once

#include <algorithm>
#include <cstddef>

#include "engine/families/circle_family.hpp"

namespace gc {

struct PolygonFamily {
  static constexpr ShapeFamily kId = ShapeFamily::Polygon;
  static constexpr ContactKind kContact = ContactKind::Area;
  static constexpr int kParaviewKind = 0;

  static int endCount(const GrainStore&, std::size_t) { return 1; }
  static Vec2 end(const GrainStore& g, std::size_t s, int) { return {g.shape_x_m[s], g.shape_y_m[s]}; }
  static double contactRadius_m(const GrainStore& g, std::size_t s) { return g.shape_radius_m[s]; }
  /// Its edges (swept by nothing: the area law, not these, makes its contacts).
  static int coreSegments(const GrainStore& g, std::size_t s, CoreSegment* out) { return polygonEdges(g, s, out); }
  static BoundingCapsule bounds(const GrainStore& g, std::size_t s) { return boundingCircle(g, s); }
  template <class F>
  static void topPoints(const GrainStore& g, std::size_t s, F&& f) {
    double top = -1e300;
    for (int i = g.shape_poly_first[s]; i < g.shape_poly_first[s] + g.shape_poly_count[s]; ++i)
      top = std::max(top, g.poly_y_m[i]);
    f(g.shape_x_m[s], top);
  }
  static void xRange(const GrainStore& g, std::size_t s, double* lo_m, double* hi_m) {
    *lo_m = 1e300;
    *hi_m = -1e300;
    for (int i = g.shape_poly_first[s]; i < g.shape_poly_first[s] + g.shape_poly_count[s]; ++i) {
      *lo_m = std::min(*lo_m, g.poly_x_m[i]);
      *hi_m = std::max(*hi_m, g.poly_x_m[i]);
    }
  }
  /// The depth of its deepest vertex.
  static double wallDepth_m(const Wall& w, const GrainStore& g, std::size_t s) {
    double depth = 0;
    for (int v = g.shape_poly_first[s]; v < g.shape_poly_first[s] + g.shape_poly_count[s]; ++v)
      depth = std::max(depth, w.offset_m - (w.nx * g.poly_x_m[v] + w.ny * g.poly_y_m[v]));
    return depth;
  }
  static double overlapRadius_m(const GrainStore& g, std::size_t s) { return g.areaRadius_m(s); }
  template <class C, class P>
  static void outline(const GrainStore& g, std::size_t s, C&&, P&& polygon) {
    const int first = g.shape_poly_first[s];
    polygon(&g.poly_x_m[first], &g.poly_y_m[first], g.shape_poly_count[s]);
  }
};

}  // namespace gc
