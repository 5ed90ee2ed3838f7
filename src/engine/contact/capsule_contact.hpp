// Where two capsules (or a capsule and a circle: a capsule of zero length) touch.
//
// The contact is at the closest points of the two core segments: overlap = r_a + r_b - distance,
// normal along the line joining them. When the segments are nearly parallel that closest pair jumps
// from one end of the overlapping stretch to the other as the grains rock, which makes a capsule
// lying on another creep. So from 10 degrees down to parallel the contact blends into two points
// at the ends of the overlapping stretch (the part of a whose projection falls on b), which share
// the load: blend weights (1 - w) for the closest point and w/2 for each end, with
// w = (cos^2 theta - cos^2 10deg) / (1 - cos^2 10deg), clamped to [0, 1].
//
// Only touching points carry load, and their weights are renormalised over them in proportion to
// w_i * overlap_i:  W_i = w_i d_i / sum_j w_j d_j.  A point that is about to stop touching
// (d_i -> 0) thus hands its share to the others continuously, the weights of a touching contact
// always sum to 1 (the contact never softens: one touching point carries the whole Hertz force),
// and two points equally deep share the load as w. The normal force is sum W_i Fn(d_i) at each
// point's place, the elastic energy sum W_i E(d_i), the tangential stiffness and damping
// sum W_i kt(d_i) and sum W_i gamma_t(d_i): force, energy and stiffness of one contact are the same
// weighted sums (contact_assembler.hpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/contact/contact_points.hpp"

namespace gc {

namespace capsule_detail {

constexpr double kCos2Parallel = 0.96984631039295421;  // cos^2(10 degrees)

// Crossing cores have no line of centres: then the normal is perpendicular to a's core, towards
// b's centre. Only in that rare case, out of line (capsule_contact.cpp).
[[gnu::cold]] Vec2 crossingNormal(Vec2 ca, Vec2 ha, Vec2 cb);

// A contact point from a point of a's core to the closest point of b's core, with its blend weight
// (renormalised by the caller). Inlined: it runs up to three times for every touching pair.
[[gnu::always_inline]] inline void addPoint(ContactPoints& out, Vec2 on_a, Vec2 on_b, double rsum, double weight, Vec2 ca,
                                            Vec2 ha, Vec2 cb) {
  const Vec2 g = on_b - on_a;
  const double d2 = dot(g, g);
  if (d2 >= rsum * rsum || weight <= 0) return;
  const double d = std::sqrt(d2);
  const Vec2 n = d > 1e-12 * rsum ? (1.0 / d) * g : crossingNormal(ca, ha, cb);
  out.add({on_a, n, rsum - d, weight});
}

// True when no point of b's core comes within rsum of a's core line: b's centre is farther from
// that line than rsum plus b's own reach across it. |cross(ha, x)| / |ha| is the distance of x
// from the line, so both sides are scaled by |ha| and squared (no square root). A circle (ha = 0)
// never passes. Candidate pairs of elongated grains are mostly neighbours side by side or end to
// end that do not touch; this drops the side-by-side ones before the closest points. When it
// passes, the gap across the line less rsum is the pair's separation (a lower bound on it).
[[gnu::always_inline]] inline bool apartAcross(Vec2 ha, double la2, Vec2 g, Vec2 hb, double rsum, double* separation_m) {
  const double gap = std::fabs(cross(ha, g)) - std::fabs(cross(ha, hb));
  if (!(gap > 0 && gap * gap >= rsum * rsum * la2)) return false;
  *separation_m = gap / std::sqrt(la2) - rsum;
  return true;
}

}  // namespace capsule_detail

/// Capsule a: core centre ca, half vector ha (the core is ca +- ha), radius ra; the same for b.
/// When they do not touch, *separation_m gets a lower bound on the gap between them (it is left
/// as it is when they touch). `likely_touching` skips the quick tests for pairs apart and goes
/// straight to the closest points; the result can differ from the tested path only when the
/// pair sits at the touching threshold to within rounding (every scene compared gave
/// byte-identical time series). It runs for every candidate pair of elongated grains, and most are rejected in a few
/// multiplications, before the result is built. Inlined into capsulePair (narrow_phase.hpp): out
/// of line, its Vec2 arguments went through the stack as two 8-byte stores read back as one
/// 16-byte load, a failed store-to-load forwarding that `perf annotate` put at a quarter of its
/// time.
[[gnu::always_inline]] inline ContactPoints capsuleContact(Vec2 ca, Vec2 ha, double ra, Vec2 cb, Vec2 hb, double rb,
                                                          double* separation_m, bool likely_touching = false) {
  // One result, returned from every exit, so that it is built in the caller's place (a second
  // `return {}` made g++ build it apart and copy it out).
  ContactPoints out;
  const double rsum = ra + rb;
  const double la2 = dot(ha, ha), lb2 = dot(hb, hb);
  const Vec2 g = cb - ca;
  if (!likely_touching && (capsule_detail::apartAcross(ha, la2, g, hb, rsum, separation_m) ||
                           capsule_detail::apartAcross(hb, lb2, -1.0 * g, ha, rsum, separation_m)))
    return out;
  const Vec2 a0 = ca - ha, a1 = ca + ha, b0 = cb - hb, b1 = cb + hb;
  const SegmentClosest c = closestPoints(a0, a1, b0, b1);
  if (c.distance2 >= rsum * rsum) {  // the closest points are apart: so is everything
    *separation_m = std::sqrt(c.distance2) - rsum;
    return out;
  }

  // Most touching pairs are not nearly parallel: the comparison cos^2 > cos^2(10 deg), written
  // without a division, sends them straight to the closest points.
  double w = 0;
  const double ab = dot(ha, hb);
  if (la2 > 0 && lb2 > 0 && ab * ab > capsule_detail::kCos2Parallel * la2 * lb2) {
    const double cos2 = ab * ab / (la2 * lb2);
    w = std::min((cos2 - capsule_detail::kCos2Parallel) / (1 - capsule_detail::kCos2Parallel), 1.0);
    // The stretch of a whose projection falls on b (parameters along a, a1 - a0 = 2 ha).
    const double inv_a = 1 / (4 * la2), inv_b = 1 / (4 * lb2);
    const Vec2 da = a1 - a0, db = b1 - b0;
    const double s0 = dot(b0 - a0, da) * inv_a, s1 = dot(b1 - a0, da) * inv_a;
    const double lo = std::max(0.0, std::min(s0, s1)), hi = std::min(1.0, std::max(s0, s1));
    if (hi > lo) {
      for (double s : {lo, hi}) {
        const Vec2 p = a0 + s * da;
        const Vec2 q = b0 + std::clamp(dot(p - b0, db) * inv_b, 0.0, 1.0) * db;  // closest to p on b
        capsule_detail::addPoint(out, p, q, rsum, 0.5 * w, ca, ha, cb);
      }
    } else {
      w = 0;  // end to end: no stretch, the closest points alone
    }
  }
  capsule_detail::addPoint(out, c.c1, c.c2, rsum, 1 - w, ca, ha, cb);
  if (out.count == 1) {
    out.point[0].weight = 1;
  } else if (out.count > 1) {
    double sum = 0;
    for (int i = 0; i < out.count; ++i) sum += out.point[i].weight * out.point[i].overlap_m;
    const double inv_sum = 1 / sum;
    for (int i = 0; i < out.count; ++i) out.point[i].weight *= out.point[i].overlap_m * inv_sum;
  }
  return out;
}

/// The same, for callers that do not need the separation (the energy, tests).
inline ContactPoints capsuleContact(Vec2 ca, Vec2 ha, double ra, Vec2 cb, Vec2 hb, double rb) {
  double separation_m = 0;
  return capsuleContact(ca, ha, ra, cb, hb, rb, &separation_m);
}

}  // namespace gc
