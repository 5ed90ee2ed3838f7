// Where two shapes touch: one point (circles, a circle or a capsule end on a wall, crossing
// capsules) or up to three weighted points (nearly parallel capsules, capsule_contact.hpp).
#pragma once

#include <algorithm>
#include <cmath>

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
  // Every candidate pair of capsules builds one, and most build an empty one: the points beyond
  // `count` are never read, so they are left uninitialised (as ConvexPolygon's vertices) and a
  // copy copies `count` of them. Zeroing all three points of an empty set (152 bytes by
  // `rep stos`) was a tenth of the capsule narrow phase's time in `perf record` of
  // shape_cost_bench.
  union {
    ContactPoint point[kMax];
  };
  int count = 0;

  ContactPointSet() {}
  ContactPointSet(const ContactPointSet& o) { *this = o; }
  ContactPointSet& operator=(const ContactPointSet& o) {
    count = std::min(o.count, kMax);  // never more; said so that the compiler sees the bound
    for (int i = 0; i < count; ++i) point[i] = o.point[i];
    return *this;
  }
  void add(const ContactPoint& p) { point[count++] = p; }
};

using SingleContact = ContactPointSet<1>;
using ContactPoints = ContactPointSet<3>;

/// Where point q acts: along its normal from a's core (ra: a's contact radius), in the middle of
/// the overlap. The force pass (contact_assembler.hpp) and the contact's frame for output
/// (contact_frame.hpp) both place a point so.
inline Vec2 contactPointOf(const ContactPoint& q, double ra) {
  const double reach = ra - 0.5 * q.overlap_m;
  return {q.on_a.x + q.normal.x * reach, q.on_a.y + q.normal.y * reach};
}

/// The unit normal of a contact of several points: the sum (mx, my) of their weighted normals made
/// unit, or the first point's normal when they cancel.
inline Vec2 meanNormal(double mx, double my, const ContactPoint& first) {
  const double norm = std::sqrt(mx * mx + my * my);
  return norm > 0 ? Vec2{mx / norm, my / norm} : first.normal;
}

}  // namespace gc
