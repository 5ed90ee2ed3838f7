#include "experiments/column/deposit.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/geometry/segment_distance.hpp"

namespace gc {

double topNearAxis(const World& w, double axis_m, double half_band_m) {
  const GrainStore& g = w.grains();
  double top = 0;
  // Every end of every shape (a circle's centre, a capsule's core ends): the top of a capsule is
  // at one of its ends.
  for (std::size_t s = 0; s < g.shapeCount(); ++s)
    for (int e = 0; e < g.endCount(s); ++e)
      if (std::fabs(g.endX(s, e) - axis_m) < half_band_m) top = std::max(top, g.endY(s, e) + g.shape_radius_m[s]);
  return top;
}

namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

bool withinGap(const GrainStore& g, int a, int b, double gap_m) {
  const double reach = g.shape_radius_m[a] + g.shape_radius_m[b] + gap_m;
  const SegmentClosest c = closestPoints({g.endX(a, 0), g.endY(a, 0)}, {g.endX(a, 1), g.endY(a, 1)},
                                         {g.endX(b, 0), g.endY(b, 0)}, {g.endX(b, 1), g.endY(b, 1)});
  return c.distance2 < reach * reach;
}

}  // namespace

std::vector<int> mainCluster(const World& w, double gap_m) {
  const GrainStore& g = w.grains();
  const PairList& p = w.pairs();
  const int n = static_cast<int>(g.bodyCount());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (gap_m <= 0 ? p.overlap_m[k] <= 0 : !withinGap(g, p.shape_a[k], p.shape_b[k], gap_m)) continue;
    const int a = findRoot(parent, g.shape_body[p.shape_a[k]]);
    const int b = findRoot(parent, g.shape_body[p.shape_b[k]]);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  std::vector<int> size(n, 0);
  for (int i = 0; i < n; ++i) ++size[findRoot(parent, i)];
  const int biggest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<int> members;
  members.reserve(size[biggest]);
  for (int i = 0; i < n; ++i)
    if (findRoot(parent, i) == biggest) members.push_back(i);
  return members;
}

Fronts clusterFronts(const World& w, const std::vector<int>& bodies) {
  const GrainStore& g = w.grains();
  Fronts f{1e300, -1e300};
  for (int b : bodies)
    for (int s = g.first_shape[b]; s < g.first_shape[b] + g.shape_count[b]; ++s) {
      const double reach = std::fabs(g.shape_hx_m[s]) + g.shape_radius_m[s];
      f.left_m = std::min(f.left_m, g.shape_x_m[s] - reach);
      f.right_m = std::max(f.right_m, g.shape_x_m[s] + reach);
    }
  return f;
}

double translationalKineticEnergy_J(const World& w, const std::vector<int>& bodies) {
  const GrainStore& g = w.grains();
  double e = 0;
  for (int b : bodies) e += 0.5 * g.mass_kg[b] * (g.vx_m_s[b] * g.vx_m_s[b] + g.vy_m_s[b] * g.vy_m_s[b]);
  return e;
}

bool RestDetector::update(double t, double energy) {
  if (energy >= threshold_J_) {
    since_s_ = -1;
    return false;
  }
  if (since_s_ < 0) since_s_ = t;
  return t - since_s_ >= hold_s_;
}

}  // namespace gc

namespace gc {

bool ShapeRestDetector::update(double t, double top, double front) {
  if (since_s_ < 0 || std::fabs(top - top_) > top_tol_ || std::fabs(front - front_) > front_tol_) {
    since_s_ = t;
    top_ = top;
    front_ = front;
    return false;
  }
  return t - since_s_ >= hold_s_;
}

}  // namespace gc
