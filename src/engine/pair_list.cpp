#include "engine/pair_list.hpp"

#include <utility>

namespace gc {

bool PairList::add(int a, int b) {
  if (a > b) std::swap(a, b);
  const auto [it, inserted] = index_.emplace(key(a, b), static_cast<std::uint32_t>(size()));
  if (!inserted) return false;
  shape_a.push_back(a);
  shape_b.push_back(b);
  if (keep_tangential) tangential_spring_m.push_back(0);
  if (keep_rolling) rolling_torque_N_m.push_back(0);
  overlap_m.push_back(0);
  fn_N.push_back(0);
  ft_N.push_back(0);
  return true;
}

void PairList::removeAt(std::size_t k) {
  index_.erase(key(shape_a[k], shape_b[k]));
  const std::size_t last = size() - 1;
  if (k != last) {
    shape_a[k] = shape_a[last];
    shape_b[k] = shape_b[last];
    if (keep_tangential) tangential_spring_m[k] = tangential_spring_m[last];
    if (keep_rolling) rolling_torque_N_m[k] = rolling_torque_N_m[last];
    overlap_m[k] = overlap_m[last];
    fn_N[k] = fn_N[last];
    ft_N[k] = ft_N[last];
    index_[key(shape_a[k], shape_b[k])] = static_cast<std::uint32_t>(k);
  }
  shape_a.pop_back();
  shape_b.pop_back();
  if (keep_tangential) tangential_spring_m.pop_back();
  if (keep_rolling) rolling_torque_N_m.pop_back();
  overlap_m.pop_back();
  fn_N.pop_back();
  ft_N.pop_back();
}

void PairList::clear() {
  shape_a.clear();
  shape_b.clear();
  tangential_spring_m.clear();
  rolling_torque_N_m.clear();
  overlap_m.clear();
  fn_N.clear();
  ft_N.clear();
  index_.clear();
}

}  // namespace gc
