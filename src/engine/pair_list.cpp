#include "engine/pair_list.hpp"

#include <stdexcept>
#include <utility>

namespace gc {

void PairList::setHistorySize(int n) {
  if (n == history_size_) return;
  if (size() > 0) throw std::logic_error("PairList::setHistorySize after pairs were added");
  history_size_ = n;
}

bool PairList::add(int a, int b, PairKind k) {
  if (a > b) std::swap(a, b);
  const auto [it, inserted] = index_.emplace(key(a, b), static_cast<std::uint32_t>(size()));
  if (!inserted) return false;
  ++generation_;
  shape_a.push_back(a);
  shape_b.push_back(b);
  kind.push_back(k);
  history.resize(history.size() + history_size_, 0.0);
  overlap_m.push_back(0);
  fn_N.push_back(0);
  ft_N.push_back(0);
  apart_m.push_back(0);
  return true;
}

void PairList::removeAt(std::size_t k) {
  index_.erase(key(shape_a[k], shape_b[k]));
  ++generation_;
  const std::size_t last = size() - 1;
  if (k != last) {
    shape_a[k] = shape_a[last];
    shape_b[k] = shape_b[last];
    kind[k] = kind[last];
    for (int h = 0; h < history_size_; ++h) history[k * history_size_ + h] = history[last * history_size_ + h];
    overlap_m[k] = overlap_m[last];
    fn_N[k] = fn_N[last];
    ft_N[k] = ft_N[last];
    apart_m[k] = apart_m[last];
    index_[key(shape_a[k], shape_b[k])] = static_cast<std::uint32_t>(k);
  }
  shape_a.pop_back();
  shape_b.pop_back();
  kind.pop_back();
  history.resize(history.size() - history_size_);
  overlap_m.pop_back();
  fn_N.pop_back();
  ft_N.pop_back();
  apart_m.pop_back();
}

void PairList::save(StateWriter& w) const {
  w.tag("pairs");
  w.put<int>(history_size_);
  w.putVector(shape_a);
  w.putVector(shape_b);
  w.putVector(kind);
  w.putVector(history);
  w.putVector(overlap_m);
  w.putVector(fn_N);
  w.putVector(ft_N);
  w.putVector(apart_m);
}

void PairList::restore(StateReader& r) {
  r.expectTag("pairs");
  if (r.get<int>() != history_size_) r.fail("the contact law's history size " + std::to_string(history_size_));
  clear();
  shape_a = r.getVector<int>();
  const std::size_t n = shape_a.size();
  shape_b = r.getVector<int>(n, "the second shapes");
  kind = r.getVector<PairKind>(n, "the pair kinds");
  history = r.getVector<double>(n * static_cast<std::size_t>(history_size_), "the pair histories");
  overlap_m = r.getVector<double>(n, "the overlaps");
  fn_N = r.getVector<double>(n, "the normal forces");
  ft_N = r.getVector<double>(n, "the tangential forces");
  apart_m = r.getVector<double>(n, "the separations");
  for (std::size_t k = 0; k < n; ++k)
    if (shape_a[k] >= shape_b[k] || !index_.emplace(key(shape_a[k], shape_b[k]), static_cast<std::uint32_t>(k)).second)
      r.fail("pairs listed once each, lower shape first");
}

void PairList::clear() {
  ++generation_;
  shape_a.clear();
  shape_b.clear();
  kind.clear();
  history.clear();
  overlap_m.clear();
  fn_N.clear();
  ft_N.clear();
  apart_m.clear();
  index_.clear();
}

}  // namespace gc
