// The scene keys' documentation cannot drift from the readers: every key a reader asks for, found
// by reading every shipped scene with its reader, is named (in backquotes) in the section of
// scenarios/scenes/README.md for its table. A key added to a reader and not to the README fails
// here, and so does a shipped scene the README's list leaves out. ([study] is read by the study executables, not by a library reader: its keys are checked
// by name below.)
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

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

}  // namespace
}  // namespace gc
