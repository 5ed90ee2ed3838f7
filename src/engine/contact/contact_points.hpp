// Where two shapes touch: one point (circles, a circle or a capsule end on a wall, crossing
// capsules) or up to three weighted points (nearly parallel capsules, capsule_contact.hpp).
#pragma once

#include "engine/geometry/segment_distance.hpp"

namespace gc {

struct ContactPoint {
  Vec2 on_a;         // the point of a's core (centre or core segment) the contact is measured from
  Vec2 normal;       // unit, from a to b (into the wall for a wall contact)
  double overlap_m;  // > 0: only touching points are listed
  double weight;     // share of this point in the contact; the weights of a contact sum to 1
};

/// At most kMax touching points; count = 0 when the shapes do not touch.
template <int kMax>
struct ContactPointSet {
  static constexpr int kMaxPoints = kMax;
  ContactPoint point[kMax];
  int count = 0;
  void add(const ContactPoint& p) { point[count++] = p; }
};

using SingleContact = ContactPointSet<1>;
using ContactPoints = ContactPointSet<3>;

}  // namespace gc
