// The shipped column scenes load, the [run] keys of the rest criteria that the deposit's rest
// test replaced are refused by name (a scene written for them must not silently run another test),
// and the shape keys are read from the families' own declarations.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "engine/grain_kind.hpp"
#include "experiments/column/column_scene.hpp"
#include "scene/table_reader.hpp"
#include "support/expect_mentions.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

const std::string kScenes = std::string(GC_SOURCE_DIR) + "/scenarios/scenes/";

TEST(ColumnScene, ShippedCollapseScenesLoad) {
  for (const char* name : {"default_column.toml", "column_5000.toml", "column_100000.toml", "rollers_a2.toml", "rollers_a6.toml"}) {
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

// The shape keys are the families' declarations (kindScenes): every shape value loads with its own
// keys at their defaults and at a value inside their range, and refuses a key of another shape by
// name, with the shapes it belongs to and the keys this shape takes.
TEST(ColumnScene, ShapeKeysComeFromTheFamiliesDeclarations) {
  int refused = 0;
  std::set<std::string> shapes;
  for (const KindScene& k : kindScenes()) {
    shapes.insert(k.shape);
    const std::string head = std::string("[column]\nshape = \"") + k.shape + "\"\n";
    const ColumnScene defaults = loadColumnScene(test::writeFile(test::tempDir() + "/shape.toml", head));
    EXPECT_EQ(defaults.column.grain.family(), k.family) << k.shape;
    std::string set;
    for (const KindParameter& p : k.parameters) {
      // Halfway between the default and the upper bound, whole for an integer.
      const double v = p.whole ? std::floor(0.5 * (p.default_value + p.hi)) : 0.5 * (p.default_value + p.hi);
      set += std::string(p.key) + " = " + (p.whole ? std::to_string(static_cast<long long>(v)) : std::to_string(v)) + "\n";
    }
    const ColumnScene chosen = loadColumnScene(test::writeFile(test::tempDir() + "/shape.toml", head + set));
    for (std::size_t i = 0; i < k.parameters.size(); ++i)
      EXPECT_NE(chosen.column.grain.parameter(static_cast<int>(i)), defaults.column.grain.parameter(static_cast<int>(i)))
          << k.shape << " " << k.parameters[i].key << " was not read";
    for (const KindScene& other : kindScenes())
      for (const KindParameter& p : other.parameters) {
        bool own = false;
        for (const KindParameter& q : k.parameters) own = own || std::string(q.key) == p.key;
        if (own) continue;
        const std::string file = test::writeFile(test::tempDir() + "/foreign.toml", head + p.key + " = " +
                                                 std::to_string(static_cast<long long>(p.default_value)) + "\n");
        try {
          loadColumnScene(file);
          ADD_FAILURE() << p.key << " was accepted with shape = " << k.shape;
        } catch (const SceneError& e) {
          ++refused;
          test::expectMentions(e.what(), {"foreign.toml", p.key, k.shape, other.shape});
        }
      }
  }
  for (const char* shape : {"circle", "glued", "capsule", "polygon", "rectangle", "rounded_polygon", "rounded_rectangle"})
    EXPECT_TRUE(shapes.count(shape)) << shape;
  EXPECT_GE(refused, 2 * static_cast<int>(shapes.size()));
}

}  // namespace
}  // namespace gc
