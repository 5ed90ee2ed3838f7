// Bad CSV files give an error naming the file, the line and the column.
#include <gtest/gtest.h>

#include "csv_columns.hpp"
#include "summary_table.hpp"
#include "support/expect_mentions.hpp"
#include "support/temp_files.hpp"

namespace gc::analysis {
namespace {

std::string errorOf(const std::string& text) {
  const std::string path = test::writeFile(test::tempDir() + "/summary.csv", text);
  try {
    readSummaries({path});
  } catch (const CsvError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader = "a,h_inf_over_h0,h_inf_over_x0,x_star,mu,g_over_g0,shape\n";

using test::expectMentions;

TEST(CsvColumns, AGoodFileReads) {
  const std::string path = test::writeFile(test::tempDir() + "/summary.csv",
                                           std::string(kHeader) + "2.0,0.4,0.8,3.1,0.5,1,circle\n");
  const auto runs = readSummaries({path});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].x_star, 3.1);
  EXPECT_EQ(runs[0].shape, "circle");
}

TEST(CsvColumns, MissingColumnIsNamed) {
  expectMentions(errorOf("a,h_inf_over_h0,h_inf_over_x0,mu,g_over_g0,shape\n2,0.4,0.8,0.5,1,circle\n"),
                 {"summary.csv", "x_star"});
}

TEST(CsvColumns, TextInANumberNamesLineAndColumn) {
  expectMentions(errorOf(std::string(kHeader) + "2.0,0.4,0.8,3.1,0.5,1,circle\n2.0,abc,0.8,3.1,0.5,1,circle\n"),
                 {"summary.csv", "line 3", "h_inf_over_h0", "abc"});
}

TEST(CsvColumns, NaNIsRefused) {
  expectMentions(errorOf(std::string(kHeader) + "2.0,0.4,0.8,nan,0.5,1,circle\n"), {"line 2", "x_star", "nan"});
}

TEST(CsvColumns, EmptyFileIsRefused) {
  expectMentions(errorOf(""), {"summary.csv"});
  expectMentions(errorOf(kHeader), {"summary.csv", "no data rows"});
}

TEST(CsvColumns, HeightOverX0DerivesFromHeightOverH0AndBack) {
  // a = h0 / x0, so h_inf/x0 = h_inf/h0 * a: a summary with one of the two is enough.
  const std::string dir = test::tempDir();
  const std::string only_h0 =
      test::writeFile(dir + "/h0.csv", "a,h_inf_over_h0,x_star,mu,g_over_g0,shape\n2.5,0.4,3.1,0.5,1,circle\n");
  auto runs = readSummaries({only_h0});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_DOUBLE_EQ(runs[0].h_inf_over_x0, 1.0);
  const std::string only_x0 =
      test::writeFile(dir + "/x0.csv", "a,h_inf_over_x0,x_star,mu,g_over_g0,shape\n2.5,1.0,3.1,0.5,1,circle\n");
  runs = readSummaries({only_x0});
  EXPECT_DOUBLE_EQ(runs[0].h_inf_over_h0, 0.4);
  const std::string neither = test::writeFile(dir + "/none.csv", "a,x_star,mu,g_over_g0,shape\n2.5,3.1,0.5,1,circle\n");
  EXPECT_THROW(readSummaries({neither}), CsvError);
}

}  // namespace
}  // namespace gc::analysis
