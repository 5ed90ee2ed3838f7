// A CSV file appears under its name only once complete.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>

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
  EXPECT_EQ(text, "a,b,c\n0.1,3,\"x,y\"\n") << "the shortest form that reads back";
}

TEST(CsvWriter, NumbersReadBackBitForBit) {
  const std::string path = test::tempDir() + "/numbers.csv";
  std::mt19937_64 rng(5);
  std::vector<double> values = {0.1, 1.0 / 3, 1e-300, 5e-324, 1.7976931348623157e308, -0.0, 2.0 / 3 * 1e-7, 9.81};
  for (int i = 0; i < 2000; ++i) {
    double v;
    std::uint64_t bits = rng();
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  CsvWriter w(path, {"v"});
  for (double v : values) {
    w << v;
    w.endRow();
  }
  w.commit();
  std::istringstream in(test::readFile(path));
  std::string line;
  std::getline(in, line);
  for (double v : values) {
    ASSERT_TRUE(std::getline(in, line));
    const double back = std::strtod(line.c_str(), nullptr);
    ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << line;
    EXPECT_LE(line.size(), 24u) << "shortest form";
  }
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
