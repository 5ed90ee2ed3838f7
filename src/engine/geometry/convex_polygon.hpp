// Convex polygons in the plane: the shape of polygon grains and of the overlap of two of them.
// Vertices counter-clockwise, at most kMaxVertices: a grain has 3-8, a circle meeting a polygon
// takes part as a 24-gon and a capsule as a stadium of 26 points (polygon_contact.hpp), and the
// overlap of two convex polygons has at most the sum of their vertex counts (26 + 8 = 34).
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/geometry/segment_distance.hpp"

namespace gc {

struct ConvexPolygon {
  static constexpr int kMaxVertices = 40;
  // Every polygon contact builds several of these (the two grains, the clipping buffers, the
  // overlap): the vertices beyond `count` are never read, so they are left uninitialised and a
  // copy copies `count` of them. Zeroing and copying all of them was a fifth of a polygon contact's time.
  union {
    Vec2 v[kMaxVertices];
  };
  int count = 0;

  ConvexPolygon() {}
  ConvexPolygon(const ConvexPolygon& o) { *this = o; }
  ConvexPolygon& operator=(const ConvexPolygon& o) {
    count = std::min(o.count, kMaxVertices);  // never more; said so that the compiler sees the bound
    for (int i = 0; i < count; ++i) v[i] = o.v[i];
    return *this;
  }
  void add(Vec2 p) { v[count++] = p; }
};

/// Signed area (> 0 counter-clockwise), by the shoelace formula.
inline double polygonArea_m2(const ConvexPolygon& p) {
  double a = 0;
  for (int i = 0; i < p.count; ++i) a += cross(p.v[i], p.v[(i + 1) % p.count]);
  return 0.5 * a;
}

/// Centroid of the enclosed area (the vertices' mean for a degenerate polygon).
inline Vec2 polygonCentroid(const ConvexPolygon& p) {
  double a = 0;
  Vec2 c;
  for (int i = 0; i < p.count; ++i) {
    const Vec2 q = p.v[i], r = p.v[(i + 1) % p.count];
    const double w = cross(q, r);
    a += w;
    c = c + w * (q + r);
  }
  if (std::fabs(a) < 1e-300) {
    Vec2 m;
    for (int i = 0; i < p.count; ++i) m = m + (1.0 / p.count) * p.v[i];
    return m;
  }
  return (1.0 / (3.0 * a)) * c;
}

/// Polar second moment of area about the origin, integral of |r|^2 dA (for the moment of inertia).
inline double polygonPolarMoment_m4(const ConvexPolygon& p) {
  double j = 0;
  for (int i = 0; i < p.count; ++i) {
    const Vec2 q = p.v[i], r = p.v[(i + 1) % p.count];
    j += cross(q, r) * (dot(q, q) + dot(q, r) + dot(r, r));
  }
  return j / 12.0;
}

/// The length of the longest edge.
inline double polygonLongestEdge_m(const ConvexPolygon& p) {
  double l = 0;
  for (int i = 0; i < p.count; ++i) {
    const Vec2 e = p.v[(i + 1) % p.count] - p.v[i];
    l = std::max(l, std::sqrt(dot(e, e)));
  }
  return l;
}

/// A regular polygon of k sides with circumradius R, a vertex on the +x axis.
inline ConvexPolygon regularPolygon(int k, double circumradius_m) {
  ConvexPolygon p;
  for (int i = 0; i < k; ++i) {
    const double t = 2 * 3.14159265358979323846 * i / k;
    p.add({circumradius_m * std::cos(t), circumradius_m * std::sin(t)});
  }
  return p;
}

/// A rectangle of length L along x and width w, centred on the origin.
inline ConvexPolygon rectangle(double length_m, double width_m) {
  ConvexPolygon p;
  const double a = 0.5 * length_m, b = 0.5 * width_m;
  p.add({-a, -b});
  p.add({a, -b});
  p.add({a, b});
  p.add({-a, b});
  return p;
}

/// The polygon turned by `angle` and moved to `at`.
inline ConvexPolygon placed(const ConvexPolygon& body, Vec2 at, double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  ConvexPolygon p;
  for (int i = 0; i < body.count; ++i) p.add({at.x + c * body.v[i].x - s * body.v[i].y, at.y + s * body.v[i].x + c * body.v[i].y});
  return p;
}

}  // namespace gc
