// What the engine asks of a circle shape in a world: its one end (the centre, a disk of its radius
// against a wall), its top, x-extent, depth behind a wall, overlap radius, bounding capsule and
// outline. The interface every family unit answers (families.hpp).
#pragma once

#include <cmath>
#include <cstddef>

#include "engine/geometry/segment_distance.hpp"
#include "engine/grain_store.hpp"
#include "engine/walls.hpp"

namespace gc {

/// A segment swept by a radius that holds a whole shape: what the deposit's clusters compare.
struct BoundingCapsule {
  Vec2 p, q;
  double radius_m = 0;
};

/// A segment of a shape's core: centre and half vector (the segment is c +- h).
struct CoreSegment {
  Vec2 c, h;
};

/// The edges of shape s's world vertices (a polygon's, a rounded polygon's core) as segments.
inline int polygonEdges(const GrainStore& g, std::size_t s, CoreSegment* out) {
  const int first = g.shape_poly_first[s], n = g.shape_poly_count[s];
  for (int i = 0; i < n; ++i) {
    const int j = first + (i + 1) % n;
    const Vec2 p = {g.poly_x_m[first + i], g.poly_y_m[first + i]}, q = {g.poly_x_m[j], g.poly_y_m[j]};
    out[i] = {0.5 * (p + q), 0.5 * (q - p)};
  }
  return n;
}

/// The bounding circle of shape s about its centre (shape_radius_m): a circle's, a polygon's and a
/// rounded polygon's bounding capsule.
inline BoundingCapsule boundingCircle(const GrainStore& g, std::size_t s) {
  const Vec2 c = {g.shape_x_m[s], g.shape_y_m[s]};
  return {c, c, g.shape_radius_m[s]};
}

/// The core of a circle or capsule as its one segment, centre +- half vector (zero for a circle).
inline int centreSegment(const GrainStore& g, std::size_t s, CoreSegment* out) {
  out[0] = {{g.shape_x_m[s], g.shape_y_m[s]}, {g.shape_hx_m[s], g.shape_hy_m[s]}};
  return 1;
}

struct CircleFamily {
  static constexpr ShapeFamily kId = ShapeFamily::Circle;
  static constexpr ContactKind kContact = ContactKind::Circle;
  /// ParaView's kind code (paraview_frames.hpp); a circle of a glued grain is told apart there.
  static constexpr int kParaviewKind = 0;

  /// The points a plane touches the shape at, each a disk of contactRadius_m.
  static int endCount(const GrainStore&, std::size_t) { return 1; }
  static Vec2 end(const GrainStore& g, std::size_t s, int) { return {g.shape_x_m[s], g.shape_y_m[s]}; }
  /// The radius of curvature where it touches (the Hertz radius).
  static double contactRadius_m(const GrainStore& g, std::size_t s) { return g.shape_radius_m[s]; }
  /// Its core as segments swept by contactRadius_m (at most ConvexPolygon::kMaxVertices): the centre.
  static int coreSegments(const GrainStore& g, std::size_t s, CoreSegment* out) { return centreSegment(g, s, out); }
  static BoundingCapsule bounds(const GrainStore& g, std::size_t s) { return boundingCircle(g, s); }
  /// The points its top is made of, each as f(x, top).
  template <class F>
  static void topPoints(const GrainStore& g, std::size_t s, F&& f) {
    f(g.shape_x_m[s], g.shape_y_m[s] + g.shape_radius_m[s]);
  }
  static void xRange(const GrainStore& g, std::size_t s, double* lo_m, double* hi_m) {
    *lo_m = g.shape_x_m[s] - g.shape_radius_m[s];
    *hi_m = g.shape_x_m[s] + g.shape_radius_m[s];
  }
  /// How deep it is behind wall w (> 0 when they touch).
  static double wallDepth_m(const Wall& w, const GrainStore& g, std::size_t s) {
    return planeOverlap(w, g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s]);
  }
  /// The radius its overlaps are measured against (the numerical guard).
  static double overlapRadius_m(const GrainStore& g, std::size_t s) { return g.shape_radius_m[s]; }
  /// Its outline for pictures, as circle(x_m, y_m, radius_m) and polygon(x_m*, y_m*, count) parts.
  template <class C, class P>
  static void outline(const GrainStore& g, std::size_t s, C&& circle, P&&) {
    circle(g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s]);
  }
};

}  // namespace gc
