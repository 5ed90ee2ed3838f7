// The persistent list of candidate contact pairs, with the per-contact history that Box2D 2.4.1
// has no room for (b2Contact carries no user data), as flat arrays walked in order.
//
// A pair exists while the fat AABBs of its two shapes overlap; it touches while the shapes
// overlap. Its kind (narrow_phase.hpp) is fixed when it is added. Its history holds
// history_size doubles, as many as the contact law's slots declare (contact_law.hpp), and is
// forgotten when the pair stops touching (contact_memory.hpp: the only way to mark it apart).
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "engine/contact/narrow_phase.hpp"
#include "engine/contact_memory.hpp"
#include "engine/state_stream.hpp"

namespace gc {

struct PairList {
  std::vector<int> shape_a, shape_b;  // shape_a < shape_b
  std::vector<PairKind> kind;
  std::vector<double> history;        // history_size per pair
  // Last force evaluation, for output and measurements (overlap 0: not touching).
  std::vector<double> overlap_m, fn_N, ft_N;
  // For the pairs whose narrow phase is costly (with a capsule): the separation found when the
  // pair was last computed apart, less both grains' motion bounds then (motion_bound.hpp). While
  // the grains' bounds sum to less, the pair is still apart and is skipped. 0: compute it.
  std::vector<double> apart_m;

  std::size_t size() const { return shape_a.size(); }
  /// Changes whenever a pair is added or removed or the list replaced: lists of pair indices
  /// built from it (the freezer's) are stale when it differs from the value they were built at.
  std::uint64_t generation() const { return generation_; }
  int historySize() const { return history_size_; }
  /// Sets the doubles of history per pair; only before the first pair is added.
  void setHistorySize(int n);
  double* historyOf(std::size_t k) { return history_size_ ? &history[k * history_size_] : nullptr; }
  /// The pairs' memory as the pair pass writes it (contact_memory.hpp).
  ContactMemory memory() { return {history.data(), overlap_m.data(), fn_N.data(), ft_N.data()}; }

  /// Adds the pair (a, b) unless it is already listed. Returns true when added.
  bool add(int a, int b, PairKind kind);
  /// Removes pair k by moving the last pair into its place.
  void removeAt(std::size_t k);
  void clear();
  /// Whether (a, b) is listed.
  bool contains(int a, int b) const { return index_.count(a < b ? key(a, b) : key(b, a)) > 0; }

  /// Checkpoints (world_state.cpp): every pair in its order, with its history and last evaluation.
  void save(StateWriter& w) const;
  /// Replaces the list by a saved one of the same history size.
  void restore(StateReader& r);
  /// Every pair computed at the next step (the motion bounds were reset).
  void forgetSeparations() { std::fill(apart_m.begin(), apart_m.end(), 0.0); }

 private:
  static std::uint64_t key(int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }
  int history_size_ = 0;
  std::uint64_t generation_ = 0;
  std::unordered_map<std::uint64_t, std::uint32_t> index_;
};

}  // namespace gc
