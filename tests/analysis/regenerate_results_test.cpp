// data/results/regenerate.sh makes the kept derived tables again from the kept summaries: the
// tables of a few folders, remade by this build, equal the kept ones (every number to 1e-9 of its
// size, every word exactly), so that a kept table never drifts from the summary it is made of.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "output/csv_reader.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;

bool number(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// "" when the two CSV files hold the same table (numbers to 1e-9 relative); else the first
// difference.
std::string tableDifference(const std::string& made, const std::string& kept) {
  std::ifstream a(made), b(kept);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
    if (!ga && !gb) return "";
    if (ga != gb) return "line " + std::to_string(line) + ": one file ends before the other";
    const auto ca = csvLineFields(la), cb = csvLineFields(lb);
    if (ca.size() != cb.size()) return "line " + std::to_string(line) + ": other number of columns";
    for (std::size_t i = 0; i < ca.size(); ++i) {
      double x = 0, y = 0;
      const bool same = number(ca[i], &x) && number(cb[i], &y)
                            ? std::fabs(x - y) <= 1e-9 * std::max(1.0, std::fabs(y)) || (std::isnan(x) && std::isnan(y))
                            : ca[i] == cb[i];
      if (!same) return "line " + std::to_string(line) + ", column " + std::to_string(i + 1) + ": '" + ca[i] +
                        "' made, '" + cb[i] + "' kept";
    }
  }
}

TEST(RegenerateResults, TheKeptTablesOfFiveFoldersAndThePagesTablesAreWhatTheScriptMakes) {
  const std::string out = test::tempDir() + "/regenerated";
  const std::string source = GC_SOURCE_DIR;
  const std::vector<std::string> folders = {"friction_g0", "gravity_grid_n5000", "shapes", "packings_random",
                                            "g_dependence"};
  std::string command = "GC_SCALING='" + std::string(GC_BINARY_DIR) + "/analysis/scaling' bash '" + source +
                        "/data/results/regenerate.sh' '" + out + "' --no-pictures";
  for (const std::string& f : folders) command += " " + f;
  command += " > '" + out + ".log' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << test::readFile(out + ".log");
  for (const std::string& folder : folders) {
    int compared = 0;
    for (const auto& entry : fs::directory_iterator(out + "/" + folder)) {
      if (!entry.is_regular_file()) continue;
      const std::string name = entry.path().filename().string();
      const std::string kept = source + "/data/results/" + folder + "/" + name;
      ASSERT_TRUE(fs::exists(kept)) << folder << "/" << name << " is made but not kept: run "
                                    << "`bash data/results/regenerate.sh OUT --install`";
      if (entry.path().extension() == ".csv")
        EXPECT_EQ(tableDifference(entry.path().string(), kept), "") << folder << "/" << name;
      else
        EXPECT_EQ(test::readFile(entry.path().string()), test::readFile(kept)) << folder << "/" << name;
      ++compared;
    }
    EXPECT_GT(compared, 0) << folder;
  }
  // Every table of README.md, docs/ and data/results/README.md between a pair of the script's markers is the one it writes
  // from the kept tables (data/results/tables/NAME.csv names their rows).
  int blocks = 0;
  std::vector<std::string> pages = {source + "/README.md", source + "/data/results/README.md"};
  for (const auto& e : fs::directory_iterator(source + "/docs"))
    if (e.path().extension() == ".md") pages.push_back(e.path().string());
  for (const auto& made : fs::directory_iterator(out + "/tables")) {
    const std::string name = made.path().stem().string();
    const std::string begin = "<!-- table " + name + ": data/results/regenerate.sh writes it -->\n";
    const std::string end = "<!-- end of table " + name + " -->";
    int found = 0;
    for (const std::string& page : pages) {
      const std::string text = test::readFile(page);
      const std::size_t from = text.find(begin), to = text.find(end);
      if (from == std::string::npos) continue;
      ASSERT_NE(to, std::string::npos) << page << ": table " << name << " has no end marker";
      EXPECT_EQ(text.substr(from + begin.size(), to - from - begin.size()), test::readFile(out + "/tables/" + name + ".md"))
          << page << "'s table " << name << " is not the kept tables': run `bash data/results/regenerate.sh OUT --install`";
      ++found;
    }
    EXPECT_EQ(found, 1) << "the table " << name << " stands on one page";
    blocks += found;
  }
  EXPECT_GE(blocks, 8);
}

}  // namespace
}  // namespace gc
