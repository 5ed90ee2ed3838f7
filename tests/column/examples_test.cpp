// The README's "your own column in five minutes", as a newcomer follows it: copy
// examples/first_column.toml, change the four lines it marks, run collapse, open the files. The
// study examples load as the scenes they say they are.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "experiments/column/column_scene.hpp"
#include "support/run_program.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;

const std::string kRoot = GC_SOURCE_DIR;

std::string setKey(const std::string& text, const std::string& key, const std::string& value) {
  const std::regex line("\\n" + key + " = [^\\n#]*");
  EXPECT_TRUE(std::regex_search(text, line)) << key << " is not a line of the example";
  return std::regex_replace(text, line, "\n" + key + " = " + value + " ", std::regex_constants::format_first_only);
}

TEST(Examples, YourOwnColumnInFiveMinutes) {
  const std::string dir = test::tempDir();
  std::string text = test::readFile(kRoot + "/examples/first_column.toml");
  // The four lines the README says to edit (a small column, so that the test is quick).
  text = setKey(text, "grains", "60");
  text = setKey(text, "aspect_ratio", "1.5");
  text = setKey(text, "friction", "0.7");
  text = setKey(text, "gravity_g0", "0.5");
  const std::string scene = test::writeFile(dir + "/my_column.toml", text);
  const auto r = test::runIn(dir, "scenarios/collapse", {scene, "--out", dir + "/out/my_column"}, 300);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"summary.csv", "timeseries.csv", "packing.csv", "manifest.txt", "snapshots/grains_final.csv",
                        "snapshots/grains_tau_0.60.csv"})
    EXPECT_TRUE(fs::exists(dir + "/out/my_column/" + f)) << f;
  const ColumnScene s = loadColumnScene(scene);
  EXPECT_EQ(s.column.grains, 60);
  EXPECT_DOUBLE_EQ(s.engine.world.grain.friction, 0.7);
  EXPECT_DOUBLE_EQ(s.engine.gravity_g0(), 0.5);
}

TEST(Examples, TheStudyExamplesPlanTheRunsTheySay) {
  const std::string dir = test::tempDir();
  auto r = test::runIn(dir, "scenarios/gravity_study", {kRoot + "/examples/gravity_sweep.toml", "--out", dir + "/g", "--plan"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 collapses"), std::string::npos) << r.output;
  r = test::runIn(dir, "scenarios/shape_study", {kRoot + "/examples/circles_and_capsules.toml", "--out", dir + "/s", "--plan"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("3 collapses"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace gc
