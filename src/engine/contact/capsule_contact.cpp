#include "engine/contact/capsule_contact.hpp"

#include <cmath>

namespace gc::capsule_detail {

// Crossing cores have no line of centres: then the normal is perpendicular to a's core, towards
// b's centre. Computed only in that rare case.
Vec2 crossingNormal(Vec2 ca, Vec2 ha, Vec2 cb) {
  Vec2 n{-ha.y, ha.x};
  const double l = std::sqrt(dot(n, n));
  n = l > 0 ? (1.0 / l) * n : Vec2{1, 0};
  return dot(n, cb - ca) < 0 ? -1.0 * n : n;
}

}  // namespace gc::capsule_detail
