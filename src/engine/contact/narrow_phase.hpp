// Narrow phase, one function per pair of shape kinds (as Box2D registers a collide function per
// pair of shape types): circle-circle and pairs with a capsule (a circle is a capsule of zero
// length there) here, pairs with a polygon in polygon_contact.hpp, pairs with a core of segments
// (rounded polygons and rectangles) in segment_core_contact.hpp, and a shape end against a wall.
// The pair list records each pair's kind when the broadphase first reports it, so a scene with
// one capsule sends only that capsule's pairs down the capsule path.
#pragma once

#include <cmath>

#include "engine/contact/capsule_contact.hpp"
#include "engine/contact/contact_points.hpp"
#include "engine/grain_store.hpp"
#include "engine/shape_geometry.hpp"
#include "engine/walls.hpp"

namespace gc {

enum class PairKind : unsigned char {
  CircleCircle = 0,
  WithCapsule = 1,  // circle-capsule or capsule-capsule
  WithPolygon = 2,  // a polygon and any shape: the area law (polygon_contact.hpp)
  WithSegments = 3,  // a core of segments (a rounded polygon) and a circle, capsule or such a core
                     // (segment_core_contact.hpp)
};

/// The pair's kind from how the two shapes touch (their families' ContactKind, as Box2D registers a
/// collide function per pair of shape types): the more general of the two decides, so a new family
/// of ContactKind Segments needs no entry here. A sharp polygon never meets a core of segments
/// (GrainStore::addGrain refuses the mixture).
inline PairKind pairKind(const GrainStore& g, int sa, int sb) {
  const ContactKind a = contactKind(g, sa), b = contactKind(g, sb);
  if (a == ContactKind::Area || b == ContactKind::Area) return PairKind::WithPolygon;
  if (a == ContactKind::Segments || b == ContactKind::Segments) return PairKind::WithSegments;
  if (a == ContactKind::Capsule || b == ContactKind::Capsule) return PairKind::WithCapsule;
  return PairKind::CircleCircle;
}

/// Two circles: one point on the line of centres, or false when they do not touch.
inline bool circleCircle(const GrainStore& g, int sa, int sb, SingleContact* out) {
  const double dx = g.shape_x_m[sb] - g.shape_x_m[sa];
  const double dy = g.shape_y_m[sb] - g.shape_y_m[sa];
  const double rsum = g.shape_radius_m[sa] + g.shape_radius_m[sb];
  const double d2 = dx * dx + dy * dy;
  if (d2 >= rsum * rsum) return false;
  const double dist = std::sqrt(d2);
  const double inv_dist = 1.0 / dist;
  out->count = 1;
  out->point[0] = {{g.shape_x_m[sa], g.shape_y_m[sa]}, {dx * inv_dist, dy * inv_dist}, rsum - dist, 1.0};
  return true;
}

/// True when the bounding circles of a pair with a capsule are apart; their gap is then the
/// pair's separation. Most candidate pairs of elongated grains (their fat AABBs are large) do not
/// touch, and a fifth of them fail this test: the pair loop asks it before it calls the capsule
/// path at all.
inline bool capsuleBoundsApart(const GrainStore& g, int sa, int sb, double* separation_m) {
  const double dx = g.shape_x_m[sb] - g.shape_x_m[sa], dy = g.shape_y_m[sb] - g.shape_y_m[sa];
  const double reach = g.shape_half_length_m[sa] + g.shape_half_length_m[sb] + g.shape_radius_m[sa] + g.shape_radius_m[sb];
  const double d2 = dx * dx + dy * dy;
  if (d2 < reach * reach) return false;
  *separation_m = std::sqrt(d2) - reach;
  return true;
}

/// A pair with at least one capsule (capsule_contact.hpp) whose bounding circles overlap.
/// Inlined into pair_pass.hpp's capsulePairForce (and the energy), so that the points stay in its frame
/// (2% of a settled capsule column's step, shape_cost_bench).
/// When they do not touch, *separation_m gets a lower bound on their gap. `likely_touching`
/// (they touched at the last step) skips the quick tests for pairs apart.
[[gnu::always_inline]] inline ContactPoints capsulePair(const GrainStore& g, int sa, int sb, double* separation_m,
                                                        bool likely_touching = false) {
  return capsuleContact({g.shape_x_m[sa], g.shape_y_m[sa]}, {g.shape_hx_m[sa], g.shape_hy_m[sa]}, g.shape_radius_m[sa],
                        {g.shape_x_m[sb], g.shape_y_m[sb]}, {g.shape_hx_m[sb], g.shape_hy_m[sb]}, g.shape_radius_m[sb],
                        separation_m, likely_touching);
}

/// A disc of radius r at (px, py) against a wall; the normal points from the grain into the wall.
/// False when they do not touch.
inline bool planeAt(const Wall& w, double px, double py, double r, SingleContact* out) {
  const double overlap = planeOverlap(w, px, py, r);
  if (overlap <= 0) return false;
  out->count = 1;
  out->point[0] = {{px, py}, {-w.nx, -w.ny}, overlap, 1.0};
  return true;
}

/// A circle (shape s, centred at its shape position) against a wall: the common case, without
/// the capsule ends' arithmetic.
inline bool planeCircle(const Wall& w, const GrainStore& g, std::size_t s, SingleContact* out) {
  return planeAt(w, g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s], out);
}

/// End e of shape s (a circle's centre, a capsule's core ends, a rounded polygon's core vertices:
/// grain_store.hpp) against a wall.
inline bool planeContact(const Wall& w, const GrainStore& g, std::size_t s, int e, SingleContact* out) {
  const Vec2 p = endPoint(g, s, e);
  return planeAt(w, p.x, p.y, contactRadius_m(g, s), out);
}

}  // namespace gc
