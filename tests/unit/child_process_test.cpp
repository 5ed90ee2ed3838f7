// Starting programs without a shell: exit statuses, the folder, output files, PATH look-up.
#include <gtest/gtest.h>

#include "output/child_process.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

TEST(ChildProcess, ReportsExitStatusRunsInItsFolderAndWritesItsOutput) {
  const std::string dir = test::tempDir();
  EXPECT_EQ(runChildProcess({{"true"}, "", "", ""}), 0);
  EXPECT_EQ(runChildProcess({{"false"}, "", "", ""}), 1);
  EXPECT_EQ(runChildProcess({{"no-such-program-gc"}, "", "", ""}), -1);
  // pwd prints the folder it runs in; a name with a space and a ';' stays one argument.
  EXPECT_EQ(runChildProcess({{"pwd"}, dir, dir + "/out.txt", ""}), 0);
  EXPECT_EQ(test::readFile(dir + "/out.txt"), dir + "\n");
  EXPECT_EQ(runChildProcess({{"touch", "a b; rm -rf x"}, dir, "", ""}), 0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/a b; rm -rf x"));
}

TEST(ChildProcess, FindsProgramsOnPathOnly) {
  EXPECT_FALSE(findOnPath("sh").empty());
  EXPECT_EQ(findOnPath("no-such-program-gc"), "");
  EXPECT_EQ(findOnPath(""), "");
}

}  // namespace
}  // namespace gc
