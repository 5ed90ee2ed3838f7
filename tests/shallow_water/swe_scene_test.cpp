// Bad shallow-water scenes are refused with the file, the key and the allowed range.
#include <gtest/gtest.h>

#include "scene/table_reader.hpp"
#include "experiments/shallow_water/swe_scene.hpp"
#include "support/expect_mentions.hpp"
#include "support/temp_files.hpp"

namespace gc::swe {
namespace {

std::string errorOf(const std::string& text) {
  try {
    loadSweScene(test::writeFile(test::tempDir() + "/swe.toml", text));
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SweScene, BadValuesAreRefused) {
  test::expectMentions(errorOf("[swe]\nh0_m = 0\n"), {"swe.toml", "[swe] h0_m", "(0, inf)"});
  test::expectMentions(errorOf("[swe]\nx0_m = -0.01\n"), {"[swe] x0_m", "(0, inf)"});
  test::expectMentions(errorOf("[swe]\nmu = -0.1\n"), {"[swe] mu", "[0, inf)"});
  test::expectMentions(errorOf("[swe]\nK = 0\n"), {"[swe] K", "(0, inf)"});
  test::expectMentions(errorOf("[swe]\ncells_per_x0 = 4\n"), {"[swe] cells_per_x0", "too coarse", "[10, inf)"});
  test::expectMentions(errorOf("[swe]\nmu = 0\n"), {"[swe] mu", "never stop"});
  test::expectMentions(errorOf("[swe]\nh0 = 0.1\n"), {"[swe] h0", "did you mean 'h0_m'"});
}

TEST(SweScene, TheShippedSceneIsValid) {
  const SweScene s = loadSweScene(std::string(GC_SOURCE_DIR) + "/scenarios/scenes/swe_default_column.toml");
  EXPECT_EQ(s.physics.mu, 0.5);
  EXPECT_EQ(s.aspect_ratios.size(), 8u);
}

}  // namespace
}  // namespace gc::swe
