// The scene keys' documentation cannot drift from the readers: every key a reader asks for, found
// by reading every shipped scene with its reader, is named (in backquotes) in the section of
// scenarios/scenes/README.md for its table. A key added to a reader and not to the README fails
// here, and so does a shipped scene the README's list leaves out. ([study] is read by the study executables, not by a library reader: its keys are checked
// by name below.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "experiments/column/column_scene.hpp"
#include "experiments/shallow_water/swe_scene.hpp"
#include "scene/engine_scene.hpp"
#include "scene/table_reader.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

namespace fs = std::filesystem;

// The text of the README section whose heading names `[table]` (or `[[table]]`), to the next heading
// of the same or a higher level.
std::string section(const std::string& readme, const std::string& table) {
  for (const std::string& name : {"`[" + table + "]`", "`[[" + table + "]]`"}) {
    std::size_t at = 0;
    while ((at = readme.find(name, at)) != std::string::npos) {
      const std::size_t line = readme.rfind('\n', at) + 1;
      if (readme.compare(line, 2, "##") == 0 || readme.compare(line, 3, "###") == 0) {
        const std::size_t end = readme.find("\n##", at);
        return readme.substr(line, end == std::string::npos ? std::string::npos : end - line);
      }
      at += name.size();
    }
  }
  return "";
}

TEST(SceneKeys, EveryKeyAReaderAsksForIsInTheScenesReadme) {
  const std::string root = GC_SOURCE_DIR;
  int read = 0;
  for (const auto& e : fs::directory_iterator(root + "/scenarios/scenes")) {
    if (e.path().extension() != ".toml") continue;
    const std::string file = e.path().string(), text = test::readFile(file);
    // Each scene through the reader of the executable it is for; [study] tables are the studies'.
    try {
      if (text.find("[swe]") != std::string::npos) {
        swe::loadSweScene(file);
      } else if (text.find("[[grain]]") != std::string::npos) {
        loadEngineScene(file);
      } else {
        TableReader r = TableReader::open(file);
        readColumnScene(r);
      }
      ++read;
    } catch (const SceneError& error) {
      ADD_FAILURE() << "a shipped scene does not load: " << error.what();
    }
  }
  ASSERT_GT(read, 20);
  for (const auto& e : fs::directory_iterator(root + "/scenarios/scenes"))
    if (e.path().extension() == ".toml") {
      EXPECT_NE(test::readFile(root + "/scenarios/scenes/README.md").find("`" + e.path().filename().string() + "`"),
                std::string::npos)
          << e.path().filename() << " is shipped but not listed in scenarios/scenes/README.md";
    }
  const std::string readme = test::readFile(root + "/scenarios/scenes/README.md");
  const auto asked = keysAskedFor();
  ASSERT_GT(asked.size(), 50u);
  for (const auto& [table, key] : asked) {
    if (table.empty()) continue;  // the top level holds only tables
    const std::string text = section(readme, table);
    ASSERT_FALSE(text.empty()) << "scenarios/scenes/README.md has no section for [" << table << "]";
    EXPECT_NE(text.find("`" + key + "`"), std::string::npos)
        << "[" << table << "] " << key << " is read but not documented in its README section";
  }
  for (const char* key : {"aspect_ratios", "friction", "gravity_g0", "packings", "shapes"})
    EXPECT_NE(section(readme, "study").find(std::string("`") + key + "`"), std::string::npos) << key;
}

// The README's row "| `key` | default | range | meaning |" of a key in the section of its table.
struct ReadmeRow {
  bool found = false;
  std::string default_cell, range_cell;
};

ReadmeRow readmeRow(const std::string& readme, const std::string& table, const std::string& key) {
  const std::string text = section(readme, table);
  const std::size_t at = text.find("| `" + key + "` |");
  if (at == std::string::npos) return {};
  const std::size_t end = text.find('\n', at);
  std::vector<std::string> cells;
  std::size_t from = at + 1;
  for (std::size_t bar; (bar = text.find('|', from)) != std::string::npos && bar < end; from = bar + 1)
    cells.push_back(text.substr(from, bar - from));
  auto trim = [](std::string c) {
    std::string out;
    for (char ch : c)
      if (ch != '`') out += ch;
    const std::size_t a = out.find_first_not_of(' '), b = out.find_last_not_of(' ');
    return a == std::string::npos ? std::string() : out.substr(a, b - a + 1);
  };
  if (cells.size() < 3) return {};
  return {true, trim(cells[1]), trim(cells[2])};
}

// A number the whole of `text` spells ("0.9e-3", "1000", "inf"), or false.
bool parseNumber(const std::string& text, double& v) {
  if (text == "inf") return v = 1e300, true;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

// The range a README cell gives: "> 0", ">= 0", or an interval "[lo, hi)" at its start; false for
// other forms (the integer "1 ... 1e7", words).
bool parseRange(const std::string& cell, Range& r) {
  if (cell == "> 0") return r = Range::positive(), true;
  if (cell == ">= 0") return r = Range::nonNegative(), true;
  if (cell.empty() || (cell[0] != '[' && cell[0] != '(')) return false;
  const std::size_t comma = cell.find(','), close = cell.find_first_of("])", comma);
  if (comma == std::string::npos || close == std::string::npos) return false;
  double lo, hi;
  if (!parseNumber(cell.substr(1, comma - 1), lo) || !parseNumber(cell.substr(comma + 2, close - comma - 2), hi))
    return false;
  r = {lo, hi, cell[0] == '(', cell[close] == ')'};
  return true;
}

// The defaults and ranges the README's tables give are those the readers declare: each key read
// from scenes that leave it out (so that the reader resolves its default), its README row's default
// and range compared with the declaration wherever the row spells them as a number, a choice, a
// flag or an interval.
TEST(SceneKeys, TheReadmesDefaultsAndRangesAreTheReaders) {
  const std::string root = GC_SOURCE_DIR;
  const std::string readme = test::readFile(root + "/scenarios/scenes/README.md");
  const std::string dir = test::tempDir();
  // Scenes that leave every key to its default but the one that makes a reader ask for others.
  const std::vector<std::pair<std::string, std::string>> scenes = {
      {"", ""},
      {"shape", "[column]\nshape = \"capsule\"\n"},
      {"shape", "[column]\nshape = \"glued\"\n"},
      {"shape", "[column]\nshape = \"polygon\"\n"},
      {"preparation", "[column]\npreparation = \"random\"\n"},
      {"freeze_resting", "[simulation]\nfreeze_resting = true\n"},
  };
  int defaults = 0, ranges = 0;
  std::set<std::pair<std::string, std::string>> seen;
  for (const auto& [given, text] : scenes) {
    KeyRecord record;
    loadColumnScene(test::writeFile(dir + "/scene.toml", text));
    for (const KeyDeclaration& k : record.keys()) {
      if (k.key == given || !seen.insert({k.table, k.key}).second) continue;
      const ReadmeRow row = readmeRow(readme, k.table, k.key);
      ASSERT_TRUE(row.found) << "[" << k.table << "] " << k.key << " has no row in its README section";
      const std::string name = "[" + k.table + "] " + k.key + " (README: default " + row.default_cell + ", range " +
                               row.range_cell + ")";
      double v;
      if (k.kind == KeyDeclaration::Kind::Number || k.kind == KeyDeclaration::Kind::Integer) {
        if (parseNumber(row.default_cell, v)) {
          EXPECT_NEAR(v, k.number, 1e-12 * std::fabs(k.number)) << name << ": the reader's default is " << k.value_toml;
          ++defaults;
        }
      } else if (k.kind == KeyDeclaration::Kind::Flag || k.kind == KeyDeclaration::Kind::Choice) {
        EXPECT_EQ(row.default_cell, k.value_toml) << name;
        ++defaults;
      }
      Range r;
      if (k.kind == KeyDeclaration::Kind::Number && parseRange(row.range_cell, r)) {
        EXPECT_TRUE(r.lo == k.range.lo && r.lo_open == k.range.lo_open &&
                    (r.hi == k.range.hi || (r.hi >= 1e300 && k.range.hi >= 1e300)) &&
                    (r.hi_open == k.range.hi_open || k.range.hi >= 1e300))
            << name << ": the reader allows " << k.range.text();
        ++ranges;
      }
      if (k.kind == KeyDeclaration::Kind::Choice) {
        for (const std::string& a : k.allowed) {
          EXPECT_NE(row.range_cell.find("\"" + a + "\""), std::string::npos) << name << ": the reader allows \"" << a << "\"";
        }
      }
    }
  }
  EXPECT_GE(defaults, 40) << "defaults compared";
  std::printf("defaults compared: %d, ranges compared: %d\n", defaults, ranges);
  EXPECT_GE(ranges, 25) << "ranges compared";
}

}  // namespace
}  // namespace gc
