#include "engine/freezing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gc {

bool Freezer::resting(const GrainStore& g, std::size_t b) const {
  const double v2 = g.vx_m_s[b] * g.vx_m_s[b] + g.vy_m_s[b] * g.vy_m_s[b];
  // The tip of an elongated grain moves k times faster than its circles' rims.
  const double tip = std::fabs(g.omega_rad_s[b]) * g.reach_m[b];
  return v2 < s_.speed_m_s * s_.speed_m_s && tip < s_.speed_m_s;
}

void Freezer::resize(std::size_t bodies) {
  if (frozen_.size() == bodies) return;
  frozen_.resize(bodies, 0);  // grains added since the last step start awake
  still_.resize(bodies, 0);
  disturbed_.resize(bodies, 0);
  set_changed_ = true;
}

void Freezer::refresh(const GrainStore& g, const PairList& p) {
  if (!frozen()) return;
  if (set_changed_) {
    awake_bodies_.clear();
    awake_shapes_.clear();
    for (std::size_t b = 0; b < g.bodyCount(); ++b) {
      if (frozen_[b]) continue;
      awake_bodies_.push_back(static_cast<int>(b));
      for (int s = g.first_shape[b]; s < g.first_shape[b] + g.shape_count[b]; ++s) awake_shapes_.push_back(s);
    }
  }
  if (set_changed_ || p.generation() != pair_generation_) {
    active_pairs_.clear();
    for (std::size_t k = 0; k < p.size(); ++k)
      if (!frozen_[g.shape_body[p.shape_a[k]]] || !frozen_[g.shape_body[p.shape_b[k]]])
        active_pairs_.push_back(static_cast<int>(k));
    pair_generation_ = p.generation();
  }
  set_changed_ = false;
}

const std::vector<int>* Freezer::activePairs(const PairList& p) const {
  if (!frozen()) return nullptr;
  if (set_changed_ || p.generation() != pair_generation_)
    throw std::logic_error("Freezer::activePairs: the pair list or the frozen set changed since refresh()");
  return &active_pairs_;
}

void Freezer::wake(const GrainStore& g, const PairList& p) {
  if (!s_.enabled || frozen_count_ == 0) return;
  const double wake2 = s_.wake_speed_m_s * s_.wake_speed_m_s;
  // Only pairs with an awake grain can wake one: the active pairs, in pair order.
  const std::vector<int>& active = *activePairs(p);
  for (const int k : active) {
    if (p.overlap_m[k] <= 0) continue;
    const int a = g.shape_body[p.shape_a[k]], b = g.shape_body[p.shape_b[k]];
    if (frozen_[a] == frozen_[b]) continue;
    const int awake = frozen_[a] ? b : a, sleeper = frozen_[a] ? a : b;
    const double v2 = g.vx_m_s[awake] * g.vx_m_s[awake] + g.vy_m_s[awake] * g.vy_m_s[awake];
    if (v2 > wake2) {
      frozen_[sleeper] = 0;
      still_[sleeper] = 0;
      --frozen_count_;
      set_changed_ = true;
    }
  }
}

void Freezer::freeze(GrainStore& g, const PairList& p, long long step) {
  if (!s_.enabled) return;
  if (step % kInterval != 0) return;
  // Only awake grains can freeze, and only pairs with an awake grain can disturb one: the lists
  // of the awake set (every frozen grain is skipped by the tests below in any case).
  const std::vector<int>& awake = *awakeBodies();
  for (const int b : awake) {
    still_[b] = resting(g, b) ? still_[b] + kInterval : 0;
    disturbed_[b] = 0;
  }
  // A grain freezes only when every touching neighbour rests too.
  for (const int k : *activePairs(p)) {
    if (p.overlap_m[k] <= 0) continue;
    const int a = g.shape_body[p.shape_a[k]], b = g.shape_body[p.shape_b[k]];
    if (!frozen_[b] && still_[b] < s_.after_steps) disturbed_[a] = 1;
    if (!frozen_[a] && still_[a] < s_.after_steps) disturbed_[b] = 1;
  }
  for (const int b : awake) {
    if (disturbed_[b] || still_[b] < s_.after_steps) continue;
    frozen_[b] = 1;
    ++frozen_count_;
    set_changed_ = true;
    g.vx_m_s[b] = g.vy_m_s[b] = g.omega_rad_s[b] = 0;
  }
}

void Freezer::save(StateWriter& w) const {
  w.tag("freezer");
  w.putVector(frozen_);
  w.putVector(still_);
  w.put<int>(frozen_count_);
}

void Freezer::restore(StateReader& r, std::size_t bodies) {
  r.expectTag("freezer");
  // Off or not yet sized: the arrays are empty in both the saved and the restored world.
  const std::size_t n = frozen_.size();
  frozen_ = r.getVector<char>(n, "the frozen flags");
  still_ = r.getVector<int>(n, "the resting steps");
  frozen_count_ = r.get<int>();
  if (n != 0 && n != bodies) r.fail("a freezer sized for the world's grains");
  int frozen = 0;
  for (char f : frozen_) frozen += f != 0;
  if (frozen != frozen_count_) r.fail("a frozen count equal to the frozen flags");
  for (int s : still_)
    if (s < 0) r.fail("resting step counts >= 0");
  set_changed_ = true;
}

}  // namespace gc
