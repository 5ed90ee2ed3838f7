#include "experiments/column/deposit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "engine/geometry/segment_distance.hpp"
#include "engine/shape_geometry.hpp"

namespace gc {

double topNearAxis(const World& w, double axis_m, double half_band_m) {
  const GrainStore& g = w.grains();
  double top = 0;
  // Every top point of every shape (shape_geometry.hpp: a capsule's two ends, a polygon's centre
  // with its highest vertex) within the band.
  for (std::size_t s = 0; s < g.shapeCount(); ++s)
    forEachTopPoint(g, s, [&](double x_m, double top_m) {
      if (std::fabs(x_m - axis_m) < half_band_m) top = std::max(top, top_m);
    });
  return top;
}

namespace {

// Union-find over bodies: the groups connected through contacts.
class Groups {
 public:
  explicit Groups(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int root(int i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void join(int a, int b) {
    a = root(a);
    b = root(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  /// The number of members of each body's group (every body counted).
  std::vector<int> groupSizes() {
    const int n = static_cast<int>(parent_.size());
    std::vector<int> size(n, 0), of(n);
    for (int i = 0; i < n; ++i) ++size[root(i)];
    for (int i = 0; i < n; ++i) of[i] = size[root(i)];
    return of;
  }
  /// The members of the largest group among the bodies for which `counts` is true.
  template <class Counts>
  std::vector<int> largest(Counts counts) {
    const int n = static_cast<int>(parent_.size());
    std::vector<int> size(n, 0);
    for (int i = 0; i < n; ++i)
      if (counts(i)) ++size[root(i)];
    const int biggest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
    std::vector<int> members;
    if (n == 0 || size[biggest] == 0) return members;
    members.reserve(size[biggest]);
    for (int i = 0; i < n; ++i)
      if (counts(i) && root(i) == biggest) members.push_back(i);
    return members;
  }

 private:
  std::vector<int> parent_;
};

constexpr double kOut = std::numeric_limits<double>::quiet_NaN();
constexpr double kForever = 1e300;

bool withinGap(const GrainStore& g, int a, int b, double gap_m) {
  const BoundingCapsule ca = boundingCapsule(g, a), cb = boundingCapsule(g, b);
  const double reach = ca.radius_m + cb.radius_m + gap_m;
  const SegmentClosest c = closestPoints(ca.p, ca.q, cb.p, cb.q);
  return c.distance2 < reach * reach;
}

}  // namespace

Extent extentOf(const World& w, const std::vector<int>& bodies) {
  const GrainStore& g = w.grains();
  Extent f{1e300, -1e300};
  for (int b : bodies)
    for (int s = g.first_shape[b]; s < g.first_shape[b] + g.shape_count[b]; ++s) {
      double lo = 0, hi = 0;
      shapeXRange(g, s, &lo, &hi);
      f.left_m = std::min(f.left_m, lo);
      f.right_m = std::max(f.right_m, hi);
    }
  return f;
}

Deposit DepositTracker::update(const World& w) {
  const GrainStore& g = w.grains();
  const PairList& p = w.pairs();
  const int n = static_cast<int>(g.bodyCount());
  const double t = w.time_s();
  outside_since_s_.resize(n, -1.0);  // grains added since the last sample have not been outside yet
  escaped_.resize(n, 0);
  in_since_s_.resize(n, kOut);

  const double v2 = rule_.rest_speed_m_s * rule_.rest_speed_m_s;
  auto moving = [&](int b) { return g.vx_m_s[b] * g.vx_m_s[b] + g.vy_m_s[b] * g.vy_m_s[b] > v2; };
  // The grains that may be the deposit: all but the escaped ones, unless, while the deposit flows
  // (again), an escaped grain is still and pressed against (overlapping) a grain that has not
  // escaped: the flow buried it. Once the deposit has stopped nothing comes back: trains that stop
  // against its tip or lean on it are not the deposit.
  std::vector<char> candidate(n);
  for (int b = 0; b < n; ++b) candidate[b] = !escaped_[b];
  for (std::size_t k = 0; k < p.size() && !stopped_; ++k) {
    if (p.overlap_m[k] <= 0) continue;
    const int a = g.shape_body[p.shape_a[k]], b = g.shape_body[p.shape_b[k]];
    if (escaped_[a] && !escaped_[b] && !moving(a)) candidate[a] = 1;
    if (escaped_[b] && !escaped_[a] && !moving(b)) candidate[b] = 1;
  }

  Groups all_grains(n), candidates(n);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.overlap_m[k] <= 0 && !withinGap(g, p.shape_a[k], p.shape_b[k], rule_.gap_m)) continue;
    const int a = g.shape_body[p.shape_a[k]], b = g.shape_body[p.shape_b[k]];
    if (a == b) continue;
    all_grains.join(a, b);
    if (candidate[a] && candidate[b]) candidates.join(a, b);
  }
  const std::vector<int> cluster = all_grains.largest([](int) { return true; });
  Deposit d;
  d.bodies = candidates.largest([&](int b) { return candidate[b] != 0; });
  for (int b : d.bodies) d.moving_grains += moving(b);
  d.moving_fraction = d.bodies.empty() ? 1.0 : static_cast<double>(d.moving_grains) / d.bodies.size();
  // Once the deposit has stopped, a grain of it that moves is a train pulling away from its tip or
  // a grain a train knocked: the deposit is then its still grains. (The still grains beyond a
  // knocked one stay: they have not left, and nothing that left can come back, see above.)
  d.stopped = d.moving_fraction <= rule_.stopped_fraction;
  stopped_ = d.stopped;
  if (d.stopped) d.bodies.erase(std::remove_if(d.bodies.begin(), d.bodies.end(), moving), d.bodies.end());

  // Who is in, who has been out long enough to have escaped. Only grains in a small group (a train
  // or a lone grain) leave: a large piece of a thin deposit that parted from the main one is still
  // the deposit's.
  std::vector<char> in(n, 0);
  for (int b : d.bodies) in[b] = 1;
  const std::vector<int> group = all_grains.groupSizes();
  const int small = std::max(rule_.small_group_grains, static_cast<int>(rule_.small_group_fraction * n));
  for (int b = 0; b < n; ++b) {
    // While the deposit flows nothing leaves it for good: a tall column's falling grains and a
    // thin current part and touch again; only once it has stopped do grains roll away from it.
    if (in[b] || group[b] > small || !d.stopped) {
      outside_since_s_[b] = -1;
      if (in[b]) escaped_[b] = 0;
    } else {
      if (outside_since_s_[b] < 0) outside_since_s_[b] = t;
      if (t - outside_since_s_[b] >= rule_.escape_time_s) escaped_[b] = 1;
    }
  }

  // The settled grains: in without a break for the settle time. The deposit of the first sample
  // (the column) is settled from the start; while the deposit flows its clock runs on for a grain
  // the largest group lost for a sample (a falling grain, a thin current that parted): only a
  // stopped deposit's losses restart it.
  for (int b = 0; b < n; ++b) {
    if (in[b] && std::isnan(in_since_s_[b])) in_since_s_[b] = first_sample_ ? -kForever : t;
    if (!in[b] && d.stopped) in_since_s_[b] = kOut;
  }
  first_sample_ = false;
  std::vector<int> settled;
  settled.reserve(d.bodies.size());
  for (int b : d.bodies)
    if (t - in_since_s_[b] >= rule_.settle_time_s) settled.push_back(b);
  d.settled_grains = static_cast<int>(settled.size());

  std::vector<int> everyone(n);
  std::iota(everyone.begin(), everyone.end(), 0);
  d.all = extentOf(w, everyone);
  d.cluster = extentOf(w, cluster);
  // (A deposit of grains that have all just arrived, which a test can build, has its whole edge.)
  d.deposit = extentOf(w, settled.empty() ? d.bodies : settled);
  d.cluster_grains = static_cast<int>(cluster.size());
  d.escaped_grains = n - static_cast<int>(d.bodies.size());
  double total = 0, kept = 0;
  for (int b = 0; b < n; ++b) total += g.mass_kg[b];
  for (int b : d.bodies) kept += g.mass_kg[b];
  d.escaped_mass_fraction = total > 0 ? 1 - kept / total : 0;
  return d;
}

void DepositTracker::save(StateWriter& w) const {
  w.tag("deposit tracker");
  w.putVector(outside_since_s_);
  w.putVector(escaped_);
  w.putVector(in_since_s_);
  w.put<char>(first_sample_);
  w.put<char>(stopped_);
}

void DepositTracker::restore(StateReader& r) {
  r.expectTag("deposit tracker");
  outside_since_s_ = r.getVector<double>();
  escaped_ = r.getVector<char>(outside_since_s_.size(), "the escaped flags");
  in_since_s_ = r.getVector<double>(outside_since_s_.size(), "the times in the deposit");
  first_sample_ = r.get<char>() != 0;
  stopped_ = r.get<char>() != 0;
}

}  // namespace gc
