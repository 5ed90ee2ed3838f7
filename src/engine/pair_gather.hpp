// The pair forces of a step computed on several threads, added to the bodies (the gather): each
// body has the list of the walked pairs it belongs to, in walk order (a CSR index: first[b] ...
// first[b + 1] - 1 into `slot`), so that each thread sums only its own bodies' pairs, in the
// order the serial loop adds them. The sums are then bit for bit those of one thread, and the
// work of the gather shrinks with the threads (each thread walked the whole pair list before).
// The index is rebuilt only when the walked pairs change (the pair list, or the frozen set), which
// the broadphase's skin makes rare.
#pragma once

#include <cstdint>
#include <vector>

#include <omp.h>

#include "engine/contact/body_forces.hpp"
#include "engine/grain_store.hpp"
#include "engine/index_list.hpp"
#include "engine/pair_list.hpp"

namespace gc {

class PairGather {
 public:
  /// Makes the index follow the walked pairs `walk` of `p`; `walk_generation` changes whenever
  /// `walk` may have changed while p's generation did not (the freezer's lists).
  void update(const GrainStore& g, const PairList& p, IndexList walk, std::uint64_t walk_generation) {
    if (built_ && p.generation() == pair_generation_ && walk_generation == walk_generation_ &&
        walk.size() == walked_ && g.bodyCount() + 1 == first_.size())
      return;
    const std::size_t bodies = g.bodyCount();
    first_.assign(bodies + 1, 0);
    for (std::size_t j = 0; j < walk.size(); ++j) {
      const std::size_t k = walk[j];
      ++first_[g.shape_body[p.shape_a[k]] + 1];
      ++first_[g.shape_body[p.shape_b[k]] + 1];
    }
    for (std::size_t b = 0; b < bodies; ++b) first_[b + 1] += first_[b];
    slot_.resize(first_[bodies]);
    std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
    // In walk order, so that each body's list is in the order the serial loop adds its forces:
    // +(k + 1) where the body is the pair's a, -(k + 1) where it is b.
    for (std::size_t j = 0; j < walk.size(); ++j) {
      const int k = static_cast<int>(walk[j]);
      slot_[next[g.shape_body[p.shape_a[k]]]++] = k + 1;
      slot_[next[g.shape_body[p.shape_b[k]]]++] = -(k + 1);
    }
    pair_generation_ = p.generation();
    walk_generation_ = walk_generation;
    walked_ = walk.size();
    built_ = true;
    ++rebuilds_;
  }

  /// Adds each pushing pair's kept forces to its two bodies, the bodies shared out over `threads`.
  template <bool kRotation>
  void gather(GrainStore& g, const BodyForces* forces, const char* pushes, int threads) const {
    const long long bodies = static_cast<long long>(g.bodyCount());
    const std::uint32_t* first = first_.data();
    const int* slot = slot_.data();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (long long b = 0; b < bodies; ++b) {
      double fx = g.fx_N[b], fy = g.fy_N[b], t = kRotation ? g.torque_N_m[b] : 0.0;
      for (std::uint32_t i = first[b]; i < first[b + 1]; ++i) {
        const int s = slot[i];
        const std::size_t k = static_cast<std::size_t>(s > 0 ? s - 1 : -s - 1);
        if (!pushes[k]) continue;
        const BodyForces& f = forces[k];
        if (s > 0) {
          fx += f.fx_N;
          fy += f.fy_N;
          if constexpr (kRotation) t += f.torque_a_N_m;
        } else {
          fx -= f.fx_N;
          fy -= f.fy_N;
          if constexpr (kRotation) t -= f.torque_b_N_m;
        }
      }
      g.fx_N[b] = fx;
      g.fy_N[b] = fy;
      if constexpr (kRotation) g.torque_N_m[b] = t;
    }
  }

  /// How often the index was built (benchmarks report it).
  long long rebuilds() const { return rebuilds_; }

 private:
  std::vector<std::uint32_t> first_;
  std::vector<int> slot_;
  std::uint64_t pair_generation_ = 0, walk_generation_ = 0;
  std::size_t walked_ = 0;
  bool built_ = false;
  long long rebuilds_ = 0;
};

}  // namespace gc
