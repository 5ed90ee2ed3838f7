// The indices a pass of the step walks: every index 0 ... n-1, or an ascending subset of them
// (the grains, shapes or pairs not frozen: freezing.hpp). A pass written over an IndexList walks
// the subset in the same order as the whole range, so skipping frozen grains this way changes no
// sum: the subset is exactly the indices the whole walk would not have skipped.
#pragma once

#include <cstddef>
#include <vector>

namespace gc {

class IndexList {
 public:
  /// Every index 0 ... n-1.
  static IndexList all(std::size_t n) { return IndexList(nullptr, n); }
  /// The indices in `subset` (ascending), or every index 0 ... n-1 when it is null.
  static IndexList of(const std::vector<int>* subset, std::size_t n) {
    return subset ? IndexList(subset->data(), subset->size()) : all(n);
  }

  std::size_t size() const { return count_; }
  std::size_t operator[](std::size_t i) const {
    return subset_ ? static_cast<std::size_t>(subset_[i]) : first_ + i;
  }
  /// Entries begin ... end-1 of this list (a thread's share of a pass).
  IndexList slice(std::size_t begin, std::size_t end) const {
    IndexList s = *this;
    if (subset_) s.subset_ += begin; else s.first_ += begin;
    s.count_ = end - begin;
    return s;
  }

 private:
  IndexList(const int* subset, std::size_t count) : subset_(subset), count_(count) {}
  const int* subset_;
  std::size_t count_;
  std::size_t first_ = 0;  // the first index of a whole range's slice
};

}  // namespace gc
