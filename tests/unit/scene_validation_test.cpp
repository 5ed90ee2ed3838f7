// Bad input is refused before anything runs, with a message naming the file, the key and the
// allowed range.
#include <gtest/gtest.h>

#include "scene/engine_scene.hpp"
#include "support/expect_mentions.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

std::string errorOf(const std::string& toml) {
  const std::string file = test::writeFile(test::tempDir() + "/scene.toml", toml);
  try {
    loadEngineScene(file);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

const char* kGrain = "\n[[grain]]\ndiameter_m = 1e-3\n";

using test::expectMentions;

TEST(SceneValidation, TypoedKeyIsRefusedWithASuggestion) {
  expectMentions(errorOf(std::string("[material]\nrestitutoin = 0.5\n") + kGrain),
                 {"scene.toml", "[material] restitutoin", "did you mean 'restitution'"});
}

TEST(SceneValidation, UnknownTableIsRefused) {
  expectMentions(errorOf(std::string("[materail]\nfriction = 0.5\n") + kGrain), {"scene.toml", "materail"});
}

TEST(SceneValidation, RestitutionOutsideZeroOneIsRefused) {
  expectMentions(errorOf(std::string("[material]\nrestitution = 1.5\n") + kGrain),
                 {"[material] restitution", "1.5", "(0, 1]"});
  expectMentions(errorOf(std::string("[material]\nrestitution = 0.0\n") + kGrain), {"(0, 1]"});
}

TEST(SceneValidation, PoissonFrictionAndSizesAreRangeChecked) {
  expectMentions(errorOf(std::string("[material]\npoisson_ratio = 0.6\n") + kGrain),
                 {"[material] poisson_ratio", "[0, 0.5]"});
  expectMentions(errorOf(std::string("[material]\nfriction = -0.1\n") + kGrain), {"friction", "[0, inf)"});
  expectMentions(errorOf("[[grain]]\ndiameter_m = -1e-3\n"), {"[grain #1] diameter_m", "(0, 1]"});
  expectMentions(errorOf("[[grain]]\ndiameter_m = 0\n"), {"diameter_m", "(0, 1]"});
  expectMentions(errorOf(std::string("[simulation]\ndt_s = -1e-6\n") + kGrain), {"[simulation] dt_s"});
}

TEST(SceneValidation, WrongTypeAndBadChoiceAreRefused) {
  expectMentions(errorOf(std::string("[material]\nfriction = \"high\"\n") + kGrain), {"friction", "number"});
  expectMentions(errorOf(std::string("[contact]\nnormal = \"hertzian\"\n") + kGrain),
                 {"[contact] normal", "\"hertz\", \"hooke\""});
}

TEST(SceneValidation, DtAboveTheStabilityBoundIsRefusedUnlessForced) {
  const std::string dir = test::tempDir();
  const std::string body = std::string("[simulation]\ndt_s = 1e-3\n") + kGrain;
  const EngineScene s = loadEngineScene(test::writeFile(dir + "/a.toml", body));
  try {
    sceneTimeStep(s, 1e-3, 1.0);
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    expectMentions(e.what(), {"a.toml", "dt_s", "stability bound", "force_dt"});
  }
  const EngineScene forced =
      loadEngineScene(test::writeFile(dir + "/b.toml", "[simulation]\ndt_s = 1e-3\nforce_dt = true\n" + std::string(kGrain)));
  EXPECT_EQ(sceneTimeStep(forced, 1e-3, 1.0).dt_s, 1e-3);
}

TEST(SceneValidation, ShippedExampleScenesAreValid) {
  for (const char* name : {"head_on_collision.toml", "sphere_on_floor.toml", "sliding_sphere.toml",
                           "restitution_collision.toml", "free_fall.toml", "elastic_box.toml",
                           "glued_grain_at_rest.toml"}) {
    EXPECT_NO_THROW(loadEngineScene(std::string(GC_SOURCE_DIR) + "/scenarios/scenes/" + name)) << name;
  }
}

TEST(SceneValidation, EffectsWithoutACoefficientAreDropped) {
  Material m;
  m.friction = 0;
  ContactModel asked;
  asked.rolling = RollingLaw::ElasticPlastic;
  const ContactModel got = effectiveContactModel(asked, m, m);
  EXPECT_EQ(got.tangential, TangentialLaw::None);
  EXPECT_EQ(got.rolling, RollingLaw::None);
}

}  // namespace
}  // namespace gc
