#include "engine/broadphase.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "engine/index_list.hpp"

namespace gc {

namespace {

void* toUserData(int shape) { return reinterpret_cast<void*>(static_cast<std::intptr_t>(shape)); }
int fromUserData(void* p) { return static_cast<int>(reinterpret_cast<std::intptr_t>(p)); }

// Receives the pairs of UpdatePairs (lower shape first), to be added in shape order.
struct PairCollector {
  const GrainStore* grains;
  std::vector<std::pair<int, int>>* found;
  void AddPair(void* a, void* b) {
    const int sa = fromUserData(a), sb = fromUserData(b);
    // Circles of one rigid grain never interact.
    if (grains->shape_body[sa] == grains->shape_body[sb]) return;
    found->emplace_back(std::min(sa, sb), std::max(sa, sb));
  }
};

// True when b2DynamicTree::MoveProxy (Box2D 2.4.1) would leave the proxy as it is: its fat box
// still holds the grain's box, and is not larger than the box the move would make grown by 4 more
// extensions. Nearly every grain stays in its fat box from one step to the next; deciding it here,
// inline and with the same float arithmetic, saves a call into the shared library per grain and
// step (about 95 instructions, an eighth of a circle's step under callgrind) and changes nothing:
// the tree is left alone in both cases.
bool proxyStays(const b2AABB& fat, const b2AABB& box, const b2Vec2& displacement) {
  if (!fat.Contains(box)) return false;
  const b2Vec2 r(b2_aabbExtension, b2_aabbExtension);
  b2AABB moved;
  moved.lowerBound = box.lowerBound - r;
  moved.upperBound = box.upperBound + r;
  const b2Vec2 d = b2_aabbMultiplier * displacement;
  (d.x < 0.0f ? moved.lowerBound.x : moved.upperBound.x) += d.x;
  (d.y < 0.0f ? moved.lowerBound.y : moved.upperBound.y) += d.y;
  b2AABB huge;
  huge.lowerBound = moved.lowerBound - 4.0f * r;
  huge.upperBound = moved.upperBound + 4.0f * r;
  return huge.Contains(fat);
}

}  // namespace

b2AABB Broadphase::tightAabb(const GrainStore& g, int s) const {
  const float x = static_cast<float>(scale_.toBox2d(g.shape_x_m[s]));
  const float y = static_cast<float>(scale_.toBox2d(g.shape_y_m[s]));
  const float r = static_cast<float>(scale_.toBox2d(g.shape_radius_m[s]));
  // A capsule's box holds its core segment grown by its radius.
  const float ex = r + static_cast<float>(scale_.toBox2d(std::fabs(g.shape_hx_m[s])));
  const float ey = r + static_cast<float>(scale_.toBox2d(std::fabs(g.shape_hy_m[s])));
  b2AABB box;
  box.lowerBound.Set(x - ex, y - ey);
  box.upperBound.Set(x + ex, y + ey);
  return box;
}

void Broadphase::addShapes(const GrainStore& grains) {
  for (int s = static_cast<int>(proxy_.size()); s < static_cast<int>(grains.shapeCount()); ++s) {
    proxy_.push_back(tree_.CreateProxy(tightAabb(grains, s), toUserData(s)));
    moved_.push_back(1);
    any_moved_ = true;
    last_x_.push_back(static_cast<float>(scale_.toBox2d(grains.shape_x_m[s])));
    last_y_.push_back(static_cast<float>(scale_.toBox2d(grains.shape_y_m[s])));
  }
}

void Broadphase::update(const GrainStore& grains, PairList& pairs, const std::vector<int>* moving) {
  const IndexList walk = IndexList::of(moving, proxy_.size());
  int reinserted = 0;
  for (std::size_t j = 0; j < walk.size(); ++j) {
    const std::size_t s = walk[j];
    const b2AABB box = tightAabb(grains, static_cast<int>(s));
    const b2Vec2 centre = box.GetCenter();
    const b2Vec2 displacement(centre.x - last_x_[s], centre.y - last_y_[s]);
    last_x_[s] = centre.x;
    last_y_[s] = centre.y;
    const b2AABB& fat = tree_.GetFatAABB(proxy_[s]);
    if (proxyStays(fat, box, displacement)) continue;
    const b2Vec2 before = fat.lowerBound;
    tree_.MoveProxy(proxy_[s], box, displacement);
    const b2Vec2 after = tree_.GetFatAABB(proxy_[s]).lowerBound;
    // The fat AABB changes only when the proxy was re-inserted.
    const bool moved = before.x != after.x || before.y != after.y;
    if (moved) {
      moved_[s] = 1;
      ++reinserted;
    }
  }
  any_moved_ |= reinserted > 0;
  ++counts_.updates;
  counts_.proxies_moved += static_cast<long long>(walk.size());
  counts_.reinserted += reinserted;

  // New pairs join the list in shape order, not in the order the tree reports them: the tree's
  // layout depends on its history, the set of overlapping fat boxes does not. The list's order
  // (and so the order in which pair forces are summed) is then a function of the fat boxes and
  // the list before the step, and a world restored from a checkpoint, whose tree is built anew,
  // sums its forces as the uninterrupted run does.
  found_.clear();
  PairCollector collector{&grains, &found_};
  tree_.UpdatePairs(&collector);
  if (found_.size() > 1) std::sort(found_.begin(), found_.end());
  for (const auto& [a, b] : found_) pairs.add(a, b, pairKind(grains, a, b));

  // Only a re-inserted proxy changes its fat AABB, so only its pairs can have separated.
  if (!any_moved_) return;
  ++counts_.prunes;
  for (std::size_t k = 0; k < pairs.size();) {
    const int a = pairs.shape_a[k], b = pairs.shape_b[k];
    if ((moved_[a] || moved_[b]) && !tree_.TestOverlap(proxy_[a], proxy_[b])) {
      pairs.removeAt(k);
    } else {
      ++k;
    }
  }
  std::fill(moved_.begin(), moved_.end(), 0);
  any_moved_ = false;
}

void Broadphase::save(StateWriter& w) const {
  w.tag("broadphase");
  std::vector<b2AABB> fat(proxy_.size());
  for (std::size_t s = 0; s < proxy_.size(); ++s) fat[s] = tree_.GetFatAABB(proxy_[s]);
  w.putVector(fat);
  w.putVector(last_x_);
  w.putVector(last_y_);
}

void Broadphase::restore(const GrainStore& grains, const PairList& pairs, StateReader& r) {
  if (!proxy_.empty()) throw std::logic_error("Broadphase::restore into a broadphase with proxies");
  r.expectTag("broadphase");
  const std::size_t n = grains.shapeCount();
  const std::vector<b2AABB> fat = r.getVector<b2AABB>(n, "the fat AABBs");
  last_x_ = r.getVector<float>(n, "the displacement hints' x");
  last_y_ = r.getVector<float>(n, "the displacement hints' y");
  for (std::size_t s = 0; s < n; ++s) {
    // Box2D 2.4.1 fattens the box a proxy is created with and has no call to set a fat AABB.
    // Created from the saved fat box, the proxy's leaf and every node above it hold that box
    // grown by one extension; the leaf is then set to the saved box, which those nodes still
    // contain. Every later MoveProxy reads only the leaf (Contains and the huge-box test) and
    // InsertLeaf/RemoveLeaf refit the nodes from the leaves, so the tree answers every query as
    // the saved run's did. The leaf is Box2D's own node, returned as a const reference to
    // non-const storage: writing it is defined.
    proxy_.push_back(tree_.CreateProxy(fat[s], toUserData(static_cast<int>(s))));
    const_cast<b2AABB&>(tree_.GetFatAABB(proxy_.back())) = fat[s];
  }
  moved_.assign(n, 0);
  any_moved_ = false;
  // Every proxy is new, so UpdatePairs reports every overlapping pair once: exactly the saved list.
  found_.clear();
  PairCollector collector{&grains, &found_};
  tree_.UpdatePairs(&collector);
  std::size_t listed = 0;
  for (const auto& [a, b] : found_) listed += pairs.contains(a, b);
  if (listed != found_.size() || found_.size() != pairs.size())
    r.fail("a pair list matching the fat AABBs (" + std::to_string(pairs.size()) + " pairs listed, " +
           std::to_string(found_.size()) + " boxes overlapping, " + std::to_string(listed) + " of them listed)");
}

}  // namespace gc
