// Hostile but fair input: no user text reaches a shell, names cannot escape the output folder,
// nothing is lost or silently wrong, and every refusal names the file, the key and the range and
// exits with the documented code (2 bad input, 3 numerical instability).
#include <gtest/gtest.h>
#include <csignal>
#include <sys/resource.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>

#include "engine/families/registry.hpp"
#include "experiments/column/memory_estimate.hpp"
#include "experiments/column/preparation.hpp"
#include "experiments/shallow_water/swe_run.hpp"
#include "experiments/study/study.hpp"
#include "experiments/study/study_grid.hpp"
#include "output/csv_writer.hpp"
#include "output/figures.hpp"
#include "support/expect_mentions.hpp"
#include "support/run_program.hpp"
#include "support/temp_files.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;
using test::expectMentions;

const char* const kTinyColumn = test::kTinyColumnScene;

using test::runIn;

TEST(Hostile, NoPathOrTitleReachesAShellOrEndsAGnuplotString) {
  const std::string dir = test::tempDir();
  // A folder name that closed the quote of the old `gnuplot '<path>'` command line and of
  // gnuplot's own strings (gnuplot's system() runs a shell).
  const std::string evil = dir + "/x';system('touch " + dir + "/PWNED');'";
  fs::create_directories(evil);
  GrainPicture pic;
  pic.grains.circles = {{0, 0, 1e-3, 0.1}};
  pic.grains.polygons = {{{0.002, 0.004, 0.003}, {0, 0, 0.002}, 0.2, 1}};  // the polygon data block too
  pic.frame = {-0.01, 0.01, 0, 0.01};
  pic.margin_m = 1e-3;
  pic.title = "t';system('touch " + dir + "/PWNED2');'";
  pic.max_speed_m_s = 1;
  const bool drawn = plotGrains(evil + "/grains.png", pic);
  EXPECT_FALSE(fs::exists(dir + "/PWNED"));
  EXPECT_FALSE(fs::exists(dir + "/PWNED2"));
  if (drawn) {
    EXPECT_TRUE(fs::exists(evil + "/grains.png")) << "gnuplot drew it under its odd name";
  }
  EXPECT_EQ(gnuplotString("it's"), "'it''s'");
  EXPECT_THROW(gnuplotString("a\nb"), std::invalid_argument);
  // And through the executable, as a user reproduced it.
  const std::string scene = test::writeFile(dir + "/tiny.toml", kTinyColumn);
  const auto r = runIn(dir, "scenarios/collapse", {scene, "--out", dir + "/y';touch " + dir + "/PWNED3;'"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/PWNED3"));
}

TEST(Hostile, AStudyResumedWithAnotherSceneRefusesTheOldRuns) {
  const std::string dir = test::tempDir();
  ColumnScene base = test::smallColumnScene(30, 1.0);
  base.run.max_tau = 1.5;
  base.run.snapshot_tau.clear();
  StudyPlan plan = gravityStudyPlan(base, {1.0}, {0.5}, {1.0}, dir);
  const StudyReport first = runStudy(plan.columns, plan.runs, dir, 1, false);
  ASSERT_EQ(first.ran, 1);
  const std::string summary = test::readFile(dir + "/summary.csv");
  // The same folder, another restitution (tasks.csv does not list it): nothing of the old study may
  // count as done, and its summary stays as it was.
  ColumnScene other = base;
  other.engine.world.grain.restitution = 0.9;
  plan = gravityStudyPlan(other, {1.0}, {0.5}, {1.0}, dir);
  const StudyReport second = runStudy(plan.columns, plan.runs, dir, 1, false);
  EXPECT_EQ(second.skipped, 0);
  ASSERT_FALSE(second.failures.empty());
  expectMentions(second.failures[0], {"cannot be reused", "other inputs", "origin.txt"});
  EXPECT_EQ(test::readFile(dir + "/summary.csv"), summary) << "a refused resume rewrote the summary";
  // Another seed changes the plan itself (tasks.csv): refused before anything runs.
  ColumnScene reseeded = base;
  reseeded.engine.seed = 7;
  plan = gravityStudyPlan(reseeded, {1.0}, {0.5}, {1.0}, dir);
  try {
    runStudy(plan.columns, plan.runs, dir, 1, false);
    FAIL() << "another plan replaced tasks.csv";
  } catch (const std::runtime_error& e) {
    expectMentions(e.what(), {"tasks.csv", "another scene"});
  }
  // The unchanged scene resumes.
  plan = gravityStudyPlan(base, {1.0}, {0.5}, {1.0}, dir);
  const StudyReport third = runStudy(plan.columns, plan.runs, dir, 1, false);
  EXPECT_EQ(third.skipped, 1);
  EXPECT_TRUE(third.failures.empty());
}

TEST(Hostile, CollapseClearsItsOwnOldRunAndRefusesAForeignFolder) {
  const std::string dir = test::tempDir();
  std::string scene = test::writeFile(dir + "/tiny.toml", std::string(kTinyColumn) + "");
  // A first run with a snapshot at tau = 1, then one without: the old snapshot must go.
  const std::string with_snapshot = test::writeFile(
      dir + "/snap.toml", std::string(kTinyColumn).replace(std::string(kTinyColumn).find("[0.0]"), 5, "[0.0, 1.0]"));
  ASSERT_EQ(runIn(dir, "scenarios/collapse", {with_snapshot, "--out", dir + "/out", "--no-pictures"}).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir + "/out/snapshots/grains_tau_1.00.csv"));
  const auto again = runIn(dir, "scenarios/collapse", {scene, "--out", dir + "/out", "--no-pictures"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_FALSE(fs::exists(dir + "/out/snapshots/grains_tau_1.00.csv")) << "the old run's snapshot stayed";
  expectMentions(again.output, {"earlier run", "removed"});
  // A folder of someone else's files is refused, and left as it was.
  fs::create_directories(dir + "/mine");
  test::writeFile(dir + "/mine/notes.txt", "mine");
  const auto foreign = runIn(dir, "scenarios/collapse", {scene, "--out", dir + "/mine"});
  EXPECT_EQ(foreign.exit_code, 2);
  expectMentions(foreign.output, {"mine", "did not write", "--out"});
  EXPECT_TRUE(fs::exists(dir + "/mine/notes.txt"));
  // A run refused after its folder was made leaves no folder.
  const std::string bad = test::writeFile(dir + "/bad.toml", "[column]\ngrains = 5000\nhalf_width_m = 2e-3\n");
  EXPECT_EQ(runIn(dir, "scenarios/collapse", {bad, "--out", dir + "/never"}).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir + "/never"));
}

TEST(Hostile, StepCountsThatDoNotFitAreRefusedBeforeRunning) {
  const std::string dir = test::tempDir();
  const std::string dem = test::writeFile(dir + "/dem.toml",
                                          "[simulation]\ndt_s = 1e-30\n[[grain]]\ny_m = 1e-3\n[[wall]]\nkind = \"floor\"\n");
  auto r = runIn(dir, "scenarios/dem", {dem, "--out", dir + "/d"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"dem.toml", "duration_s", "steps"});
  const std::string slow = test::writeFile(dir + "/c.toml", "[simulation]\ngravity_g0 = 1e-300\n[column]\ngrains = 30\n");
  r = runIn(dir, "scenarios/collapse", {slow, "--out", dir + "/c", "--no-pictures"}, 120);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"c.toml", "steps"});
  // A max_tau this long is refused by the rows it would write, before the column is prepared.
  const std::string long_run = test::writeFile(dir + "/l.toml", "[run]\nmax_tau = 1e16\n[column]\ngrains = 30\n");
  r = runIn(dir, "scenarios/collapse", {long_run, "--out", dir + "/l", "--no-pictures"}, 120);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"l.toml", "max_tau", "rows"});
  EXPECT_EQ(r.output.find("prepared"), std::string::npos) << "refused only after the preparation";
}

TEST(Hostile, DemRefusesGrainsStartingInsideEachOtherOrAWall) {
  const std::string dir = test::tempDir();
  const std::string behind =
      test::writeFile(dir + "/behind.toml", "[[wall]]\nkind = \"left\"\nx_m = 0.0\n[[grain]]\nx_m = -5e-3\ny_m = 0.0\n");
  auto r = runIn(dir, "scenarios/dem", {behind, "--out", dir + "/a"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"behind.toml", "[[grain]] #1", "wall", "allow_initial_overlap"});
  const std::string overlapped = test::writeFile(
      dir + "/pair.toml", "[simulation]\ngravity_g0 = 0\n[[grain]]\nx_m = 0.0\n[[grain]]\nx_m = 1e-4\n");
  r = runIn(dir, "scenarios/dem", {overlapped, "--out", dir + "/b"});
  EXPECT_EQ(r.exit_code, 2);
  expectMentions(r.output, {"pair.toml", "[[grain]] #1", "[[grain]] #2"});
  const std::string allowed = test::writeFile(
      dir + "/allowed.toml",
      "[simulation]\ngravity_g0 = 0\nallow_initial_overlap = true\nduration_s = 1e-4\n[[grain]]\nx_m = 0.0\n[[grain]]\nx_m = 8e-4\n");
  r = runIn(dir, "scenarios/dem", {allowed, "--out", dir + "/c"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(Hostile, ExtremeValuesNameTheirKeyAndRange) {
  const std::string dir = test::tempDir();
  struct Case {
    const char* toml;
    std::vector<const char*> mentions;
  };
  const std::vector<Case> cases = {
      {"[column]\naspect_ratio = 1e-300\n", {"[column] aspect_ratio", "[0.01, 1000]"}},
      {"[column]\ndiameter_m = 1e300\n", {"[column] diameter_m", "(0, 1]"}},
      {"[material]\ndensity_kg_m3 = 1e300\n", {"[material] density_kg_m3", "(0, 100000]"}},
      {"[material]\nyoungs_modulus_Pa = 1e300\n", {"[material] youngs_modulus_Pa", "(0, 1e+13]"}},
  };
  for (const Case& c : cases) {
    const std::string scene = test::writeFile(dir + "/x.toml", c.toml);
    const auto r = runIn(dir, "scenarios/collapse", {scene, "--out", dir + "/o"});
    EXPECT_EQ(r.exit_code, 2) << c.toml << r.output;
    for (const char* m : c.mentions) EXPECT_NE(r.output.find(m), std::string::npos) << c.toml << r.output;
  }
  const std::string swe = test::writeFile(dir + "/swe.toml", "[swe]\ncells_per_x0 = 1e9\n");
  const auto r = runIn(dir, "scenarios/swe", {swe, "--out", dir + "/s"});
  EXPECT_EQ(r.exit_code, 2);
  expectMentions(r.output, {"swe.toml", "cells_per_x0", "[2, 100000]"});
}

TEST(Hostile, CommandLineErrorsExitTwoAndThreadsAreBounded) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/tiny.toml", kTinyColumn);
  for (const char* threads : {"-1", "0", "1000"}) {
    const auto r = runIn(dir, "scenarios/gravity_study", {scene, "--out", dir + "/g", "--threads", threads});
    EXPECT_EQ(r.exit_code, 2) << threads << r.output;
    expectMentions(r.output, {"--threads"});
  }
  EXPECT_EQ(runIn(dir, "scenarios/collapse", {scene}).exit_code, 2) << "--out missing";
  EXPECT_EQ(runIn(dir, "scenarios/collapse", {dir + "/absent.toml", "--out", dir + "/o"}).exit_code, 2);
  EXPECT_EQ(runIn(dir, "scenarios/collapse", {"--help"}).exit_code, 0);
}

// In a child process with a file-size limit of 4 kB: the writes past it fail (EFBIG), as a full
// disk's do (ENOSPC); the writer must say so and leave only its .part file. Exits 0 when it did.
void writePastAFileSizeLimit(const std::string& dir) {
  std::signal(SIGXFSZ, SIG_IGN);
  const rlimit limit{4096, 4096};
  setrlimit(RLIMIT_FSIZE, &limit);
  try {
    CsvWriter w(dir + "/table.csv", {"a"});
    for (int i = 0; i < 100000; ++i) {
      w << 1.0;
      w.endRow();
    }
    w.commit();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    const bool said = what.find("table.csv.part") != std::string::npos && what.find("File too large") != std::string::npos;
    std::_Exit(said && !fs::exists(dir + "/table.csv") ? 0 : 3);
  }
  std::_Exit(4);
}

TEST(Hostile, AFailedWriteSaysWhyAndLeavesNothingComplete) {
  const std::string dir = test::tempDir();
  EXPECT_EXIT(writePastAFileSizeLimit(dir), ::testing::ExitedWithCode(0), "");
}

TEST(Hostile, APlantedLinkIsRefusedNotFollowed) {
  const std::string dir = test::tempDir();
  const std::string victim = test::writeFile(dir + "/victim.txt", "precious");
  fs::create_symlink(victim, dir + "/table.csv.part");
  try {
    CsvWriter w(dir + "/table.csv", {"a"});
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    expectMentions(e.what(), {"table.csv.part", "symbolic link", "not followed"});
  }
  EXPECT_EQ(test::readFile(victim), "precious");
  // A hard link to a file is refused too: it is not a leftover of this tool.
  fs::remove(dir + "/table.csv.part");
  fs::create_hard_link(victim, dir + "/table.csv.part");
  EXPECT_THROW(CsvWriter(dir + "/table.csv", {"a"}), std::runtime_error);
  EXPECT_EQ(test::readFile(victim), "precious");
}

TEST(Hostile, SweOutputIsBoundedBeforeRunning) {
  swe::RunOptions o;
  o.interval_s = 1e-300;
  try {
    swe::runColumn({9.81, 1.0, 0.5, 0.0}, 0.05, 0.05, o, test::tempDir(), true);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    expectMentions(e.what(), {"output_interval_s", "rows", "1e7"});
  }
}

TEST(Hostile, AnEmptyGridIsRefused) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(dir + "/empty.toml", std::string(kTinyColumn) + "[study]\naspect_ratios = []\n");
  auto r = runIn(dir, "scenarios/gravity_study", {scene, "--out", dir + "/g"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"empty.toml", "[study] aspect_ratios", "empty"});
  const std::string shapes = test::writeFile(dir + "/shapes.toml", std::string(kTinyColumn) + "[study]\nshapes = \"\"\n");
  r = runIn(dir, "scenarios/shape_study", {shapes, "--out", dir + "/s"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"shapes.toml", "[study] shapes"});
  EXPECT_FALSE(fs::exists(dir + "/s/summary.csv"));
}

TEST(Hostile, GrainKindNamesCannotEscapeTheStudyFolder) {
  const std::string dir = test::tempDir();
  const std::string scene =
      test::writeFile(dir + "/esc.toml", std::string(kTinyColumn) + "[study]\nshapes = \"N1/../../../esc\"\n");
  const auto r = runIn(dir, "scenarios/shape_study", {scene, "--out", dir + "/s"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"esc.toml", "[study] shapes", "N<k>"});
  EXPECT_FALSE(fs::exists(dir + "/esc"));
}

// A summary of three runs, for scaling.
std::string threeRunSummary(const std::string& dir, double first_a) {
  std::string text = "N,shape,a,mu,g_over_g0,h_inf_over_h0,h_inf_over_x0,x_star,at_rest\n";
  const double a[] = {first_a, 2.0, 4.0, 8.0, 16.0, 1.5};
  for (int i = 0; i < 6; ++i)
    text += "100,circle," + std::to_string(a[i]) + ",0.5,1,0.5,1.0," + std::to_string(a[i]) + ",1\n";
  return test::writeFile(dir + "/summary.csv", text);
}

TEST(Hostile, ScalingRefusesBeforeWritingAnything) {
  const std::string dir = test::tempDir();
  const std::string good = threeRunSummary(dir, 1.0);
  auto r = runIn(dir, "analysis/scaling", {good, "--out", dir + "/s1", "--a-min", "10", "--a-max", "1", "--no-pictures"});
  EXPECT_EQ(r.exit_code, 2);
  expectMentions(r.output, {"--a-min", "--a-max"});
  EXPECT_FALSE(fs::exists(dir + "/s1"));
  // A reference folder without its files: refused before fits.csv is written.
  fs::create_directories(dir + "/noref");
  r = runIn(dir, "analysis/scaling", {good, "--out", dir + "/s2", "--reference", dir + "/noref", "--no-pictures"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"published_scaling.csv"});
  EXPECT_FALSE(fs::exists(dir + "/s2/fits.csv"));
  // A row with a <= 0 is an error naming the file and line, not a row dropped from some fits only.
  fs::create_directories(dir + "/neg");
  const std::string negative = threeRunSummary(dir + "/neg", -1.0);
  r = runIn(dir, "analysis/scaling", {negative, "--out", dir + "/s3", "--no-pictures"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"neg/summary.csv", "line 2", "'a'"});
  // The same summary twice: a warning.
  r = runIn(dir, "analysis/scaling", {good, good, "--out", dir + "/s4", "--no-pictures"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expectMentions(r.output, {"warning: 6 rows repeat another row"});
}

TEST(Hostile, SweVsDemRefusesTwoDifferentColumns) {
  const std::string dir = test::tempDir();
  fs::create_directories(dir + "/dem");
  fs::create_directories(dir + "/swe");
  test::writeFile(dir + "/dem/summary.csv", "d_m,release,x_inf_m,h0_m,x0_m\n0.0009,both_walls,0.05,0.028,0.014\n");
  test::writeFile(dir + "/swe/summary.csv", "x_inf_m,h0_m,x0_m\n0.1,0.05,0.014\n");
  auto r = runIn(dir, "analysis/swe_vs_dem", {"--dem", dir + "/dem", "--swe", dir + "/swe", "--out", dir + "/o"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"not the same column", "h0_m"});
  // The same column, but a DEM time series without x_star: an error, not a plot without it.
  test::writeFile(dir + "/swe/summary.csv", "x_inf_m,h0_m,x0_m\n0.1,0.028,0.014\n");
  test::writeFile(dir + "/dem/timeseries.csv", "tau,h_star\n0,1\n");
  r = runIn(dir, "analysis/swe_vs_dem", {"--dem", dir + "/dem", "--swe", dir + "/swe", "--out", dir + "/o"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  expectMentions(r.output, {"timeseries.csv", "x_star"});
}

TEST(Hostile, AColumnBeyondTheMemoryIsRefusedWithItsEstimate) {
  // 1e7 N8 grains: 160 GB by the estimate, beyond any machine of this kind (24 GB). Before, a
  // column beyond the memory crashed inside Box2D's tree allocator.
  ColumnScene s = test::smallColumnScene(10000000, 2.0);
  s.column.grain = gluedKind(8);
  try {
    prepareColumn(s);
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    expectMentions(e.what(), {"[column] grains = 10000000", "MB", "available"});
  }
  EXPECT_NEAR(estimatedMemory_bytes(test::smallColumnScene(1000, 2.0).column), 100e6 + 2.048e6, 1);
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// A time step 34 times the contact-time bound, forced: the run goes unstable within a few dozen
// steps and must exit 3 with the step and the grain, within a 4 GB address space (the measurements
// once binned a runaway position and asked for more than 16 GB).
TEST(Hostile, AnUnstableRunExitsThreeWithinFourGigabytes) {
  const std::string dir = test::tempDir();
  test::writeFile(dir + "/ok.toml", "[column]\ngrains = 60\n[run]\nmax_tau = 1\n[output]\npictures = false\nprogress = false\n");
  ASSERT_EQ(test::runIn(dir, "scenarios/collapse", {dir + "/ok.toml", "--out", dir + "/ok"}).exit_code, 0);
  test::writeFile(dir + "/unstable.toml",
                  "[simulation]\nforce_dt = true\ndt_s = 1e-3\n[column]\ngrains = 60\n[output]\npictures = false\n");
  const std::string log = dir + "/unstable.log";
  const std::string command = "ulimit -v 4194304; exec '" + std::string(GC_BINARY_DIR) + "/scenarios/collapse' '" +
                              dir + "/unstable.toml' --packing '" + dir + "/ok/packing.csv' --out '" + dir +
                              "/unstable' > '" + log + "' 2>&1";
  const int status = std::system(("bash -c \"" + command + "\"").c_str());
  ASSERT_TRUE(WIFEXITED(status)) << test::readFile(log);
  EXPECT_EQ(WEXITSTATUS(status), 3) << test::readFile(log);
  expectMentions(test::readFile(log), {"numerical instability at step", "grain"});
  EXPECT_FALSE(fs::exists(dir + "/unstable/summary.csv"));
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// SIGTERM while a column is being prepared stops it between two settling steps (exit 4, nothing
// left behind), with one thread or with far more threads than cores (once, a preparation with
// --threads 1024 ran on for minutes and ignored the signal). The message says the preparation was
// stopped, so the stop came before the settling ended, not after.
TEST(Hostile, SigtermDuringPreparationStopsBetweenTwoSettlingSteps) {
  const std::string dir = test::tempDir();
  const std::string scene =
      test::writeFile(dir + "/big.toml", "[column]\ngrains = 3000\n[output]\npictures = false\nprogress = false\n");
  for (const char* threads : {"1", "1024"}) {
    const std::string out = dir + "/run_" + threads;
    const auto r = test::runProgram("scenarios/collapse", {scene, "--out", out, "--threads", threads}, 1.0,
                                    dir + "/log.txt", SIGTERM);
    ASSERT_TRUE(r.timed_out) << "the preparation ended within 1 s: make the column larger\n" << r.output;
    EXPECT_EQ(r.exit_code, 4) << threads << " threads: " << r.output;
    expectMentions(r.output, {"stopped by SIGTERM while preparing the column", "the same command prepares it again"});
    EXPECT_FALSE(fs::exists(out + "/summary.csv"));
    EXPECT_FALSE(fs::exists(out + "/packing.csv"));
  }
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// The smaller refusals: ids and seeds as typed, lists without empty items, a resume of a folder
// that is not a stopped run's, summary rows a collapse cannot give, and checkpoints too often.
TEST(Hostile, NumbersAsTypedListsWithoutGapsAndRowsACollapseCanGive) {
  const std::string dir = test::tempDir();
  const std::string study = test::writeFile(dir + "/study.toml", "[column]\ngrains = 40\n[study]\naspect_ratios = [1.0]\n"
                                                                 "friction = [0.5]\ngravity_g0 = [1.0]\n");
  ASSERT_EQ(runIn(dir, "scenarios/gravity_study", {study, "--out", dir + "/s", "--plan"}).exit_code, 0);
  for (const char* id : {" 1", "0x1", "-1", "1e0", "+1"}) {
    const auto r = runIn(dir, "scenarios/gravity_study", {study, "--out", dir + "/s", "--task", id});
    EXPECT_EQ(r.exit_code, 2) << "--task '" << id << "': " << r.output;
    expectMentions(r.output, {"--task", "decimal digits"});
  }
  const std::string column = test::writeFile(dir + "/column.toml", kTinyColumn);
  const auto seed = runIn(dir, "scenarios/collapse", {column, "--out", dir + "/c", "--seed", "-1"});
  EXPECT_EQ(seed.exit_code, 2) << seed.output;
  expectMentions(seed.output, {"--seed", "decimal digits"});
  EXPECT_FALSE(fs::exists(dir + "/c"));

  const std::string shapes = test::writeFile(dir + "/shapes.toml", "[study]\nshapes = \"N3,\"\n");
  const auto list = runIn(dir, "scenarios/shape_study", {shapes, "--out", dir + "/sh", "--plan"});
  EXPECT_EQ(list.exit_code, 2) << list.output;
  expectMentions(list.output, {"shapes", "empty item"});

  const auto resume = runIn(dir, "scenarios/collapse", {"--resume", dir + "/no_such_run"});
  EXPECT_EQ(resume.exit_code, 2) << resume.output;
  expectMentions(resume.output, {"not the folder of a stopped run", "no such folder"});
  EXPECT_FALSE(fs::exists(dir + "/no_such_run")) << "--resume made the folder it was given";

  std::string often_text = kTinyColumn;
  often_text.insert(often_text.find("[run]\n") + 6, "checkpoint_interval_s = 1e-9\n");
  const std::string often = test::writeFile(dir + "/often.toml", often_text);
  const auto checkpoints = runIn(dir, "scenarios/collapse", {often, "--out", dir + "/o"});
  EXPECT_EQ(checkpoints.exit_code, 2) << checkpoints.output;
  expectMentions(checkpoints.output, {"checkpoint_interval_s", "[1, 1e9]"});

  const std::string header = "run,a,h_inf_over_h0,x_star,mu,g_over_g0,shape,at_rest\n";
  struct Row {
    const char *row, *column, *said;
  };
  const Row rows[] = {{"a1,1.5,0.8,1.2,0.5,-1,circle,1", "g_over_g0", "is outside"},
                      {"a1,1.5,1e308,1.2,0.5,1,circle,1", "h_inf_over_h0", "is outside"},
                      {"a1,1.5,0.8,-3,0.5,1,circle,1", "x_star", "is outside"},
                      {"a1,1.5,-0.1,1.2,0.5,1,circle,1", "h_inf_over_h0", "is outside"},
                      {"a1,1.5,0.8,nan,0.5,1,circle,1", "x_star", "not a finite number"},
                      {"a1,inf,0.8,1.2,0.5,1,circle,1", "'a'", "not a finite number"}};
  for (const auto& [row, column_name, said] : rows) {
    const std::string summary = test::writeFile(dir + "/summary.csv", header + row + "\n");
    const auto r = runIn(dir, "analysis/scaling", {summary, "--out", dir + "/fit", "--no-pictures"});
    EXPECT_EQ(r.exit_code, 2) << row << ": " << r.output;
    expectMentions(r.output, {"summary.csv, line 2", column_name, said});
    EXPECT_FALSE(fs::exists(dir + "/fit/fits.csv"));
  }
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// Every executable's --help gives the exit codes, and no option shows CLI11's internals.
TEST(Hostile, EveryHelpGivesTheExitCodes) {
  const std::string dir = test::tempDir();
  for (const char* tool : {"scenarios/collapse", "scenarios/dem", "scenarios/swe", "scenarios/gravity_study",
                           "scenarios/shape_study", "scenarios/liggghts_compare", "scenarios/accuracy_cost",
                           "analysis/scaling", "analysis/swe_vs_dem"}) {
    const auto r = runIn(dir, tool, {"--help"});
    EXPECT_EQ(r.exit_code, 0) << tool << ": " << r.output;
    expectMentions(r.output, {"Exit codes: 0 done", "2 bad input", "3 a numerical instability", "4 stopped by SIGTERM"});
    EXPECT_EQ(r.output.find("{false}"), std::string::npos) << tool << ": " << r.output;
  }
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// A deposit at rest that lost more than 5% of its mass to grains rolling away says so, and names
// the rolling resistance that stops them; with rolling resistance it does not.
TEST(Hostile, AColumnThatLosesItsRollersNamesRollingFriction) {
  const std::string dir = test::tempDir();
  const std::string rollers = test::writeFile(
      dir + "/rollers.toml", "[column]\ngrains = 200\naspect_ratio = 4\n[output]\npictures = false\nprogress = false\n");
  const auto r = runIn(dir, "scenarios/collapse", {rollers, "--out", dir + "/rollers"}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectMentions(r.output, {"deposit at rest", "warning:", "of the mass left the deposit", "rolling_friction"});
  const std::string resisted = test::writeFile(
      dir + "/resisted.toml", "[material]\nrolling_friction = 0.1\n[contact]\nrolling = \"elastic_plastic\"\n"
                              "[column]\ngrains = 200\naspect_ratio = 4\n[output]\npictures = false\nprogress = false\n");
  const auto q = runIn(dir, "scenarios/collapse", {resisted, "--out", dir + "/resisted"}, 300);
  ASSERT_EQ(q.exit_code, 0) << q.output;
  EXPECT_EQ(q.output.find("left the deposit"), std::string::npos) << q.output;
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// Grains too soft for their column's weight are refused before any step, naming the key and the
// modulus that would do: Y = 1e4 Pa on a 1000-grain column went unstable while settling (exit 3,
// "an impact faster than the time step", overlap 0.51 of the radius), where the cause is the
// stiffness against the weight; Y = 2e4 Pa, just above the bound of 1.8e4 Pa, settles and collapses.
TEST(Hostile, GrainsTooSoftForTheirWeightAreRefusedUpFront) {
  const std::string dir = test::tempDir();
  auto scene = [&](const std::string& y) {
    return test::writeFile(dir + "/y" + y + ".toml", "[material]\nyoungs_modulus_Pa = " + y +
                                                         "\n[column]\ngrains = 1000\n[output]\npictures = false\n"
                                                         "progress = false\n");
  };
  for (const char* y : {"1e-308", "1e3", "1e4"}) {
    const auto r = runIn(dir, "scenarios/collapse", {scene(y), "--out", dir + "/soft"});
    EXPECT_EQ(r.exit_code, 2) << y << ": " << r.output;
    expectMentions(r.output, {"[material] youngs_modulus_Pa", "too soft for the column's weight", "at least"});
  }
  const auto ok = runIn(dir, "scenarios/collapse", {scene("2e4"), "--out", dir + "/stiff", "--run-to-tau", "0.5"}, 300);
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// scaling on one run draws what one run can show (its time series), says what it skips (no power
// law through one point) and leaves no .part file: the colour scale of a single value once failed
// in gnuplot ("cb coord of -10 ... log scale") and left three empty .png.part files.
TEST(Hostile, ScalingOnOneRunDrawsItsTimeSeriesAndLeavesNoPartFile) {
  const std::string dir = test::tempDir();
  const std::string column = test::writeFile(
      dir + "/column.toml", "[column]\ngrains = 200\naspect_ratio = 4\n[output]\npictures = false\nprogress = false\n");
  ASSERT_EQ(runIn(dir, "scenarios/collapse", {column, "--out", dir + "/run"}, 300).exit_code, 0);
  const auto r = runIn(dir, "analysis/scaling", {dir + "/run/summary.csv", "--out", dir + "/fit"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning: gnuplot"), std::string::npos) << r.output;
  for (const char* png : {"energy.png", "inertial_number.png", "dh_star.png"})
    EXPECT_TRUE(fs::exists(dir + "/fit/" + png)) << png << "\n" << r.output;
  for (const auto& e : fs::recursive_directory_iterator(dir + "/fit"))
    EXPECT_NE(e.path().extension(), ".part") << e.path();
  expectMentions(r.output, {"not drawn against a", "fewer than 3 points", "h_inf_over_h0"});
  // A run not at rest is left out: nothing to draw, and it says so.
  const std::string tiny = test::writeFile(dir + "/tiny.toml", kTinyColumn);
  ASSERT_EQ(runIn(dir, "scenarios/collapse", {tiny, "--out", dir + "/moving"}).exit_code, 0);
  const auto none = runIn(dir, "analysis/scaling", {dir + "/moving/summary.csv", "--out", dir + "/none"});
  ASSERT_EQ(none.exit_code, 0) << none.output;
  expectMentions(none.output, {"not at rest", "no pictures: no run to draw"});
  EXPECT_EQ(none.output.find("warning: gnuplot"), std::string::npos) << none.output;
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// A run folder whose files' whole paths are longer than the system takes (PATH_MAX, 4096) writes
// every file, pictures included: each is reached from the folder's descriptor by its own name, and
// gnuplot runs inside the folder (once, the first picture's failure ended the run without its
// summary.csv). A picture that cannot be drawn at all is a warning, never the results' loss.
TEST(Hostile, PathsBeyondPathMaxStillGetEveryFile) {
  const std::string base = test::tempDir();
  std::string dir = base;
  // Folders of up to 200 characters, 4058 in all: the force-chain pictures' paths
  // (snapshots/force_chains_tau_0.00.png.part adds 41) are beyond PATH_MAX with its NUL.
  const std::size_t length = 4058;
  while (dir.size() < length) dir += "/" + std::string(std::min<std::size_t>(200, length - dir.size() - 1), 'd');
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) GTEST_SKIP() << "this file system takes no path of " << dir.size() << " characters: " << ec.message();
  const std::string file = test::writeFile(base + "/pictures.toml", kTinyColumn);  // pictures on
  const auto r = runIn(base, "scenarios/collapse", {file, "--out", dir});
  EXPECT_EQ(r.exit_code, 0) << r.output.substr(0, 2000);
  EXPECT_TRUE(fs::exists(dir + "/summary.csv")) << r.output.substr(0, 2000);
  EXPECT_TRUE(fs::exists(dir + "/timeseries.csv"));
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output.substr(0, 2000);
  // fs::exists takes whole paths: the pictures are looked for by name from inside.
  const std::string listing = dir + "/../listing.txt";
  ASSERT_EQ(std::system(("cd '" + dir + "/snapshots' && ls > ../../listing.txt").c_str()), 0);
  const std::string names = test::readFile(listing);
  expectMentions(names, {"force_chains_tau_0.00.png", "grains_final.png", "grains_final.csv"});
  EXPECT_EQ(names.find(".part"), std::string::npos) << names;
  EXPECT_EQ(names.find(".gp.log"), std::string::npos) << names;
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// A frictionless column never comes to rest: at max_tau its "deposit" is the few grains at rest so
// far (h_inf = 0, x* < 0 once). The run says whose numbers those are, and scaling reads the row and
// leaves it out of the fits as not at rest, instead of refusing the study's summary.
TEST(Hostile, AColumnThatNeverComesToRestSaysWhatItsDepositNumbersAre) {
  const std::string dir = test::tempDir();
  const std::string scene = test::writeFile(
      dir + "/frictionless.toml", "[material]\nfriction = 0\n[column]\ngrains = 100\naspect_ratio = 2\n[run]\n"
                                  "max_tau = 10\n[output]\npictures = false\nprogress = false\n");
  const auto r = runIn(dir, "scenarios/collapse", {scene, "--out", dir + "/run"}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectMentions(r.output, {"NOT at rest", "grains at rest so far", "farthest grain"});
  const auto fit = runIn(dir, "analysis/scaling", {dir + "/run/summary.csv", "--out", dir + "/fit", "--no-pictures"});
  EXPECT_EQ(fit.exit_code, 0) << fit.output;
  expectMentions(fit.output, {"left out of the fits: 1 run not at rest"});
}

}  // namespace
}  // namespace gc
