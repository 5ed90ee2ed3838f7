// A CSV file appears under its name only once complete.
#include <gtest/gtest.h>

#include <filesystem>

#include "output/csv_writer.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

TEST(CsvWriter, FileAppearsOnlyOnCommitAndRoundTripsDoubles) {
  const std::string path = test::tempDir() + "/out.csv";
  {
    CsvWriter w(path, {"a", "b", "c"});
    w << 0.1 << 3 << "x,y";
    w.endRow();
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(std::filesystem::exists(path + ".part"));
    w.commit();
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
  const std::string text = test::readFile(path);
  EXPECT_EQ(text, "a,b,c\n0.10000000000000001,3,\"x,y\"\n");
  EXPECT_EQ(std::stod("0.10000000000000001"), 0.1);
}

TEST(CsvWriter, AnAbandonedRunLeavesOnlyThePartFile) {
  const std::string path = test::tempDir() + "/out.csv";
  {
    CsvWriter w(path, {"a"});
    w << 1.0;
    w.endRow();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::exists(path + ".part"));
}

TEST(CsvWriter, ARowOfTheWrongWidthIsAnError) {
  CsvWriter w(test::tempDir() + "/out.csv", {"a", "b"});
  w << 1.0;
  EXPECT_THROW(w.endRow(), std::logic_error);
}

}  // namespace
}  // namespace gc
