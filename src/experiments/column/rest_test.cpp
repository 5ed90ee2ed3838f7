#include "experiments/column/rest_test.hpp"

#include <cmath>

namespace gc {

bool DepositRestTest::update(DepositState now) {
  // (A sample a rounding error after the start of the window counts as at its start.)
  const double start = now.t_s - rule_.window_s * (1 - 1e-9);
  window_.push_back(std::move(now));
  // Keep one sample at or before the start of the window: the state the present is compared with.
  while (window_.size() >= 2 && window_[1].t_s <= start) window_.pop_front();
  const DepositState& first = window_.front();
  const DepositState& last = window_.back();
  if (first.t_s > start) return false;  // not a whole window of samples yet
  for (const DepositState& s : window_)
    if (s.moving_fraction > rule_.moving_fraction) return false;
  return std::fabs(last.top_m - first.top_m) <= rule_.top_tolerance_m &&
         std::fabs(last.front_m - first.front_m) <= rule_.front_tolerance_m &&
         largestDifference_m(last.profile, first.profile) <= rule_.profile_tolerance_m;
}

void DepositRestTest::save(StateWriter& w) const {
  w.tag("rest test");
  w.put<std::uint64_t>(window_.size());
  for (const DepositState& d : window_) {
    w.put(d.t_s);
    w.put(d.top_m);
    w.put(d.front_m);
    w.put(d.moving_fraction);
    w.put(d.profile.bin_m);
    w.put(d.profile.first_bin);
    w.putVector(d.profile.top_m);
  }
}

void DepositRestTest::restore(StateReader& r) {
  r.expectTag("rest test");
  window_.clear();
  const std::uint64_t n = r.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) {
    DepositState d;
    d.t_s = r.get<double>();
    d.top_m = r.get<double>();
    d.front_m = r.get<double>();
    d.moving_fraction = r.get<double>();
    d.profile.bin_m = r.get<double>();
    d.profile.first_bin = r.get<int>();
    d.profile.top_m = r.getVector<double>();
    window_.push_back(std::move(d));
  }
}

}  // namespace gc
