// The overlap of two convex polygons (polygon_overlap.hpp) against independent computations: the
// area and centroid against a fine grid of sample points, and the chord against finite
// differences of the area under rigid motions of b (the property the area law's energy rests on).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/geometry/polygon_overlap.hpp"

namespace gc {
namespace {

bool inside(const ConvexPolygon& p, Vec2 x) {
  for (int i = 0; i < p.count; ++i)
    if (cross(p.v[(i + 1) % p.count] - p.v[i], x - p.v[i]) < 0) return false;
  return true;
}

struct Config {
  ConvexPolygon a, b;
};

// Random overlapping pairs: regular polygons of 3-8 sides and rectangles, at random angles, b
// placed at a random distance that makes them overlap partly.
std::vector<Config> configs() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Config> out;
  for (int k = 0; k < 40; ++k) {
    auto shape = [&](int i) {
      const int sides = 3 + (i % 7);
      return sides == 8 ? rectangle(2.0 + 2 * u(rng), 1.0) : regularPolygon(sides, 1.0);
    };
    Config c;
    c.a = placed(shape(k), {0, 0}, 6.3 * u(rng));
    const double dir = 6.3 * u(rng), dist = 1.0 + 0.6 * u(rng);
    c.b = placed(shape(k + 3), {dist * std::cos(dir), dist * std::sin(dir)}, 6.3 * u(rng));
    if (polygonOverlap(c.a, c.b).touching()) out.push_back(c);
  }
  return out;
}

TEST(PolygonOverlap, AreaAndCentroidAgreeWithAFineGrid) {
  const std::vector<Config> cs = configs();
  ASSERT_GE(cs.size(), 20u);
  for (const Config& c : cs) {
    const PolygonOverlap o = polygonOverlap(c.a, c.b);
    // Midpoint sampling of a 600 x 600 grid over the overlap's bounding box.
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (int i = 0; i < o.region.count; ++i) {
      x0 = std::min(x0, o.region.v[i].x), x1 = std::max(x1, o.region.v[i].x);
      y0 = std::min(y0, o.region.v[i].y), y1 = std::max(y1, o.region.v[i].y);
    }
    const int n = 600;
    const double hx = (x1 - x0) / n, hy = (y1 - y0) / n;
    double area = 0, cx = 0, cy = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Vec2 p = {x0 + (i + 0.5) * hx, y0 + (j + 0.5) * hy};
        if (inside(c.a, p) && inside(c.b, p)) {
          area += hx * hy;
          cx += p.x * hx * hy;
          cy += p.y * hx * hy;
        }
      }
    // The grid's error is of the order of its cells along the boundary: a few 1e-3 of the area.
    EXPECT_NEAR(o.area_m2 / area, 1.0, 5e-3);
    const double size = std::sqrt(area);
    EXPECT_NEAR(o.centroid.x, cx / area, 3e-3 * size);
    EXPECT_NEAR(o.centroid.y, cy / area, 3e-3 * size);
  }
  // Two axis-aligned rectangles: exact.
  const PolygonOverlap r = polygonOverlap(rectangle(2, 1), placed(rectangle(2, 1), {1.5, 0.25}, 0));
  EXPECT_NEAR(r.area_m2, 0.5 * 0.75, 1e-15);
  EXPECT_NEAR(r.centroid.x, 0.75, 1e-15);
  EXPECT_NEAR(r.centroid.y, 0.125, 1e-15);
}

TEST(PolygonOverlap, TheChordIsTheAreasDerivativeUnderRigidMotionsOfB) {
  for (const Config& c : configs()) {
    const PolygonOverlap o = polygonOverlap(c.a, c.b);
    const Vec2 m = o.load_point;
    const double eps = 1e-6;
    auto moved = [&](Vec2 dx, double dth) {
      // b turned by dth about its centroid, then moved by dx.
      const Vec2 cb = polygonCentroid(c.b);
      ConvexPolygon b;
      const double cs = std::cos(dth), sn = std::sin(dth);
      for (int i = 0; i < c.b.count; ++i) {
        const Vec2 r = c.b.v[i] - cb;
        b.add(cb + dx + Vec2{cs * r.x - sn * r.y, sn * r.x + cs * r.y});
      }
      return polygonOverlap(c.a, b).area_m2;
    };
    const double dSdx = (moved({eps, 0}, 0) - moved({-eps, 0}, 0)) / (2 * eps);
    const double dSdy = (moved({0, eps}, 0) - moved({0, -eps}, 0)) / (2 * eps);
    const double dSdth = (moved({0, 0}, eps) - moved({0, 0}, -eps)) / (2 * eps);
    const double scale = o.chord_m;
    EXPECT_NEAR(dSdx, -o.chord_m * o.normal.x, 1e-6 * scale);
    EXPECT_NEAR(dSdy, -o.chord_m * o.normal.y, 1e-6 * scale);
    // As the load L n on its line (the chord's midpoint for two crossings): dS/dtheta = -L cross(m - c_b, n).
    EXPECT_NEAR(dSdth, -o.chord_m * cross(m - polygonCentroid(c.b), o.normal), 1e-6 * scale);
  }
}

TEST(PolygonOverlap, ApartAndTouchingAtAVertexGiveNoArea) {
  EXPECT_FALSE(polygonOverlap(rectangle(1, 1), placed(rectangle(1, 1), {3, 0}, 0)).touching());
  EXPECT_FALSE(polygonOverlap(rectangle(1, 1), placed(rectangle(1, 1), {1, 1}, 0)).touching());
}

}  // namespace
}  // namespace gc
