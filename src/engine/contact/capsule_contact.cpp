#include "engine/contact/capsule_contact.hpp"

#include <algorithm>
#include <cmath>

namespace gc {

namespace {

constexpr double kCos2Parallel = 0.96984631039295421;  // cos^2(10 degrees)

// Crossing cores have no line of centres: then the normal is perpendicular to a's core, towards
// b's centre. Computed only in that rare case.
Vec2 crossingNormal(Vec2 ca, Vec2 ha, Vec2 cb) {
  Vec2 n{-ha.y, ha.x};
  const double l = std::sqrt(dot(n, n));
  n = l > 0 ? (1.0 / l) * n : Vec2{1, 0};
  return dot(n, cb - ca) < 0 ? -1.0 * n : n;
}

// A contact point from a point of a's core to the closest point of b's core, with its blend weight
// (renormalised by the caller).
void addPoint(ContactPoints& out, Vec2 on_a, Vec2 on_b, double rsum, double weight, Vec2 ca, Vec2 ha, Vec2 cb) {
  const Vec2 g = on_b - on_a;
  const double d2 = dot(g, g);
  if (d2 >= rsum * rsum || weight <= 0) return;
  const double d = std::sqrt(d2);
  const Vec2 n = d > 1e-12 * rsum ? (1.0 / d) * g : crossingNormal(ca, ha, cb);
  out.add({on_a, n, rsum - d, weight});
}

}  // namespace

ContactPoints capsuleContact(Vec2 ca, Vec2 ha, double ra, Vec2 cb, Vec2 hb, double rb) {
  ContactPoints out;
  const Vec2 a0 = ca - ha, a1 = ca + ha, b0 = cb - hb, b1 = cb + hb;
  const double rsum = ra + rb;
  const SegmentClosest c = closestPoints(a0, a1, b0, b1);
  if (c.distance2 >= rsum * rsum) return out;  // the closest points are apart: so is everything

  double w = 0;
  const double la2 = dot(ha, ha), lb2 = dot(hb, hb);
  if (la2 > 0 && lb2 > 0) {
    const double cos2 = dot(ha, hb) * dot(ha, hb) / (la2 * lb2);
    w = std::clamp((cos2 - kCos2Parallel) / (1 - kCos2Parallel), 0.0, 1.0);
  }
  if (w > 0) {
    // The stretch of a whose projection falls on b.
    const double s0 = dot(b0 - a0, a1 - a0) / (4 * la2), s1 = dot(b1 - a0, a1 - a0) / (4 * la2);
    const double lo = std::max(0.0, std::min(s0, s1)), hi = std::min(1.0, std::max(s0, s1));
    if (hi > lo) {
      for (double s : {lo, hi}) {
        const Vec2 p = a0 + s * (a1 - a0);
        const Vec2 q = b0 + closestParameter(b0, b1, p) * (b1 - b0);
        addPoint(out, p, q, rsum, 0.5 * w, ca, ha, cb);
      }
    } else {
      w = 0;  // end to end: no stretch, the closest points alone
    }
  }
  addPoint(out, c.c1, c.c2, rsum, 1 - w, ca, ha, cb);
  if (out.count == 1) {
    out.point[0].weight = 1;
  } else if (out.count > 1) {
    double sum = 0;
    for (int i = 0; i < out.count; ++i) sum += out.point[i].weight * out.point[i].overlap_m;
    for (int i = 0; i < out.count; ++i) out.point[i].weight *= out.point[i].overlap_m / sum;
  }
  return out;
}

}  // namespace gc
