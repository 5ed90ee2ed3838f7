// Every pair of grain families in one dem scene, touching and apart: a polygon or rectangle met a
// circle, an N_k or a capsule through a ConvexPolygon too small for their outlines (a 24-gon, a
// stadium of 26 points) and wrote past it. Each pair must run and stay finite; touching, the
// contact must turn their approach into separation, conserve momentum (no gravity, no walls) and
// make no energy: the separation speed is at most the approach speed (restitution 0.5).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scene/engine_scene.hpp"
#include "support/temp_files.hpp"

namespace gc {
namespace {

struct Family {
  const char* name;
  const char* keys;  // the [[grain]] keys of the shape
};

// The kind the family's keys describe, read as a scene reads it.
GrainKind loadKind(const Family& f) { return GrainKind::parse(f.name); }

const std::vector<Family> kFamilies = {
    {"circle", "shape = \"circle\"\n"},
    {"N3", "shape = \"glued\"\nspheres = 3\n"},
    {"capsule3", "shape = \"capsule\"\nelongation = 3\n"},
    {"polygon4", "shape = \"polygon\"\nsides = 4\n"},
    {"polygon8", "shape = \"polygon\"\nsides = 8\n"},
    {"rectangle3", "shape = \"rectangle\"\nelongation = 3\n"},
};

// Two grains of d = 1 mm lying along x, their bounding circles `gap_m` apart, no gravity, closing
// at 0.1 m/s for 5 ms (0.5 mm): a gap of 0.02 mm closes (the shapes meet within their bounding
// circles' reach), a gap of 1 mm does not.
std::string pairScene(const Family& a, const Family& b, double gap_m) {
  const GrainKind ka = loadKind(a), kb = loadKind(b);
  const double reach_m = 0.5e-3 * (ka.boundingInDiameters() + kb.boundingInDiameters());
  auto grain = [](const Family& f, double x, double vx) {
    return std::string("[[grain]]\n") + f.keys + "diameter_m = 1e-3\nx_m = " + std::to_string(x) +
           "\ny_m = 0.01\nvx_m_s = " + std::to_string(vx) + "\n";
  };
  return "[simulation]\ngravity_g0 = 0\nduration_s = 5e-3\nimpact_speed_m_s = 0.1\n" +
         grain(a, -0.5 * (reach_m + gap_m), 0.05) + grain(b, 0.5 * (reach_m + gap_m), -0.05);
}

double centreDistance(const World& w) {
  const GrainStore& g = w.grains();
  return std::hypot(g.x_m[1] - g.x_m[0], g.y_m[1] - g.y_m[0]);
}

TEST(MixedShapes, EveryPairOfFamiliesRunsTouchingAndApart) {
  const std::string dir = test::tempDir();
  for (const Family& a : kFamilies)
    for (const Family& b : kFamilies)
      for (const double gap_m : {2e-5, 1e-3}) {  // they meet; they never do
        SCOPED_TRACE(std::string(a.name) + " against " + b.name + ", bounding circles " + std::to_string(gap_m) + " m apart");
        const std::string file = test::writeFile(dir + "/pair.toml", pairScene(a, b, gap_m));
        const EngineScene scene = loadEngineScene(file);
        const bool polygons = scene.grains[0].kind.isPolygon() || scene.grains[1].kind.isPolygon();
        const TimeStep dt = sceneTimeStep(scene, 1e-3, estimatedImpactSpeed(scene), polygons);
        World w = buildWorld(scene, dt.dt_s);
        w.prepare();
        const long long steps = std::llround(scene.duration_s / dt.dt_s);
        const double start_m = centreDistance(w);
        double closest = start_m;
        for (long long s = 0; s < steps; ++s) {
          w.step();
          closest = std::min(closest, centreDistance(w));
        }
        const GrainStore& g = w.grains();
        for (std::size_t i = 0; i < 2; ++i) {
          ASSERT_TRUE(std::isfinite(g.x_m[i]) && std::isfinite(g.vx_m_s[i]) && std::isfinite(g.omega_rad_s[i]));
        }
        if (gap_m < 1e-4) {
          EXPECT_LT(closest, start_m) << "they never came closer";
          const double separation_m_s = g.vx_m_s[1] - g.vx_m_s[0];
          EXPECT_GT(separation_m_s, 0.0) << "the contact did not turn the approach (0.1 m/s) around";
          EXPECT_LE(separation_m_s, 0.1 * (1 + 1e-9)) << "the contact made energy";
          const double p0 = (g.mass_kg[0] - g.mass_kg[1]) * 0.05;  // kg m/s, before
          const double p1 = g.mass_kg[0] * g.vx_m_s[0] + g.mass_kg[1] * g.vx_m_s[1];
          EXPECT_NEAR(p1, p0, 1e-9 * (g.mass_kg[0] + g.mass_kg[1]) * 0.05) << "momentum changed";
        } else {
          // 1 mm apart closing by 0.5 mm: they never meet.
          EXPECT_DOUBLE_EQ(g.vx_m_s[0], 0.05);
          EXPECT_DOUBLE_EQ(g.vx_m_s[1], -0.05);
        }
      }
}

}  // namespace
}  // namespace gc
