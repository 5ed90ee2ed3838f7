#include "engine/broadphase.hpp"

#include <cmath>
#include <cstdint>

namespace gc {

namespace {

void* toUserData(int shape) { return reinterpret_cast<void*>(static_cast<std::intptr_t>(shape)); }
int fromUserData(void* p) { return static_cast<int>(reinterpret_cast<std::intptr_t>(p)); }

// Receives the pairs of UpdatePairs.
struct PairCollector {
  const GrainStore* grains;
  PairList* pairs;
  void AddPair(void* a, void* b) {
    const int sa = fromUserData(a), sb = fromUserData(b);
    // Circles of one rigid grain never interact.
    if (grains->shape_body[sa] == grains->shape_body[sb]) return;
    pairs->add(sa, sb, pairKind(*grains, sa, sb));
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

void Broadphase::update(const GrainStore& grains, PairList& pairs, const char* frozen) {
  const int n = static_cast<int>(proxy_.size());
  int reinserted = 0;
  for (int s = 0; s < n; ++s) {
    if (frozen && frozen[grains.shape_body[s]]) continue;
    const b2AABB box = tightAabb(grains, s);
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

  PairCollector collector{&grains, &pairs};
  tree_.UpdatePairs(&collector);

  // Only a re-inserted proxy changes its fat AABB, so only its pairs can have separated.
  if (!any_moved_) return;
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

}  // namespace gc
