// The overlap of two convex polygons, what the area contact law of polygon grains reads (Feng &
// Owen 2004; Feng, Han & Owen 2012): the overlap polygon (Sutherland-Hodgman clipping of a by
// b's edges), its area S and centroid, and the derivative of S under rigid motions of b.
//
// Moving b by dx changes S through the part of b's boundary that lies inside a:
//   dS = G . dx,  G = sum over the overlap's edges on b's boundary of (edge length) x (outward normal),
// and turning b by dtheta about a point o changes it by sum L_e cross(m_e - o, n_e) dtheta (m_e the
// edge's midpoint): as a load spread uniformly along those edges would. When the boundaries cross
// twice (every contact of grains that overlap a little) that boundary part and the chord joining
// the two crossing points close a loop, so G = -L n with L the chord's length and n the chord's
// normal from a into b, and the load acts at the chord's midpoint. A force W'(S) |G| n acting on
// that line derives from the potential W(S) under any rigid motion: the area law conserves energy.
// polygon_overlap_test.cpp checks G and the moment against finite differences of S.
#pragma once

#include <cmath>
#include <utility>

#include "engine/geometry/convex_polygon.hpp"

namespace gc {

/// The part of `p` on the side n . x <= offset of a line, into `out` (not p).
inline void clipHalfPlane(const ConvexPolygon& p, Vec2 n, double offset, ConvexPolygon* out) {
  out->count = 0;
  if (p.count == 0) return;
  Vec2 q = p.v[p.count - 1];
  double dq = dot(n, q) - offset;
  for (int i = 0; i < p.count; ++i) {
    const Vec2 r = p.v[i];
    const double dr = dot(n, r) - offset;
    // The edge q -> r: its crossing, then r if it is inside (the same vertices, in the same order
    // from the second, as walking each edge from its start).
    if ((dq < 0 && dr > 0) || (dq > 0 && dr < 0)) out->add(q + (dq / (dq - dr)) * (r - q));
    if (dr <= 0) out->add(r);
    q = r;
    dq = dr;
  }
}

/// The same, returned.
inline ConvexPolygon clipHalfPlane(const ConvexPolygon& p, Vec2 n, double offset) {
  ConvexPolygon out;
  clipHalfPlane(p, n, offset, &out);
  return out;
}

struct PolygonOverlap {
  ConvexPolygon region;  // the overlap, counter-clockwise
  double area_m2 = 0;
  Vec2 centroid;
  double chord_m = 0;    // |G|: the chord's length when the boundaries cross twice
  Vec2 normal;           // -G / |G|: unit, from a into b (moving b along it reduces S)
  Vec2 load_point;       // a point of the line the load G acts along (the chord's midpoint, for two crossings)
  bool touching() const { return area_m2 > 0 && chord_m > 0; }
};

/// The overlap of a and b (both counter-clockwise). Not touching: area 0.
inline PolygonOverlap polygonOverlap(const ConvexPolygon& a, const ConvexPolygon& b) {
  PolygonOverlap o;
  // Clipped edge by edge of b, between two buffers: the result ends in o.region.
  ConvexPolygon spare;
  ConvexPolygon* from = &o.region;
  ConvexPolygon* to = &spare;
  o.region = a;
  for (int i = 0; i < b.count && from->count > 0; ++i) {
    const Vec2 p = b.v[i], q = b.v[(i + 1) % b.count];
    const Vec2 n = {q.y - p.y, p.x - q.x};  // outward normal of b's edge (counter-clockwise b)
    clipHalfPlane(*from, n, dot(n, p), to);
    std::swap(from, to);
  }
  if (from != &o.region) o.region = *from;
  const ConvexPolygon& r = o.region;
  if (r.count < 3) {
    o.region.count = 0;
    return o;
  }
  o.area_m2 = polygonArea_m2(r);
  if (!(o.area_m2 > 0)) return o;
  o.centroid = polygonCentroid(r);
  // The overlap's edges that lie on b's boundary (their midpoints do, within a tolerance relative
  // to b's size); the overlap is inside b, so its outward normals there are b's.
  double size = 0;
  for (int i = 0; i < b.count; ++i) size = std::max(size, std::fabs(b.v[i].x - b.v[0].x) + std::fabs(b.v[i].y - b.v[0].y));
  const double tol = 1e-9 * size;
  // b's edges as unit vectors, once (in a ConvexPolygon: storage left uninitialised).
  ConvexPolygon edges;
  for (int k = 0; k < b.count; ++k) {
    const Vec2 e = b.v[(k + 1) % b.count] - b.v[k];
    const double len = std::sqrt(dot(e, e));
    edges.add(len > 0 ? (1.0 / len) * e : Vec2{0, 0});
  }
  const Vec2* unit = edges.v;
  Vec2 G;
  double moment = 0;  // about the origin
  for (int i = 0; i < r.count; ++i) {
    const Vec2 p = r.v[i], q = r.v[(i + 1) % r.count];
    const Vec2 m = 0.5 * (p + q);
    bool on_b = false;
    for (int k = 0; k < b.count && !on_b; ++k)
      on_b = (unit[k].x != 0 || unit[k].y != 0) && std::fabs(cross(unit[k], m - b.v[k])) <= tol;
    if (!on_b) continue;
    const Vec2 ln = {q.y - p.y, p.x - q.x};  // length x outward normal
    G = G + ln;
    moment += cross(m, ln);
  }
  const double g = std::sqrt(dot(G, G));
  if (!(g > 0)) return o;  // b inside a, or touching along a line: no load
  o.chord_m = g;
  o.normal = (-1.0 / g) * G;
  // The point of the load's line nearest the overlap's centroid: cross(p, G) = moment.
  o.load_point = o.centroid + ((cross(o.centroid, G) - moment) / g) * Vec2{-G.y / g, G.x / g};
  return o;
}

}  // namespace gc
