// Where two shapes touch whose cores are segments swept by a radius (families of ContactKind
// Segments, e.g. rounded polygons, meeting one another, circles or capsules). Each shape's core is
// a set of segments (a circle's centre, a capsule's core, a rounded polygon's edges: the family's
// coreSegments), each swept by the shape's contact radius; the contact is that of the two nearest
// segments taken as two capsules (capsule_contact.hpp): one Hertz point at the closest points of
// the cores when a corner touches, the capsule's blend of two points sharing the load when two
// faces lie within 10 degrees of parallel. While the cores do not cross, the nearest pair of
// segments holds the closest points of the two cores, so the overlap r_a + r_b - distance is
// exact (the nearest pair is found by the ends' distances to the other segment: two segments that
// do not cross are nearest at an end of one of them).
//
// When two segment pairs are equally near (a corner against a face: both edges meeting at the
// corner reach the face at the corner; two corners: four pairs), the pair most face to face is
// taken (nearest to parallel and side by side across the gap, not end to end): a face lying on a
// face is then always that pair of faces, whose blend makes it rest without rocking, and as the
// faces turn apart past 10 degrees the blend has handed the whole load to the closest points,
// which the two pairs share. So the contact does not jump when the nearest pair changes.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/contact/capsule_contact.hpp"
#include "engine/contact/contact_points.hpp"
#include "engine/grain_store.hpp"
#include "engine/shape_geometry.hpp"

namespace gc {

namespace segment_detail {

/// The gap of two segments: the squared distance and the vector between their nearest points.
struct Gap {
  double d2 = 1e300;
  Vec2 v;
};

/// The gap from point c to segment [p, q], kept in *best when nearer.
inline void pointSegment(Vec2 p, Vec2 q, Vec2 c, Gap* best) {
  const Vec2 e = p + closestParameter(p, q, c) * (q - p) - c;
  const double d2 = dot(e, e);
  if (d2 < best->d2) *best = {d2, e};
}

/// The gap of two segments that do not cross: the nearest of an end of one to the other. Unlike
/// the closest points of the two lines it stays exact to rounding when the segments are nearly
/// parallel, so that equally near pairs (a corner against a face, reached along either edge of the
/// corner) compare equal to rounding.
inline Gap segmentGap(const CoreSegment& a, const CoreSegment& b) {
  const Vec2 a0 = a.c - a.h, a1 = a.c + a.h, b0 = b.c - b.h, b1 = b.c + b.h;
  Gap g;
  pointSegment(b0, b1, a0, &g);
  pointSegment(b0, b1, a1, &g);
  pointSegment(a0, a1, b0, &g);
  pointSegment(a0, a1, b1, &g);
  return g;
}

/// How much a pair of segments lies face to face across its gap: cos^2 of the angle between them
/// times sin^2 of the angle between a and the gap (1 for parallel segments side by side, 0 for a
/// point, for crossing directions or for parallel segments end to end).
inline double faceToFace(const CoreSegment& a, const CoreSegment& b, const Gap& gap) {
  const double la2 = dot(a.h, a.h), lb2 = dot(b.h, b.h), ab = dot(a.h, b.h);
  if (!(la2 > 0 && lb2 > 0)) return 0.0;
  const double g2 = dot(gap.v, gap.v), across = cross(a.h, gap.v);
  const double side = g2 > 0 ? across * across / (la2 * g2) : 1.0;
  return ab * ab / (la2 * lb2) * side;
}

}  // namespace segment_detail

/// The contact of shapes sa and sb, neither touching by the area law (no points when they do not
/// touch).
inline ContactPoints segmentCoreContact(const GrainStore& g, std::size_t sa, std::size_t sb) {
  CoreSegment a[ConvexPolygon::kMaxVertices], b[ConvexPolygon::kMaxVertices];
  const int na = coreSegments(g, sa, a), nb = coreSegments(g, sb, b);
  const double ra = contactRadius_m(g, sa), rb = contactRadius_m(g, sb), rsum = ra + rb;
  // Pairs whose distances differ by less than this are equally near (rounding of the coordinates).
  const double tie_m = 1e-9 * rsum;
  int best_i = -1, best_j = -1;
  double best_d = 0, best_parallel = 0;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      const segment_detail::Gap gap = segment_detail::segmentGap(a[i], b[j]);
      const double d = std::sqrt(gap.d2);
      const double parallel = segment_detail::faceToFace(a[i], b[j], gap);
      if (best_i < 0 || d < best_d - tie_m || (d <= best_d + tie_m && parallel > best_parallel)) {
        if (best_i < 0 || d < best_d) best_d = d;
        best_i = i;
        best_j = j;
        best_parallel = parallel;
      }
    }
  if (best_d >= rsum) return {};
  return capsuleContact(a[best_i].c, a[best_i].h, ra, b[best_j].c, b[best_j].h, rb);
}

}  // namespace gc
