// A small column end to end: preparation, release, measurements, outputs; the same seed gives the
// same result; a saved packing loads back identical; bad scenes are refused before running.
#include <gtest/gtest.h>

#include "output/csv_reader.hpp"

#include <cmath>
#include <filesystem>

#include "experiments/column/collapse_run.hpp"
#include "experiments/column/preparation.hpp"
#include "experiments/run_directory.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

const char* kSmallColumn = R"(
[simulation]
seed = 3
[column]
grains = 200
aspect_ratio = 2.0
[run]
snapshot_tau = [0.0, 0.5]
max_tau = 4.0
[output]
pictures = false
progress = false
)";

ColumnScene smallScene(const std::string& dir, const std::string& extra = "") {
  return loadColumnScene(test::writeFile(dir + "/column.toml", kSmallColumn + extra));
}

std::vector<std::vector<double>> readSeries(const std::string& path) {
  io::CSVReader<4> in(path);
  in.read_header(io::ignore_extra_column, "tau", "Ep_star", "Edis_star", "h_star");
  std::vector<std::vector<double>> rows;
  double tau, ep, edis, h;
  while (in.read_row(tau, ep, edis, h)) rows.push_back({tau, ep, edis, h});
  return rows;
}

// The default column (scenarios/scenes/default_column.toml: 1000 thesis grains, a = 2, both walls
// removed) end to end. Columns of a few hundred disks without rolling resistance break up into
// slabs that roll for tau > 20 (6 of 12 seeds of a 300-grain column did, measured with the deposit
// rest test), so the end of a collapse is tested at the default size.
TEST(Collapse, DefaultColumnEndToEndComesToRestInTime) {
  const std::string dir = test::tempDir();
  ColumnScene scene = loadColumnScene(std::string(GC_SOURCE_DIR) + "/scenarios/scenes/default_column.toml");
  scene.run.pictures = false;
  scene.run.progress = false;
  const Packing p = prepareColumn(scene);
  ASSERT_EQ(p.grains.size(), 1000u);
  EXPECT_NEAR(p.aspectRatio(), 2.0, 0.1) << "the target a is met roughly; the measured one is reported";
  const CollapseSummary s = runCollapse(scene, p, dir);
  ASSERT_TRUE(s.at_rest) << s.end_reason;
  EXPECT_EQ(s.end_reason, "deposit");
  // Seeds 1-12 of this scene (docs/end_of_collapse.md): 11 came to rest within tau 16 and one
  // reached tau 20 still creeping, so the default max_tau (30) is the bound a run must end within.
  EXPECT_LT(s.tau_rest, scene.run.max_tau) << "ends before max_tau";
  // Against the seed scatter of seeds 1-12 (mean 0.397, sd 0.035 for h_inf/h0; 3.77, sd 0.31 for
  // x*): seed 1 lies within two sd of the mean (0.3843 and 3.745; docs/end_of_collapse.md).
  EXPECT_NEAR(s.h_inf_over_h0, 0.397, 2 * 0.035);
  EXPECT_NEAR(s.x_star, 3.77, 2 * 0.31);
  EXPECT_GT(s.escaped_grains, 0) << "grains rolled away from this column";
  EXPECT_LT(s.escaped_mass_fraction, 0.2);
  const auto rows = readSeries(dir + "/timeseries.csv");
  ASSERT_GT(rows.size(), 20u);
  EXPECT_GT(rows.front()[1], 0.99) << "Ep* starts near 1 (the rest is elastic energy)";
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_GE(rows[i][2], rows[i - 1][2] - 1e-6) << "Edis* decreased at tau = " << rows[i][0];
    EXPECT_LE(rows[i][1], 1.0 + 1e-6) << "Ep* above its initial value at tau = " << rows[i][0];
  }
  for (const char* f : {"summary.csv", "timeseries.csv", "snapshots/grains_tau_0.00.csv",
                        "snapshots/grains_tau_0.60.csv", "snapshots/grains_final.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".part") << "left incomplete: " << e.path();
}

// The manifest a run writes before its column is prepared (and its time step chosen): what it
// says, and no NaN for the steps per contact time it cannot know yet.
TEST(Collapse, TheManifestOfARunStillPreparingHasNoNaN) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/column.toml", kSmallColumn);
  writeManifest(dir, scene, 3, TimeStep{}, "status = incomplete (the run did not finish)");
  const std::string text = test::readFile(dir + "/manifest.txt");
  EXPECT_NE(text.find("dt = not chosen yet"), std::string::npos) << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
}

// A column that does not settle in time is refused with what it did: its steps and their dt.
TEST(Collapse, AColumnThatDoesNotSettleInTimeIsRefusedWithItsStepsAndDt) {
  const std::string dir = test::tempDir();
  ColumnScene scene = smallScene(dir);
  scene.column.settle_max_time_s = 1e-4;
  try {
    prepareColumn(scene);
    FAIL() << "settled in 1e-4 s";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("did not settle within settle_max_time_s = 0.0001 s"), std::string::npos) << what;
    EXPECT_NE(what.find(" steps of dt = "), std::string::npos) << what;
  }
}

TEST(Collapse, SameSeedGivesIdenticalResults) {
  const std::string dir = test::tempDir();
  const ColumnScene scene = smallScene(dir);
  std::filesystem::create_directories(dir + "/one");
  std::filesystem::create_directories(dir + "/two");
  const CollapseSummary a = runCollapse(scene, prepareColumn(scene), dir + "/one");
  const CollapseSummary b = runCollapse(scene, prepareColumn(scene), dir + "/two");
  EXPECT_EQ(a.h_inf_m, b.h_inf_m);
  EXPECT_EQ(a.x_inf_m, b.x_inf_m);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(test::readFile(dir + "/one/timeseries.csv"), test::readFile(dir + "/two/timeseries.csv"));
}

TEST(Collapse, ASavedPackingLoadsBackToTheIdenticalState) {
  const std::string dir = test::tempDir();
  const ColumnScene scene = smallScene(dir);
  const Packing p = prepareColumn(scene);
  savePacking(p, dir + "/packing.csv");
  const Packing q = loadPacking(dir + "/packing.csv", scene.column);
  ASSERT_EQ(p.grains.size(), q.grains.size());
  EXPECT_EQ(p.half_width_m, q.half_width_m);
  for (std::size_t i = 0; i < p.grains.size(); ++i) {
    EXPECT_EQ(p.grains[i].x_m, q.grains[i].x_m);
    EXPECT_EQ(p.grains[i].y_m, q.grains[i].y_m);
    EXPECT_EQ(p.grains[i].angle_rad, q.grains[i].angle_rad);
    EXPECT_EQ(p.grains[i].diameter_m, q.grains[i].diameter_m);
  }
}

TEST(Collapse, APackingThatDoesNotMatchTheSceneIsRefused) {
  const std::string dir = test::tempDir();
  const ColumnScene scene = smallScene(dir);
  savePacking(prepareColumn(scene), dir + "/packing.csv");
  ColumnSpec other = scene.column;
  other.grains = 300;
  try {
    loadPacking(dir + "/packing.csv", other);
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("packing.csv"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("200 grains"), std::string::npos) << e.what();
  }
  other = scene.column;
  other.diameter_m = 2e-3;
  EXPECT_THROW(loadPacking(dir + "/packing.csv", other), SceneError);
}

TEST(Collapse, ColumnsThatCannotHoldTheirGrainsAreRefused) {
  const std::string dir = test::tempDir();
  try {
    prepareColumn(loadColumnScene(test::writeFile(dir + "/tall.toml",
                                                  "[column]\ngrains = 5000\nhalf_width_m = 2e-3\n")));
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot hold 5000 grains"), std::string::npos) << e.what();
  }
  try {
    loadColumnScene(test::writeFile(dir + "/thin.toml", "[column]\nhalf_width_m = 1e-4\n"));
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("[column] half_width_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("smaller than one grain"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadColumnScene(test::writeFile(dir + "/typo.toml", "[column]\ngrain = 100\n")), SceneError);
}

}  // namespace
}  // namespace gc
