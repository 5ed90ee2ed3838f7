// Closest points of two segments in the plane (Ericson, Real-Time Collision Detection, 5.1.9),
// including the degenerate cases: a segment of zero length is a point, parallel segments get the
// closest pair with the smallest parameter on the first. Used for capsule contacts: the overlap of
// two capsules is r1 + r2 - the distance of their core segments.
#pragma once

#include <algorithm>
#include <cmath>

namespace gc {

struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

struct SegmentClosest {
  double s = 0, t = 0;  // parameters in [0, 1] on segment 1 (p1 + s d1) and segment 2 (p2 + t d2)
  Vec2 c1, c2;          // the closest points
  double distance2 = 0;
};

/// Closest point of segment [p, q] to point c: its parameter in [0, 1].
inline double closestParameter(Vec2 p, Vec2 q, Vec2 c) {
  const Vec2 d = q - p;
  const double len2 = dot(d, d);
  if (len2 <= 0) return 0.0;
  return std::clamp(dot(c - p, d) / len2, 0.0, 1.0);
}

inline SegmentClosest closestPoints(Vec2 p1, Vec2 q1, Vec2 p2, Vec2 q2) {
  const Vec2 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  constexpr double eps = 1e-300;
  SegmentClosest out;
  double s = 0, t = 0;
  if (a <= eps && e <= eps) {
    s = t = 0;  // two points
  } else if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);  // first is a point
  } else {
    const double c = dot(d1, r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);  // second is a point
    } else {
      const double b = dot(d1, d2), denom = a * e - b * b;
      // Parallel (denom = 0): any s works; take 0 and let the clamping below pick t.
      s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  out.s = s;
  out.t = t;
  out.c1 = p1 + s * d1;
  out.c2 = p2 + t * d2;
  const Vec2 g = out.c1 - out.c2;
  out.distance2 = dot(g, g);
  return out;
}

}  // namespace gc
