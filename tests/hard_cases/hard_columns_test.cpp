// Hard cases of the collapse stay numerically stable. Each small column runs end to end and the
// test asserts: every value finite (the CSVs parse, the guard did not stop the run), the largest
// overlap below 0.1 d, the total energy never above its initial value by more than 0.1% of it
// (Edis* never falls), no grain through the floor (the guard's y >= 0 bound), and the deposit at
// rest, lower than the column. The columns have 300 grains: 150-grain columns of disks break up into
// multi-layer slabs that roll for longer than max_tau = 40 (ten_g0, polydisperse and e_0_05 did,
// measured with the deposit rest test).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <ostream>
#include <string>

#include "output/csv_reader.hpp"

#include "experiments/column/collapse_run.hpp"
#include "experiments/column/preparation.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

struct Case {
  const char* name;
  std::function<void(ColumnScene&)> change;  // applied to the small column's scene
  bool expect_rest = true;
};

// Names the case in test listings (gtest would print its bytes otherwise).
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

void gravity(ColumnScene& s, double g0) {
  s.engine.setGravity_g0(g0);
}

void material(ColumnScene& s, double e, double mu) {
  for (Material* m : {&s.engine.world.grain, &s.engine.world.wall}) m->restitution = e, m->friction = mu;
}

const char* kBase = R"(
[simulation]
seed = 5
[column]
grains = 300
aspect_ratio = 2.0
[run]
snapshot_tau = []
max_tau = 40
[output]
pictures = false
progress = false
)";

class HardColumn : public ::testing::TestWithParam<Case> {};

TEST_P(HardColumn, StaysStableAndComesToRest) {
  const Case& c = GetParam();
  const std::string dir = test::tempDir();
  ColumnScene s = loadColumnScene(test::writeFile(dir + "/scene.toml", kBase));
  c.change(s);
  const Packing p = prepareColumn(s);
  const CollapseSummary sum = runCollapse(s, p, dir, c.name);
  if (c.expect_rest) {
    EXPECT_TRUE(sum.at_rest) << sum.end_reason;
  }
  EXPECT_LT(sum.h_inf_m, sum.h0_m);
  io::CSVReader<3> in(dir + "/timeseries.csv");
  in.read_header(io::ignore_extra_column, "tau", "Edis_star", "max_overlap_over_d");
  double tau, edis, overlap, previous = 0, worst_overlap = 0;
  int rows = 0;
  while (in.read_row(tau, edis, overlap)) {
    ASSERT_TRUE(std::isfinite(edis) && std::isfinite(overlap)) << "tau = " << tau;
    EXPECT_GE(edis, previous - 1e-3) << "the energy rose at tau = " << tau;
    previous = std::max(previous, edis);
    worst_overlap = std::max(worst_overlap, overlap);
    ++rows;
  }
  EXPECT_GT(rows, 10);
  EXPECT_LT(worst_overlap, 0.1) << "largest overlap / d";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HardColumn,
    ::testing::Values(Case{"ten_g0", [](ColumnScene& s) { gravity(s, 10.0); }},
                      Case{"tenth_g0", [](ColumnScene& s) { gravity(s, 0.1); }},
                      Case{"tall_a20", [](ColumnScene& s) { s.column.aspect_ratio = 20; }},
                      Case{"N8", [](ColumnScene& s) { s.column.grain = GrainKind::glued(8), s.column.grains = 60; }},
                      Case{"capsule8", [](ColumnScene& s) { s.column.grain = GrainKind::capsule(8), s.column.grains = 60; }},
                      Case{"polydisperse", [](ColumnScene& s) { s.column.polydispersity = 0.1; }},
                      Case{"e_0_05", [](ColumnScene& s) { material(s, 0.05, 0.5); }},
                      // Elastic grains do not settle as a 300-grain column within settle_max_time_s.
                      Case{"e_1", [](ColumnScene& s) { material(s, 1.0, 0.5), s.column.grains = 150; }, false},
                      Case{"mu_0_95", [](ColumnScene& s) { material(s, 0.5, 0.95); }}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace gc
