// A study resumes: finished runs are skipped, the others run, and the summary collects them all.
// Also: an output folder that cannot be written is refused before anything runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "experiments/study/study.hpp"
#include "experiments/run_directory.hpp"
#include "output/output_folder.hpp"
#include "support/summary_rows.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;

TEST(Study, AnInterruptedStudyResumesWithoutRedoingFinishedRuns) {
  const std::string dir = test::tempDir();
  const ColumnScene base = loadColumnScene(test::writeFile(
      dir + "/s.toml", "[column]\ngrains = 60\naspect_ratio = 1.0\n[run]\nsnapshot_tau = []\nmax_tau = 6\n"
                       "[output]\npictures = false\nprogress = false\n"));
  StudyColumn c{"a1.00", base, dir + "/study/packings/a1.00.csv"};
  std::vector<StudyRun> runs;
  for (double mu : {0.5, 0.9}) {
    StudyRun r{mu < 0.7 ? "mu0.50" : "mu0.90", base, c.packing_path};
    r.scene.engine.world.grain.friction = mu;
    runs.push_back(r);
  }
  const StudyReport first = runStudy({c}, runs, dir + "/study", 2, false);
  EXPECT_EQ(first.prepared, 1);
  EXPECT_EQ(first.ran, 2);
  EXPECT_EQ(first.failed, 0);
  const std::string kept = dir + "/study/runs/mu0.50/summary.csv";
  const auto stamp = fs::last_write_time(kept);
  const std::string summary = test::readFile(first.summary_csv);

  // Interrupt: the second run never finished (its summary is missing).
  fs::remove(dir + "/study/runs/mu0.90/summary.csv");
  const StudyReport second = runStudy({c}, runs, dir + "/study", 2, false);
  EXPECT_EQ(second.prepared, 0) << "the packing is reused";
  EXPECT_EQ(second.columns_reused, 1);
  EXPECT_EQ(second.skipped, 1);
  EXPECT_EQ(second.ran, 1);
  EXPECT_EQ(fs::last_write_time(kept), stamp) << "a finished run was redone";
  EXPECT_EQ(test::withoutTimings(test::readFile(second.summary_csv)), test::withoutTimings(summary))
      << "same packing, same physics: same rows";
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 3) << "header and one row per run";
}

TEST(RunDirectory, AFolderThatCannotBeWrittenIsRefused) {
  const std::string file = test::writeFile(test::tempDir() + "/not_a_folder", "x");
  try {
    OutputFolder folder(file + "/out", "collapse", FolderUse::Fresh);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file + "/out"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gc
