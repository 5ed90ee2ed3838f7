// The documentation held against the code: the data dictionary of docs/outputs.md lists exactly the
// columns of src/output/output_schema.hpp in their order, and every relative link of README.md,
// CHANGELOG.md and docs/ points to a file that exists.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "output/output_schema.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;

const std::string kRoot = GC_SOURCE_DIR;

// The column names of the table under the heading that starts with `heading`.
std::vector<std::string> dictionaryColumns(const std::string& page, const std::string& heading) {
  const std::size_t at = page.find(heading);
  if (at == std::string::npos) return {};
  const std::size_t end = page.find("\n#", at + heading.size());
  const std::string section = page.substr(at, end == std::string::npos ? std::string::npos : end - at);
  std::vector<std::string> names;
  const std::regex row(R"(\n\| `([^`]+)` \|)");
  for (std::sregex_iterator it(section.begin(), section.end(), row), stop; it != stop; ++it) names.push_back((*it)[1]);
  return names;
}

TEST(Docs, TheDataDictionaryListsEveryColumnOfTheSchema) {
  const std::string page = test::readFile(kRoot + "/docs/outputs.md");
  EXPECT_EQ(dictionaryColumns(page, "### `summary.csv`"), schema::summaryColumns());
  EXPECT_EQ(dictionaryColumns(page, "### `timeseries.csv`"), schema::timeSeriesColumns());
  EXPECT_EQ(dictionaryColumns(page, "### `snapshots/grains_*.csv`"), schema::snapshotColumns());
}

TEST(Docs, EveryRelativeLinkPointsToAFileThatExists) {
  std::vector<fs::path> pages = {kRoot + "/README.md", kRoot + "/CHANGELOG.md", kRoot + "/data/results/README.md"};
  for (const auto& e : fs::directory_iterator(kRoot + "/docs"))
    if (e.path().extension() == ".md") pages.push_back(e.path());
  ASSERT_GT(pages.size(), 10u);
  const std::regex link(R"(\]\(([^)\s]+)\))");
  int checked = 0;
  for (const fs::path& page : pages) {
    const std::string text = test::readFile(page.string());
    ASSERT_FALSE(text.empty()) << page;
    for (std::sregex_iterator it(text.begin(), text.end(), link), stop; it != stop; ++it) {
      std::string target = (*it)[1];
      if (target.rfind("http", 0) == 0 || target.rfind("mailto:", 0) == 0 || target[0] == '#') continue;
      target = target.substr(0, target.find('#'));
      ++checked;
      EXPECT_TRUE(fs::exists(page.parent_path() / target)) << page.filename() << " links to " << target;
    }
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
}  // namespace gc
