// What a contact remembers from one step to the next, for a pair of the pair list (pair_list.hpp)
// or a shape end's slot at a wall (walls.hpp): its history (H doubles per contact, as many as the
// contact law's slots declare) and its last evaluation (overlap, fn, ft; overlap 0: apart).
//
// The two functions below are the only writers of a contact's memory during a step, for pairs
// and walls alike: marking a contact apart forgets its history, once, so no pass can let a
// tangential spring (or a rolling one) stretched in one contact carry over into the next contact
// of the same two shapes (LAMMPS clears a pair's history in one place when it stops touching).
// A contact skipped as known to be apart (motion_bound.hpp) was marked apart when it was last
// computed, so it holds no history either.
#pragma once

#include <cstddef>

namespace gc {

struct ContactMemory {
  double* history;  // H per contact
  double* overlap_m;
  double* fn_N;
  double* ft_N;
};

/// Contact k found apart: overlap and forces 0 and its history forgotten (once: a contact that was
/// already apart is not written).
template <int H>
[[gnu::always_inline]] inline void markApart(const ContactMemory& m, std::size_t k) {
  if (m.overlap_m[k] == 0) return;
  m.overlap_m[k] = 0;
  m.fn_N[k] = 0;
  m.ft_N[k] = 0;
  for (int h = 0; h < H; ++h) m.history[k * H + h] = 0;
}

/// Contact k found touching (overlap > 0) with these forces; its history the law advanced.
[[gnu::always_inline]] inline void markTouching(const ContactMemory& m, std::size_t k, double overlap_m, double fn_N,
                                                double ft_N) {
  m.overlap_m[k] = overlap_m;
  m.fn_N[k] = fn_N;
  m.ft_N[k] = ft_N;
}

}  // namespace gc
