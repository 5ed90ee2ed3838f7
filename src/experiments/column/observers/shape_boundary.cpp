#include "experiments/column/observers/shape_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "engine/shape_geometry.hpp"
#include "engine/units.hpp"

namespace gc {

namespace {

// Andrew's monotone chain: the hull of `p`, counter-clockwise, without collinear points.
std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  auto turn = [&](Vec2 q) { return cross(hull[k - 1] - hull[k - 2], q - hull[k - 2]) <= 0; };
  for (const Vec2& q : p) {  // lower chain
    while (k >= 2 && turn(q)) --k;
    hull[k++] = q;
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && turn(p[i])) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

}  // namespace

void shapeBoundary(const GrainStore& g, std::size_t s, std::vector<double>* x_m, std::vector<double>* y_m) {
  std::vector<Vec2> points;
  forEachOutlinePart(
      g, s,
      [&](double x, double y, double r) {
        for (int k = 0; k < kBoundarySides; ++k) {
          const double t = 2 * kPi * k / kBoundarySides;
          points.push_back({x + r * std::cos(t), y + r * std::sin(t)});
        }
      },
      [&](const double* x, const double* y, int count) {
        for (int k = 0; k < count; ++k) points.push_back({x[k], y[k]});
      });
  const std::vector<Vec2> hull = convexHull(std::move(points));
  x_m->clear();
  y_m->clear();
  for (const Vec2& q : hull) x_m->push_back(q.x), y_m->push_back(q.y);
}

}  // namespace gc
