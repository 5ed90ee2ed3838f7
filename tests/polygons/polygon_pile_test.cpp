// A pile of square grains stands steeper than a pile of circles of the same friction.
//
// The pile is the deposit of a column of aspect ratio 1 released on both sides (200 thesis grains,
// mu = 0.5 for grains and floor, no rolling resistance); its angle is the flank angle of
// analysis/flank_angle.hpp. Circles are poured at random like the squares (a lattice of equal disks
// shears along its planes and spreads to three layers). Measured at this seed: the squares come to
// rest at tau = 4.6 with flanks at 19.8 degrees; the circles do not stand: they roll (61 of 200
// leave the pile), their deposit is two to four layers high and its flank angle wanders with the
// rollers, 3.7 degrees at tau = 7 and 9.8 at tau = 10. The test asks for the squares at rest and
// at least 5 degrees steeper than the circles at either time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "engine/families/registry.hpp"
#include "experiments/column/collapse_run.hpp"
#include "experiments/column/preparation.hpp"
#include "flank_angle.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

const char* kPile = R"(
[simulation]
seed = 1
[column]
grains = 200
aspect_ratio = 1.0
preparation = "random"
[run]
snapshot_tau = [7.0]
max_tau = 10
[output]
pictures = false
progress = false
)";

struct Pile {
  analysis::FlankAngles final, at_tau7;
  bool at_rest = false;
  bool has_tau7 = false;
};

Pile collapsePile(const std::string& root, const GrainKind& kind, const std::string& name) {
  const std::string dir = root + "/" + name;
  std::filesystem::create_directories(dir);
  ColumnScene s = loadColumnScene(test::writeFile(dir + "/scene.toml", kPile));
  s.column.grain = kind;
  const Packing p = prepareColumn(s);
  const CollapseSummary sum = runCollapse(s, p, dir, name);
  Pile pile;
  pile.at_rest = sum.at_rest;
  const double d = s.column.diameter_m;
  pile.final = analysis::flankAngles(analysis::readGrainCentres(dir + "/snapshots/grains_final.csv"), d);
  const std::string tau7 = dir + "/snapshots/grains_tau_7.00.csv";
  pile.has_tau7 = std::filesystem::exists(tau7);
  if (pile.has_tau7) pile.at_tau7 = analysis::flankAngles(analysis::readGrainCentres(tau7), d);
  return pile;
}

TEST(PolygonPile, SquaresStandSteeperThanCircles) {
  const std::string root = test::tempDir();
  const Pile circles = collapsePile(root, circleKind(), "circles");
  const Pile squares = collapsePile(root, polygonKind(4), "squares");
  ASSERT_TRUE(circles.has_tau7) << "the circles are still moving at tau = 7";
  const double circles_deg = std::max(circles.final.mean_deg(), circles.at_tau7.mean_deg());
  ASSERT_TRUE(std::isfinite(circles_deg));
  ASSERT_TRUE(std::isfinite(squares.final.mean_deg()));
  EXPECT_TRUE(squares.at_rest);
  EXPECT_GT(squares.final.mean_deg(), circles_deg + 5.0)
      << "circles " << circles.at_tau7.mean_deg() << " deg at tau = 7 and " << circles.final.mean_deg()
      << " at the end, squares " << squares.final.mean_deg() << " deg";
}

}  // namespace
}  // namespace gc
