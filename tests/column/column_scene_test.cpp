// The shipped column scenes load, and the [run] keys of the rest criteria that the deposit's rest
// test replaced are refused by name (a scene written for them must not silently run another test).
#include <gtest/gtest.h>

#include "experiments/column/column_scene.hpp"
#include "scene/table_reader.hpp"
#include "support/expect_mentions.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

const std::string kScenes = std::string(GC_SOURCE_DIR) + "/scenarios/scenes/";

TEST(ColumnScene, ShippedCollapseScenesLoad) {
  for (const char* name : {"default_column.toml", "column_5000.toml", "rollers_a2.toml", "rollers_a6.toml"}) {
    EXPECT_NO_THROW(loadColumnScene(kScenes + name)) << name;
  }
  const ColumnScene s = loadColumnScene(kScenes + "rollers_a6.toml");
  EXPECT_EQ(s.column.grains, 2000);
  EXPECT_DOUBLE_EQ(s.column.half_width_m, 0.0114);
  EXPECT_DOUBLE_EQ(s.run.max_tau, 30) << "the default, twice the latest end measured";
}

TEST(ColumnScene, StudyScenesHoldAColumnAndAStudy) {
  for (const char* name : {"rollers_study.toml", "rollers_study_gravity.toml", "gravity_study_quick.toml"}) {
    TableReader r = TableReader::open(kScenes + name);
    EXPECT_NO_THROW(readColumnScene(r)) << name;
    TableReader study = r.table("study");
    EXPECT_FALSE(study.numbers("gravity_g0", {}, Range::positive()).empty()) << name;
  }
}

TEST(ColumnScene, TheOldRestKeysAreRefusedByName) {
  for (const char* key : {"rest_energy = 1e-6", "rest_duration_tau = 0.5", "rest_shape_window_tau = 1.0"}) {
    const std::string file = test::writeFile(test::tempDir() + "/old.toml", std::string("[run]\n") + key + "\n");
    try {
      loadColumnScene(file);
      ADD_FAILURE() << key << " was accepted";
    } catch (const SceneError& e) {
      const std::string name = std::string(key).substr(0, std::string(key).find(' '));
      test::expectMentions(e.what(), {"old.toml", name.c_str()});
    }
  }
  const std::string file = test::writeFile(test::tempDir() + "/range.toml", "[run]\nrest_moving_fraction = 1.5\n");
  try {
    loadColumnScene(file);
    ADD_FAILURE() << "rest_moving_fraction = 1.5 was accepted";
  } catch (const SceneError& e) {
    test::expectMentions(e.what(), {"range.toml", "rest_moving_fraction", "[0, 1]"});
  }
}

}  // namespace
}  // namespace gc
