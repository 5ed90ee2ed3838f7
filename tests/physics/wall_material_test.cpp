// A grain-wall contact takes the wall material's restitution (material.hpp: combine), as
// LIGGGHTS's pair of atom types does: a sphere hitting a floor rebounds exactly as it would if the
// grains had the wall's restitution too, whatever the grains' own, and at about that restitution
// (within 1% at e = 0.9; within 3% at e = 0.3, where the Hertz law's damping, set by the linear
// spring's formula for e as in LIGGGHTS, gives 0.292 at any speed).
#include <gtest/gtest.h>

#include <string>

#include "scene/engine_scene.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

double reboundRatio(double grain_restitution, double wall_restitution) {
  const std::string dir = test::tempDir();
  const std::string file = test::writeFile(
      dir + "/wall.toml",
      "[simulation]\ngravity_g0 = 0\nduration_s = 3e-4\nimpact_speed_m_s = 0.7\n"
      "[material]\nrestitution = " + std::to_string(grain_restitution) + "\nfriction = 0.0\n"
      "[wall_material]\nrestitution = " + std::to_string(wall_restitution) + "\nfriction = 0.0\n"
      "[[wall]]\nkind = \"floor\"\ny_m = 0.0\n[[grain]]\ndiameter_m = 0.9e-3\ny_m = 0.000459\nvy_m_s = -0.7\n");
  const EngineScene scene = loadEngineScene(file);
  const TimeStep dt = sceneTimeStep(scene, 0.9e-3, 0.7);
  World w = buildWorld(scene, dt.dt_s);
  w.prepare();
  const long long steps = static_cast<long long>(scene.duration_s / dt.dt_s);
  for (long long s = 0; s < steps; ++s) w.step();
  return w.grains().vy_m_s[0] / 0.7;
}

TEST(WallMaterial, AGrainWallContactTakesTheWallsRestitution) {
  for (const double e_wall : {0.9, 0.3}) {
    const double alike = reboundRatio(e_wall, e_wall);
    EXPECT_EQ(reboundRatio(0.5, e_wall), alike) << "the grains' own restitution reached a wall contact";
    EXPECT_EQ(reboundRatio(1.0, e_wall), alike);
    EXPECT_NEAR(alike, e_wall, (e_wall > 0.5 ? 0.01 : 0.03) * e_wall);
  }
}

}  // namespace
}  // namespace gc
