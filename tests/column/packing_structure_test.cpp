// The two numbers that say what a collapse starts from, on contact networks whose answers are
// known: psi_6 of a hexagonal network is 1 and of a square one 0; the solid fraction of N equal
// circles in a known box is N pi r^2 / (2 x0 h0).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/units.hpp"
#include "experiments/column/packing_structure.hpp"

namespace gc {
namespace {

// Bonds from grain 0 at the given angles to grains 1, 2, ...; each outer grain has one bond.
std::vector<ContactRecord> star(const std::vector<double>& angles_deg) {
  std::vector<ContactRecord> c;
  for (std::size_t k = 0; k < angles_deg.size(); ++k) {
    ContactRecord r;
    r.grain_i = 0;
    r.grain_j = static_cast<int>(k) + 1;
    r.bx_m = std::cos(angles_deg[k] * kPi / 180);
    r.by_m = std::sin(angles_deg[k] * kPi / 180);
    c.push_back(r);
  }
  return c;
}

TEST(PackingStructure, HexagonalBondsHaveOrderOneAndSquareBondsZero) {
  // Only grain 0 has two or more bonds, so psi_6 is its own.
  EXPECT_NEAR(bondOrientationalOrder(star({0, 60, 120, 180, 240, 300}), 7), 1.0, 1e-12);
  EXPECT_NEAR(bondOrientationalOrder(star({17, 77, 137, 197, 257, 317}), 7), 1.0, 1e-12) << "rotated: still 1";
  EXPECT_NEAR(bondOrientationalOrder(star({0, 90, 180, 270}), 5), 0.0, 1e-12);
  // Two bonds 30 degrees apart: |1 + exp(i 180 deg)| / 2 = 0.
  EXPECT_NEAR(bondOrientationalOrder(star({0, 30}), 3), 0.0, 1e-12);
  // Walls are not bonds: a wall contact added to the square changes nothing.
  auto square = star({0, 90, 180, 270});
  ContactRecord wall;
  wall.grain_i = 0;
  wall.grain_j = -1;
  wall.by_m = -1;
  square.push_back(wall);
  EXPECT_NEAR(bondOrientationalOrder(square, 5), 0.0, 1e-12);
  EXPECT_EQ(bondOrientationalOrder(star({0}), 2), 0.0) << "no grain with two bonds";
}

TEST(PackingStructure, SolidFractionOfKnownCircles) {
  Packing p;
  p.half_width_m = 0.01;
  p.release = Release::BothWalls;
  // 10 circles of d = 1 mm resting on the floor: h0 is the top of the highest (y + r = 2 mm).
  for (int i = 0; i < 10; ++i) {
    PackedGrain g;
    g.diameter_m = 1e-3;
    g.x_m = -0.009 + 2e-3 * i;
    g.y_m = i == 3 ? 1.5e-3 : 0.5e-3;
    p.grains.push_back(g);
  }
  ASSERT_NEAR(p.height_m(), 2e-3, 1e-15);
  EXPECT_NEAR(solidFraction(p), 10 * kPi * 0.25e-6 / (2 * 0.01 * 2e-3), 1e-12);
}

}  // namespace
}  // namespace gc
