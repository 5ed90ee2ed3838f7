// The energy stored in the normal springs of the touching contacts of a world: each contact's
// normal slot's energy, weighted as its force is (contact_assembler.hpp), for grain pairs and for
// the shape ends touching a wall. Included by world.cpp only, where the contact law is bound.
#pragma once

#include "engine/contact/contact_assembler.hpp"
#include "engine/contact/contact_law.hpp"
#include "engine/contact/narrow_phase.hpp"
#include "engine/contact/polygon_contact.hpp"
#include "engine/contact/segment_core_contact.hpp"
#include "engine/grain_store.hpp"
#include "engine/pair_list.hpp"
#include "engine/walls.hpp"

namespace gc::pass {

template <class Law>
double elasticEnergy(const GrainStore& g, const PairList& pairs, const WallSet& walls, const typename Law::Params& gp,
                     const typename Law::Params& wp, const NormalHooke::Params& area_grain,
                     const NormalHooke::Params& area_wall) {
  using Assembler = ContactAssembler<Law, false>;
  double e = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (pairs.overlap_m[k] <= 0) continue;
    const int sa = pairs.shape_a[k], sb = pairs.shape_b[k];
    const int a = g.shape_body[sa], b = g.shape_body[sb];
    const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
    if (pairs.kind[k] == PairKind::CircleCircle) {
      SingleContact cp;
      if (circleCircle(g, sa, sb, &cp)) e += Assembler::template energy<false>(gp, g, a, b, ra, rb, cp);
    } else if (pairs.kind[k] == PairKind::WithCapsule) {
      double separation_m = 0;  // not needed here
      e += Assembler::template energy<false>(gp, g, a, b, ra, rb, capsulePair(g, sa, sb, &separation_m));
    } else if (pairs.kind[k] == PairKind::WithPolygon) {
      e += polygonEnergy_J(g, area_grain, sa, sb, nullptr);
    } else {
      e += Assembler::template energy<false>(gp, g, a, b, contactRadius_m(g, sa), contactRadius_m(g, sb),
                                             segmentCoreContact(g, sa, sb));
    }
  }
  for (const Wall& w : walls.walls) {
    if (!w.active) continue;
    for (std::size_t s = 0; s < g.shapeCount(); ++s) {
      if (g.isPolygon(s)) {
        if (planeOverlap(w, g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s]) > 0)
          e += polygonEnergy_J(g, area_wall, s, s, &w);
        continue;
      }
      for (int end = 0; end < endCount(g, s); ++end) {
        SingleContact cp;
        if (planeContact(w, g, s, end, &cp))
          e += Assembler::template energy<true>(wp, g, g.shape_body[s], -1, contactRadius_m(g, s), 0.0, cp);
      }
    }
  }
  return e;
}

}  // namespace gc::pass
