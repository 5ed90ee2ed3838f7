// Where a touching contact acts and along which normal, found again from the positions after a
// step, for output (ParaView's contact points, the tangential force as a vector): the same
// narrow phase the force pass ran, reduced as the assembler reduces it (contact_assembler.hpp):
// one point on the normal from a's core, in the middle of the overlap; several points averaged by
// their weights with the normal their weighted mean; a polygon contact at its load point along
// its chord's normal (polygon_contact.hpp). Not on the step's path: a frame is asked a few hundred
// times a run, not once a step.
#pragma once


#include "engine/contact/narrow_phase.hpp"
#include "engine/contact/polygon_contact.hpp"
#include "engine/contact/segment_core_contact.hpp"
#include "engine/grain_store.hpp"
#include "engine/walls.hpp"

namespace gc {

/// A contact's point and unit normal (from a to b, or from the grain into the wall); the
/// tangential direction the force's ft_N is signed along is (-normal.y, normal.x).
struct ContactFrame {
  Vec2 point;
  Vec2 normal;
};

/// The point and normal of a set of touching points of shapes of contact radius ra (a's), reduced
/// as the force pass reduces them (contact_assembler.hpp): a single point where it acts along its
/// own normal, several points at their weighted mean along their mean normal.
template <int kMax>
bool reduceContactPoints(const ContactPointSet<kMax>& cp, double ra, ContactFrame* out) {
  if (cp.count == 0) return false;
  if (cp.count == 1) {
    *out = {contactPointOf(cp.point[0], ra), cp.point[0].normal};
    return true;
  }
  double cx = 0, cy = 0, mx = 0, my = 0;
  for (int i = 0; i < cp.count; ++i) {
    const ContactPoint& q = cp.point[i];
    const Vec2 at = contactPointOf(q, ra);
    cx += q.weight * at.x;
    cy += q.weight * at.y;
    mx += q.weight * q.normal.x;
    my += q.weight * q.normal.y;
  }
  *out = {{cx, cy}, meanNormal(mx, my, cp.point[0])};
  return true;
}

/// A polygon contact's frame: its load point along its chord's normal (polygon_contact.hpp).
inline bool polygonContactFrame(const PolygonGeometry& q, ContactFrame* out) {
  if (!q.overlap.touching()) return false;
  *out = {q.overlap.load_point, q.overlap.normal};
  return true;
}

/// The frame of pair (sa, sb) of kind `kind`; false when they no longer touch. `area` is the area
/// law's stiffness slot, which the polygon geometry asks for (the frame does not depend on it).
inline bool pairContactFrame(const GrainStore& g, PairKind kind, int sa, int sb, const NormalHooke::Params& area,
                             ContactFrame* out) {
  switch (kind) {
    case PairKind::CircleCircle: {
      SingleContact cp;
      return circleCircle(g, sa, sb, &cp) && reduceContactPoints(cp, g.shape_radius_m[sa], out);
    }
    case PairKind::WithCapsule: {
      double separation_m = 0;
      return reduceContactPoints(capsulePair(g, sa, sb, &separation_m), g.shape_radius_m[sa], out);
    }
    case PairKind::WithPolygon:
      return polygonContactFrame(polygonGeometry(g, area, sa, sb, nullptr), out);
    case PairKind::WithSegments:
      return reduceContactPoints(segmentCoreContact(g, sa, sb), contactRadius_m(g, sa), out);
  }
  return false;
}

/// The frame of end e of shape s against wall w (a polygon: its one slot, e = 0).
inline bool wallContactFrame(const GrainStore& g, const Wall& w, std::size_t s, int e, const NormalHooke::Params& area,
                             ContactFrame* out) {
  if (g.isPolygon(s)) return polygonContactFrame(polygonGeometry(g, area, s, s, &w), out);
  SingleContact cp;
  return planeContact(w, g, s, e, &cp) && reduceContactPoints(cp, contactRadius_m(g, s), out);
}

}  // namespace gc
