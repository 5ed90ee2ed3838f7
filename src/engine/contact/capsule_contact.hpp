// Where two capsules (or a capsule and a circle: a capsule of zero length) touch.
//
// The contact is at the closest points of the two core segments: overlap = r_a + r_b - distance,
// normal along the line joining them. When the segments are nearly parallel that closest pair jumps
// from one end of the overlapping stretch to the other as the grains rock, which makes a capsule
// lying on another creep. So from 10 degrees down to parallel the contact blends into two points
// at the ends of the overlapping stretch (the part of a whose projection falls on b), which share
// the load: weights (1 - w) for the closest point and w/2 for each end, with
// w = (cos^2 theta - cos^2 10deg) / (1 - cos^2 10deg), clamped to [0, 1]. Every weight and every
// overlap varies continuously with the configuration, so the force does too, and two points give
// the restoring torque that keeps a capsule resting on another still.
#pragma once

#include "engine/geometry/segment_distance.hpp"

namespace gc {

struct ContactPoint {
  Vec2 on_a;        // the point of a's core segment the contact is measured from
  Vec2 normal;      // unit, from a to b
  double overlap_m; // > 0 for a touching point
  double weight;    // share of this point in the contact (the weights sum to 1)
};

struct ContactPoints {
  ContactPoint point[3];
  int count = 0;       // points with overlap > 0
  double deepest_m = 0;  // the largest overlap, <= 0 when the grains do not touch
};

/// Capsule a: core centre ca, half vector ha (the core is ca +- ha), radius ra; the same for b.
ContactPoints capsuleContact(Vec2 ca, Vec2 ha, double ra, Vec2 cb, Vec2 hb, double rb);

}  // namespace gc
