// The grain-pair pass of a step: each candidate pair through the narrow phase of its kind (two
// circles inline; a capsule or a polygon out of line, so that the common path stays small), its
// force handed to an output policy (body_forces.hpp: added to the bodies at once, or kept in the
// pair's slot when pairs run on several threads). Pairs of two frozen grains are not walked (the
// freezer's active pairs): their contact keeps its last force and history. Included by world.cpp only, where the contact law is bound.
#pragma once

#include <algorithm>

#include <omp.h>

#include "engine/contact/contact_assembler.hpp"
#include "engine/contact/contact_law.hpp"
#include "engine/contact/narrow_phase.hpp"
#include "engine/contact/polygon_contact.hpp"
#include "engine/contact/segment_core_contact.hpp"
#include "engine/grain_store.hpp"
#include "engine/index_list.hpp"
#include "engine/pair_list.hpp"

namespace gc::pass {

// A pair with a capsule, kept out of the circle-circle loop so that the common path stays small.
template <class Law, bool kRotation, class Out>
[[gnu::noinline]] ContactForce capsulePairForce(const ContactAssembler<Law, kRotation>& assemble,
                                                const typename Law::Params& gp, const GrainStore& g, int sa, int sb,
                                                bool touched, double* history, double* overlap,
                                                double* separation_m, const Out& out) {
  const int a = g.shape_body[sa], b = g.shape_body[sb];
  const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
  const ContactPoints cp = capsulePair(g, sa, sb, separation_m, touched);
  *overlap = 0;
  if (cp.count == 1) {
    SingleContact one;  // crossing capsules, a capsule and a circle: one point, the simple path
    one.add(cp.point[0]);
    *overlap = cp.point[0].overlap_m;
    return assemble.template apply<false>(gp, a, b, ra, rb, one, history, out);
  }
  if (cp.count == 0) return {};
  for (int i = 0; i < cp.count; ++i) *overlap = std::max(*overlap, cp.point[i].overlap_m);
  return assemble.template apply<false>(gp, a, b, ra, rb, cp, history, out);
}

// A pair with a polygon: the area law, kept out of line as the capsule pairs.
template <class Law, bool kRotation, class Out>
[[gnu::noinline]] ContactForce polygonPairForce(const ContactAssembler<Law, kRotation>& assemble,
                                                const typename Law::Params& gp, const NormalHooke::Params& area,
                                                const GrainStore& g, int sa, int sb, double* history, double* overlap,
                                                const Out& out) {
  const PolygonContactResult r = polygonContact<typename Law::Tangential, typename Law::Rolling, kRotation>(
      g, area, gp.friction, gp.rolling_friction, assemble.dt_s(), sa, sb, nullptr, history, out);
  *overlap = r.depth_m;
  return {r.fn_N, r.ft_N};
}

// A pair with a core of segments (a rounded polygon): the nearest core segments as capsules, out of
// line as the others.
template <class Law, bool kRotation, class Out>
[[gnu::noinline]] ContactForce segmentPairForce(const ContactAssembler<Law, kRotation>& assemble,
                                                const typename Law::Params& gp, const GrainStore& g, int sa, int sb,
                                                double* history, double* overlap, const Out& out) {
  *overlap = 0;
  // Bounding circles apart (a capsule's, narrow_phase.hpp): not touching, without the segments.
  double separation_m = 0;  // not kept: these pairs have no motion bound
  if (capsuleBoundsApart(g, sa, sb, &separation_m)) return {};
  const ContactPoints cp = segmentCoreContact(g, sa, sb);
  if (cp.count == 0) return {};
  for (int i = 0; i < cp.count; ++i) *overlap = std::max(*overlap, cp.point[i].overlap_m);
  return assemble.template apply<false>(gp, g.shape_body[sa], g.shape_body[sb], contactRadius_m(g, sa),
                                        contactRadius_m(g, sb), cp, history, out);
}

// Grain pair k through the narrow phase of its kind: its forces go to `out` (body_forces.hpp) and
// it returns whether it pushes; it is marked touching or apart (contact_memory.hpp, which forgets
// the history of a pair that parts). It touches only pair k's own slots (history, overlap, fn, ft), so
// pairs can be computed on several threads at once. A free function, not a lambda of the kernel:
// a lambda shared with an OpenMP loop makes the serial loop keep its captures in memory (4% more
// instructions per circle step, measured with callgrind).
template <class Law, bool kRotation, class Out>
[[gnu::always_inline]] inline bool pairContact(const ContactAssembler<Law, kRotation>& assemble,
                                               const typename Law::Params& gp, const NormalHooke::Params& area,
                                               const GrainStore& g, PairList& p, const double* motion_m,
                                               std::size_t k, int a, int b, const Out& out) {
  constexpr int H = Law::kHistory;
  const int sa = p.shape_a[k], sb = p.shape_b[k];
  double* history = H ? &p.history[k * H] : nullptr;
  const double ra = g.shape_radius_m[sa], rb = g.shape_radius_m[sb];
  ContactForce f;
  double overlap = 0;
  if (p.kind[k] == PairKind::CircleCircle) {
    SingleContact cp;
    if (circleCircle(g, sa, sb, &cp)) {
      f = assemble.template apply<false>(gp, a, b, ra, rb, cp, history, out);
      overlap = cp.point[0].overlap_m;
    }
  } else if (p.kind[k] == PairKind::WithCapsule) {
    // A pair last found apart whose grains have since moved less than the gap it had is still
    // apart (motion_bound.hpp): its overlap is 0 and its history already forgotten.
    const double moved_m = motion_m[a] + motion_m[b];
    if (moved_m < p.apart_m[k]) return false;
    double separation_m = 0;  // stays 0 (compute it next step) when they touch
    // A pair that touched at the last step mostly still does: straight to its closest points,
    // without the tests that reject pairs apart (half the capsule pairs of a settled column touch).
    const bool touched = p.overlap_m[k] > 0;
    if (touched || !capsuleBoundsApart(g, sa, sb, &separation_m))
      f = capsulePairForce<Law, kRotation>(assemble, gp, g, sa, sb, touched, history, &overlap, &separation_m, out);
    // A small margin for the rounding of the shape positions (ulps of the coordinates).
    p.apart_m[k] = separation_m - moved_m - 1e-9 * (ra + rb);
  } else if (p.kind[k] == PairKind::WithPolygon) {
    f = polygonPairForce<Law, kRotation>(assemble, gp, area, g, sa, sb, history, &overlap, out);
  } else {
    f = segmentPairForce<Law, kRotation>(assemble, gp, g, sa, sb, history, &overlap, out);
  }
  const ContactMemory memory = p.memory();
  if (overlap == 0) {  // not touching (the fat AABBs still overlap)
    markApart<H>(memory, k);
    return false;
  }
  markTouching(memory, k, overlap, f.fn_N, f.ft_N);
  return true;
}

// The pairs on several threads, each into its own slot (KeepInSlot); the caller then adds them
// to the bodies in pair order. Out of line, so that the serial loop is compiled apart from it.
template <class Law, bool kRotation>
[[gnu::noinline]] void parallelPairContacts(const ContactAssembler<Law, kRotation>& assemble,
                                            const typename Law::Params& gp, const NormalHooke::Params& area,
                                            const GrainStore& g, PairList& p, const double* motion_m, IndexList walk, int threads, BodyForces* forces,
                                            char* pushes) {
  const long long n_pairs = static_cast<long long>(walk.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long long j = 0; j < n_pairs; ++j) {
    const std::size_t k = walk[static_cast<std::size_t>(j)];
    const int a = g.shape_body[p.shape_a[k]], b = g.shape_body[p.shape_b[k]];
    pushes[k] = pairContact(assemble, gp, area, g, p, motion_m, k, a, b, KeepInSlot{forces[k]});
  }
}

// The kept pair forces added to the bodies on several threads, each thread owning a contiguous
// range of bodies and walking every pair in pair order: a body's sum takes its pairs in the order
// the serial loop does, so the forces are bit for bit those of one thread. Each thread reads the
// whole pair list but adds only to its own bodies; no two threads write one body.
template <bool kRotation>
[[gnu::noinline]] void parallelGather(GrainStore& g, const PairList& p, IndexList walk, int threads,
                                      const BodyForces* forces, const char* pushes) {
  const std::size_t bodies = g.bodyCount();
#pragma omp parallel num_threads(threads)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num()), nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t lo = bodies * t / nt, hi = bodies * (t + 1) / nt;
    for (std::size_t j = 0; j < walk.size(); ++j) {
      const std::size_t k = walk[j];
      if (!pushes[k]) continue;
      const std::size_t a = static_cast<std::size_t>(g.shape_body[p.shape_a[k]]);
      const std::size_t b = static_cast<std::size_t>(g.shape_body[p.shape_b[k]]);
      const BodyForces& f = forces[k];
      if (a >= lo && a < hi) {
        g.fx_N[a] += f.fx_N;
        g.fy_N[a] += f.fy_N;
        if constexpr (kRotation) g.torque_N_m[a] += f.torque_a_N_m;
      }
      if (b >= lo && b < hi) {
        g.fx_N[b] -= f.fx_N;
        g.fy_N[b] -= f.fy_N;
        if constexpr (kRotation) g.torque_N_m[b] -= f.torque_b_N_m;
      }
    }
  }
}

}  // namespace gc::pass
