// What the measurements, the guard, the wall contacts and the pictures ask of one shape's
// geometry, each question answered by the unit of the shape's family (families/: a circle, a
// capsule, a convex polygon, a rounded polygon) through the registry visitFamily. The deposit, the
// surface profile, the numerical guard, the contact lists and the grain outlines ask only these
// functions; a new family answers them in its own unit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/families/registry.hpp"
#include "engine/grain_store.hpp"
#include "engine/walls.hpp"

namespace gc {

/// The points a plane touches shape s at, each a disk of contactRadius_m: a circle's centre, a
/// capsule's two core ends (e = 0, 1), a rounded polygon's core vertices (a polygon's centre, which
/// meets walls through the area law). Wall contact slots are numbered GrainStore::wallSlot(s, e).
inline int endCount(const GrainStore& g, std::size_t s) {
  return visitFamily(g.shape_family[s], [&](auto f) { return decltype(f)::endCount(g, s); });
}
inline Vec2 endPoint(const GrainStore& g, std::size_t s, int e) {
  return visitFamily(g.shape_family[s], [&](auto f) { return decltype(f)::end(g, s, e); });
}

/// The radius of curvature of shape s where it touches (the Hertz radius): a circle's or a
/// capsule's radius, a rounded polygon's rounding radius.
inline double contactRadius_m(const GrainStore& g, std::size_t s) {
  return visitFamily(g.shape_family[s], [&](auto f) { return decltype(f)::contactRadius_m(g, s); });
}

/// How shape s touches (its family's kContact).
inline ContactKind contactKind(const GrainStore& g, std::size_t s) {
  return visitFamily(g.shape_family[s], [](auto f) { return decltype(f)::kContact; });
}

/// Shape s's core as segments swept by contactRadius_m, into out (at most ConvexPolygon::kMaxVertices);
/// returns their count.
inline int coreSegments(const GrainStore& g, std::size_t s, CoreSegment* out) {
  return visitFamily(g.shape_family[s], [&](auto f) { return decltype(f)::coreSegments(g, s, out); });
}

/// A segment swept by a radius that holds shape s (a circle's or a polygon's bounding circle, a
/// capsule itself).
inline BoundingCapsule boundingCapsule(const GrainStore& g, std::size_t s) {
  return visitFamily(g.shape_family[s], [&](auto f) { return decltype(f)::bounds(g, s); });
}

/// The points a shape's top is made of, each as f(x, top): a circle's centre with its top; a
/// capsule's two core ends, each with the top of its cap (the top of a capsule is at one of its
/// ends); a polygon's centre with its highest vertex; a rounded polygon's core vertices, each with
/// the top of its corner. The deposit's height near the axis and the surface profile bin these by x.
template <class F>
void forEachTopPoint(const GrainStore& g, std::size_t s, F&& fn) {
  visitFamily(g.shape_family[s], [&](auto f) { decltype(f)::topPoints(g, s, fn); });
}

/// The highest point of shape s.
inline double shapeTop_m(const GrainStore& g, std::size_t s) {
  double top = -1e300;
  forEachTopPoint(g, s, [&](double, double y_m) { top = std::max(top, y_m); });
  return top;
}

/// The leftmost and rightmost x of shape s.
inline void shapeXRange(const GrainStore& g, std::size_t s, double* lo_m, double* hi_m) {
  visitFamily(g.shape_family[s], [&](auto f) { decltype(f)::xRange(g, s, lo_m, hi_m); });
}

/// How deep shape s is behind wall w (> 0 when they touch): a circle's, a capsule end's or a rounded
/// polygon corner's overlap, the depth of a polygon's deepest vertex.
inline double wallDepth_m(const Wall& w, const GrainStore& g, std::size_t s) {
  return visitFamily(g.shape_family[s], [&](auto f) { return decltype(f)::wallDepth_m(w, g, s); });
}

/// The radius an overlap of shape s is measured against: its contact radius, but for a polygon the
/// radius of the circle of its area (polygon_family.hpp).
inline double overlapRadius_m(const GrainStore& g, std::size_t s) {
  return visitFamily(g.shape_family[s], [&](auto f) { return decltype(f)::overlapRadius_m(g, s); });
}

/// The outline of shape s for pictures, as circles (circle(x_m, y_m, radius_m): a circle; a capsule
/// as overlapping circles along its core, a quarter radius apart) or as a polygon
/// (polygon(x_m, y_m, count): its world vertices, counter-clockwise); a rounded polygon as its core
/// polygon and circles of its rounding radius along every edge.
template <class Circle, class Polygon>
void forEachOutlinePart(const GrainStore& g, std::size_t s, Circle&& circle, Polygon&& polygon) {
  visitFamily(g.shape_family[s], [&](auto f) { decltype(f)::outline(g, s, circle, polygon); });
}

}  // namespace gc
