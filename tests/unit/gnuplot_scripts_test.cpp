// The .gp script kept beside a picture names its data relative to its own folder, so a run folder
// copied elsewhere replots as it is (cd there; gnuplot NAME.gp); a hostile folder name stays a
// string (gnuplotString).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "output/child_process.hpp"
#include "output/figures.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;

TEST(GnuplotScripts, ACopiedFolderReplotsFromItsOwnScript) {
  if (findOnPath("gnuplot").empty()) GTEST_SKIP() << "gnuplot-nox is not installed";
  const std::string base = test::tempDir();
  const std::string dir = base + "/run's folder";  // a quote in the name, as a user might give
  fs::create_directories(dir);
  test::writeFile(dir + "/data.csv", "x,y\n0,0\n1,1\n2,4\n");
  ASSERT_TRUE(runGnuplot(dir + "/plot.png", "set datafile separator ','\nplot " + gnuplotString(dir + "/data.csv") +
                                                " using 1:2 skip 1 with lines title 'y'\n"));
  ASSERT_TRUE(fs::exists(dir + "/plot.png"));
  const std::string script = test::readFile(dir + "/plot.gp");
  EXPECT_EQ(script.find(base), std::string::npos) << script;
  EXPECT_NE(script.find("'data.csv'"), std::string::npos) << script;
  EXPECT_NE(script.find("set output 'plot.png'"), std::string::npos) << script;
  // Copied elsewhere and replotted there.
  const std::string copy = base + "/copied";
  fs::copy(dir, copy, fs::copy_options::recursive);
  fs::remove(copy + "/plot.png");
  EXPECT_EQ(runChildProcess({{"gnuplot", "plot.gp"}, copy, "", ""}), 0);
  EXPECT_TRUE(fs::exists(copy + "/plot.png"));
}

// A study's plot folder names the runs' time series beside it: from the folder, so that the study's
// tree copied elsewhere replots from its scripts.
TEST(GnuplotScripts, AStudyTreeCopiedElsewhereReplotsItsTimeSeries) {
  if (findOnPath("gnuplot").empty()) GTEST_SKIP() << "gnuplot-nox is not installed";
  const std::string base = test::tempDir();
  const std::string study = base + "/study";
  fs::create_directories(study + "/runs/a2");
  fs::create_directories(study + "/scaling");
  test::writeFile(study + "/runs/a2/timeseries.csv", "tau,Ek_star\n0,0\n1,0.2\n2,0.01\n");
  ASSERT_TRUE(runGnuplot(study + "/scaling/energy.png", "set datafile separator ','\nplot " +
                                                             gnuplotString(study + "/runs/a2/timeseries.csv") +
                                                             " using 1:2 skip 1 with lines title 'Ek'\n"));
  const std::string script = test::readFile(study + "/scaling/energy.gp");
  EXPECT_EQ(script.find(base), std::string::npos) << script;
  EXPECT_NE(script.find("'../runs/a2/timeseries.csv'"), std::string::npos) << script;
  const std::string copy = base + "/elsewhere";
  fs::copy(study, copy, fs::copy_options::recursive);
  fs::remove_all(study);
  fs::remove(copy + "/scaling/energy.png");
  EXPECT_EQ(runChildProcess({{"gnuplot", "energy.gp"}, copy + "/scaling", "", ""}), 0);
  EXPECT_TRUE(fs::exists(copy + "/scaling/energy.png"));
}

}  // namespace
}  // namespace gc
