// The wall pass of a step: every end of every shape (a circle's centre, a capsule's two core ends,
// a rounded polygon's core vertices) against every active wall, each end with its own contact slot
// (walls.hpp), a polygon through the area law against the half-plane. Walls are not in the broadphase: a shape is tested against a
// wall analytically, and an inactive wall costs nothing. Frozen grains' shapes are not walked
// (the list of awake shapes: freezing.hpp). Included by world.cpp only.
#pragma once

#include <algorithm>

#include <omp.h>

#include "engine/contact/contact_assembler.hpp"
#include "engine/contact/contact_law.hpp"
#include "engine/contact/narrow_phase.hpp"
#include "engine/contact/polygon_contact.hpp"
#include "engine/grain_store.hpp"
#include "engine/shape_geometry.hpp"
#include "engine/index_list.hpp"
#include "engine/walls.hpp"

namespace gc::pass {

// An end of shape s (a disk of radius_m) at wall slot `slot`: when `hit`, the contact cp's forces on
// the grain and the slot marked touching; otherwise marked apart (contact_memory.hpp). Always
// inlined: g++ compiled it out of line, and its call for every shape end and wall was 11% of a
// settled N3 column's instructions (callgrind).
template <class Law, bool kRotation>
[[gnu::always_inline]] inline void endWallContact(const ContactAssembler<Law, kRotation>& assemble,
                                                  const typename Law::Params& wp, GrainStore& g, std::size_t s,
                                                  std::size_t slot, bool hit, const SingleContact& cp, double radius_m,
                                                  const ContactMemory& memory) {
  constexpr int H = Law::kHistory;
  if (!hit) {
    markApart<H>(memory, slot);
    return;
  }
  const int body = g.shape_body[s];
  const ContactForce f = assemble.template apply<true>(wp, body, -1, radius_m, 0.0, cp,
                                                       H ? memory.history + slot * H : nullptr,
                                                       AddToBodies<kRotation, true>{g, body, -1});
  markTouching(memory, slot, cp.point[0].overlap_m, f.fn_N, f.ft_N);
}

// A polygon against a wall: the area law against the half-plane behind it, one slot per polygon.
// A polygon whose bounding circle does not reach the wall cannot touch it. Out of line, so that
// the wall loop of other shapes stays small.
template <class Law, bool kRotation>
[[gnu::noinline]] void polygonWallContact(GrainStore& g, const NormalHooke::Params& area, const typename Law::Params& wp,
                                          double dt_s, std::size_t s, const Wall& wall, const ContactMemory& memory) {
  constexpr int H = Law::kHistory;
  const std::size_t slot = g.wallSlot(s, 0);
  PolygonContactResult r;
  if (planeOverlap(wall, g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s]) > 0) {
    const int body = g.shape_body[s];
    r = polygonContact<typename Law::Tangential, typename Law::Rolling, kRotation>(
        g, area, wp.friction, wp.rolling_friction, dt_s, s, s, &wall, H ? memory.history + slot * H : nullptr,
        AddToBodies<kRotation, true>{g, body, -1});
  }
  if (r.depth_m <= 0) {
    markApart<H>(memory, slot);
    return;
  }
  markTouching(memory, slot, r.depth_m, r.fn_N, r.ft_N);
}

// A core of segments (a rounded polygon) against a wall: each end (a rounded polygon's core
// vertex) a disk of the contact radius, in slots wallSlot(s, e); none reaches the wall when the
// bounding circle does not. Out of line, as the polygons', so that the loop of circles and
// capsules stays as small as it was.
template <class Law, bool kRotation>
[[gnu::noinline]] void endsWallContact(const ContactAssembler<Law, kRotation>& assemble, const typename Law::Params& wp,
                                       GrainStore& g, std::size_t s, const Wall& wall, const ContactMemory& memory) {
  const bool near = planeOverlap(wall, g.shape_x_m[s], g.shape_y_m[s], g.shape_radius_m[s]) > 0;
  const int ends = endCount(g, s);
  const double radius_m = contactRadius_m(g, s);
  for (int v = 0; v < ends; ++v) {
    SingleContact cp;
    const bool hit = near && planeContact(wall, g, s, v, &cp);
    endWallContact<Law, kRotation>(assemble, wp, g, s, g.wallSlot(s, v), hit, cp, radius_m, memory);
  }
}

template <class Law, bool kRotation>
void wallPass(const ContactAssembler<Law, kRotation>& assemble, const typename Law::Params& wp,
              const NormalHooke::Params& area_wall, double dt_s, GrainStore& g, WallSet& walls, IndexList shapes,
              const double* motion_m) {
  for (std::size_t w = 0; w < walls.walls.size(); ++w) {
    const Wall& wall = walls.walls[w];
    if (!wall.active) continue;
    const ContactMemory memory = walls.memory(w);
    double* apart_out = walls.apart_m[w].data();
    // One end per shape, slot wallSlot(s, 0) (= s with circles alone); a capsule's two ends in
    // slots wallSlot(s, 0) and (s, 1).
    auto touch = [&](std::size_t s, std::size_t slot, bool hit, const SingleContact& cp, double radius_m)
                     __attribute__((always_inline)) {
      endWallContact<Law, kRotation>(assemble, wp, g, s, slot, hit, cp, radius_m, memory);
    };
    if (!g.has_capsules && !g.has_polygons && !g.has_segment_cores) {
      for (std::size_t j = 0; j < shapes.size(); ++j) {
        const std::size_t s = shapes[j];
        SingleContact cp;
        touch(s, s, planeCircle(wall, g, s, &cp), cp, g.shape_radius_m[s]);
      }
      continue;
    }
    // Read once: the loop writes forces through g, so the compiler would load them for every shape.
    const bool has_polygons = g.has_polygons, has_segment_cores = g.has_segment_cores;
    const std::size_t ends = g.wall_ends;  // wallSlot(s, e) = ends s + e
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      const std::size_t s = shapes[j];
      // The general families first, asked only in scenes that hold them; then the capsules, told by
      // their core (shape_half_length_m > 0, what GrainStore::isCapsule answers, on an array this
      // loop reads anyway: a family test per shape here cost a capsule column's wall pass 12%).
      if (has_polygons || has_segment_cores) {
        if (g.isPolygon(s)) {
          polygonWallContact<Law, kRotation>(g, area_wall, wp, dt_s, s, wall, memory);
          continue;
        }
        if (contactKind(g, s) == ContactKind::Segments) {
          endsWallContact<Law, kRotation>(assemble, wp, g, s, wall, memory);
          continue;
        }
      }
      if (g.shape_half_length_m[s] > 0) {
        // A capsule whose grain has moved less than its ends' gap to the wall when last found
        // apart is still apart (motion_bound.hpp): both slots hold overlap 0 and no history.
        const double moved_m = motion_m[g.shape_body[s]];
        if (moved_m < apart_out[s]) continue;
        // Both core ends (slots wallSlot(s, 0) and (s, 1): capsule_family.hpp's end), written
        // out: the loop over endCount(s) ends cost a settled capsule column 13% of its step
        // (callgrind, shape_cost_bench's column).
        const double x = g.shape_x_m[s], y = g.shape_y_m[s], hx = g.shape_hx_m[s], hy = g.shape_hy_m[s];
        const double r = g.shape_radius_m[s];
        const double o0 = planeOverlap(wall, x - hx, y - hy, r), o1 = planeOverlap(wall, x + hx, y + hy, r);
        SingleContact cp;
        touch(s, ends * s, planeAt(wall, x - hx, y - hy, r, &cp), cp, r);
        touch(s, ends * s + 1, planeAt(wall, x + hx, y + hy, r, &cp), cp, r);
        // The gap of the nearer end (-overlap), with the pairs' margin for rounding.
        apart_out[s] = o0 <= 0 && o1 <= 0 ? -std::max(o0, o1) - moved_m - 1e-9 * r : 0.0;
      } else {
        SingleContact cp;
        touch(s, ends * s, planeCircle(wall, g, s, &cp), cp, g.shape_radius_m[s]);
      }
    }
  }
}

// The wall pass on several threads, each over a contiguous share of `shapes` cut between grains:
// a grain's wall forces are then added on one thread in the serial pass's order (walls in turn,
// its shapes in turn), and each shape's wall slots are written by one thread only.
template <class Law, bool kRotation>
[[gnu::noinline]] void parallelWallPass(const ContactAssembler<Law, kRotation>& assemble, const typename Law::Params& wp,
                                        const NormalHooke::Params& area_wall, double dt_s, GrainStore& g,
                                        WallSet& walls, IndexList shapes, const double* motion_m, int threads) {
#pragma omp parallel num_threads(threads)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num()), nt = static_cast<std::size_t>(omp_get_num_threads());
    // Where thread i's share begins: at its even share of the entries, moved on to a grain's first shape.
    auto shareBegin = [&](std::size_t i) {
      i = shapes.size() * i / nt;
      while (i > 0 && i < shapes.size() && g.shape_body[shapes[i]] == g.shape_body[shapes[i - 1]]) ++i;
      return i;
    };
    wallPass<Law, kRotation>(assemble, wp, area_wall, dt_s, g, walls, shapes.slice(shareBegin(t), shareBegin(t + 1)),
                             motion_m);
  }
}

}  // namespace gc::pass
