// The persistent list of candidate contact pairs, with the per-contact history that Box2D 2.4.1
// has no room for (b2Contact carries no user data): the tangential spring and the rolling spring.
//
// A pair exists while the fat AABBs of its two shapes overlap; it touches while the circles
// overlap. History is reset when a pair stops touching.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace gc {

struct PairList {
  std::vector<int> shape_a, shape_b;  // shape_a < shape_b
  // History, allocated only when the contact law needs it (see World).
  std::vector<double> tangential_spring_m;  // accumulated tangential displacement of a relative to b
  std::vector<double> rolling_torque_N_m;   // elastic-plastic rolling spring
  // Last force evaluation, for output and measurements.
  std::vector<double> overlap_m, fn_N, ft_N;

  bool keep_tangential = false;
  bool keep_rolling = false;

  std::size_t size() const { return shape_a.size(); }

  /// Adds the pair (a, b) unless it is already listed. Returns true when added.
  bool add(int a, int b);
  /// Removes pair k by moving the last pair into its place.
  void removeAt(std::size_t k);
  void clear();

 private:
  static std::uint64_t key(int a, int b) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  }
  std::unordered_map<std::uint64_t, std::uint32_t> index_;
};

}  // namespace gc
