// The fingerprint by which a resumed study recognises its own runs changes with every input of the
// run: a run made at another restitution, wall friction or rest tolerance is never taken for done.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "experiments/column/scene_fingerprint.hpp"
#include "support/test_column.hpp"

namespace gc {
namespace {

struct Mutation {
  const char* key;
  std::function<void(ColumnScene&)> apply;
  bool preparation;  // an input of the preparation too (FingerprintScope::Preparation)
};

const std::vector<Mutation> kMutations = {
    {"material.restitution", [](ColumnScene& s) { s.engine.world.grain.restitution = 0.9; }, true},
    {"material.friction", [](ColumnScene& s) { s.engine.world.grain.friction = 0.7; }, true},
    {"material.youngs_modulus_Pa", [](ColumnScene& s) { s.engine.world.grain.youngs_modulus_Pa = 4e7; }, true},
    {"material.poisson_ratio", [](ColumnScene& s) { s.engine.world.grain.poisson_ratio = 0.3; }, true},
    {"material.density_kg_m3", [](ColumnScene& s) { s.engine.world.grain.density_kg_m3 = 2600; }, true},
    {"material.rolling_friction", [](ColumnScene& s) { s.engine.world.grain.rolling_friction = 0.1; }, true},
    {"wall_material.restitution", [](ColumnScene& s) { s.engine.world.wall.restitution = 0.9; }, true},
    {"wall_material.friction", [](ColumnScene& s) { s.engine.world.wall.friction = 0.7; }, true},
    {"gravity_g0", [](ColumnScene& s) { s.engine.setGravity_g0(0.1); }, true},
    {"dt_s", [](ColumnScene& s) { s.engine.dt_s = 1e-6; }, true},
    {"steps_per_contact", [](ColumnScene& s) { s.engine.steps_per_contact = 40; }, true},
    {"seed", [](ColumnScene& s) { s.engine.seed = 2; }, true},
    {"column.grains", [](ColumnScene& s) { s.column.grains = 101; }, true},
    {"column.diameter_m", [](ColumnScene& s) { s.column.diameter_m = 1e-3; }, true},
    {"column.polydispersity", [](ColumnScene& s) { s.column.polydispersity = 0.1; }, true},
    {"column.aspect_ratio", [](ColumnScene& s) { s.column.aspect_ratio = 3; }, true},
    {"column.release", [](ColumnScene& s) { s.column.release = Release::Gate; }, true},
    {"column.preparation", [](ColumnScene& s) { s.column.preparation = Preparation::Random; }, true},
    {"column.prepare_gravity_g0", [](ColumnScene& s) { s.column.prepare_gravity_g0 = 0.1; }, true},
    {"run.max_tau", [](ColumnScene& s) { s.run.max_tau = 10; }, false},
    {"run.rest_speed", [](ColumnScene& s) { s.run.rest_speed = 0.02; }, false},
    {"run.rest_window_tau", [](ColumnScene& s) { s.run.rest_window_tau = 2; }, false},
    {"run.rest_front_tolerance_d", [](ColumnScene& s) { s.run.rest_front_tolerance_d = 1; }, false},
    {"run.snapshot_tau", [](ColumnScene& s) { s.run.snapshot_tau = {0, 1}; }, false},
};

TEST(SceneFingerprint, EveryInputChangesIt) {
  const ColumnScene base = test::smallColumnScene(100, 2);
  for (const FingerprintScope scope : {FingerprintScope::Collapse, FingerprintScope::Preparation}) {
    const std::string reference = sceneFingerprint(base, scope);
    for (const Mutation& m : kMutations) {
      if (scope == FingerprintScope::Preparation && !m.preparation) continue;
      ColumnScene changed = base;
      m.apply(changed);
      EXPECT_NE(sceneFingerprint(changed, scope), reference)
          << m.key << (scope == FingerprintScope::Collapse ? " (collapse)" : " (preparation)");
    }
  }
  EXPECT_EQ(sceneFingerprint(base, FingerprintScope::Collapse), sceneFingerprint(base, FingerprintScope::Collapse));
}

}  // namespace
}  // namespace gc
