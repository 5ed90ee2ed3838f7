// The random insertion (LIGGGHTS insert/pack): every grain inside the box, no two bounding
// circles overlapping, the same grains for the same seed; a box that cannot hold them is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/families/registry.hpp"
#include "experiments/column/random_pour.hpp"
#include "scene/table_reader.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

void expectNoOverlapInside(const std::vector<PackedGrain>& g, double left, double width, double height) {
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double ri = 0.5 * g[i].diameter_m * g[i].kind.lengthInDiameters();
    EXPECT_GE(g[i].x_m - ri, left - 1e-15);
    EXPECT_LE(g[i].x_m + ri, left + width + 1e-15);
    EXPECT_GE(g[i].y_m - ri, -1e-15);
    EXPECT_LE(g[i].y_m + ri, height + 1e-15);
    for (std::size_t j = 0; j < i; ++j) {
      const double rj = 0.5 * g[j].diameter_m * g[j].kind.lengthInDiameters();
      ASSERT_GE(std::hypot(g[i].x_m - g[j].x_m, g[i].y_m - g[j].y_m), ri + rj) << i << " overlaps " << j;
    }
  }
}

TEST(RandomPour, GrainsAreInsideTheBoxWithoutOverlap) {
  ColumnSpec c = test::smallColumnScene(800, 2.0).column;
  c.polydispersity = 0.1;
  // The box is 2.3 times (the default pour_height_ratio) the column the estimated packing fraction makes.
  const double width = 0.04;
  const double column = 800 * kPi * 0.25 * c.diameter_m * c.diameter_m * (1 + 0.01 / 3) / (0.82 * width);
  const double height = randomPourHeight_m(c, width, column);
  EXPECT_NEAR(height, 2.3 * column, 1e-12);
  std::mt19937_64 rng(3);
  const auto grains = randomPour(c, -0.02, width, height, rng);
  ASSERT_EQ(grains.size(), 800u);
  expectNoOverlapInside(grains, -0.02, width, height);
  std::mt19937_64 again(3);
  const auto same = randomPour(c, -0.02, width, height, again);
  for (std::size_t i = 0; i < grains.size(); ++i) ASSERT_EQ(grains[i].x_m, same[i].x_m) << "not reproducible";
}

TEST(RandomPour, ElongatedGrainsGetABoxTheirBoundingCirclesFit) {
  ColumnSpec c = test::smallColumnScene(300, 2.0).column;
  c.grain = capsuleKind(5);
  const double width = 0.03;
  const double column = 300 * c.grain.planeArea_m2(c.diameter_m) / (0.82 * width);  // the 2.3 x of this is lower
  const double height = randomPourHeight_m(c, width, column);
  EXPECT_NEAR(300 * kPi * 0.25 * 25 * c.diameter_m * c.diameter_m / (width * height), 0.40, 1e-12)
      << "the bounding circles fill 40% of the box";
  std::mt19937_64 rng(1);
  const auto grains = randomPour(c, 0, width, height, rng);
  expectNoOverlapInside(grains, 0, width, height);
}

TEST(RandomPour, ABoxThatCannotHoldTheGrainsIsRefused) {
  ColumnSpec c = test::smallColumnScene(500, 2.0).column;
  std::mt19937_64 rng(1);
  try {
    randomPour(c, 0, 0.01, 0.01, rng);  // 500 grains of 0.9 mm in 1 cm x 1 cm: area fraction 3.2
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("pour_height_ratio"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gc
