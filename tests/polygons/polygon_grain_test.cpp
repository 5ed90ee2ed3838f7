// Polygon grains and the area law (polygon_contact.hpp), each against an analytic or
// independent value: Box2D's mass properties, the restitution of a flat impact, no force jump as a
// square lands from its corner onto its face, energy in an elastic box, a square at rest, and a
// square on a slope below and above its friction angle.
#include <gtest/gtest.h>

#include <box2d/box2d.h>

#include <cmath>
#include <random>

#include "engine/families/registry.hpp"
#include "engine/geometry/polygon_overlap.hpp"
#include "engine/grain_kind.hpp"
#include "engine/guard.hpp"
#include "engine/units.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

constexpr double d = test::kDiameter_m;

// dt as a column of polygons would get it: the area law's stiffest contact over 20 steps.
TimeStep polygonStep(const Material& m, double v_m_s) {
  TimeStepRequest r;
  r.grain = r.wall = m;
  r.smallest_diameter_m = d;
  r.impact_speed_m_s = v_m_s;
  r.polygons = true;
  return chooseTimeStep(r);
}

TEST(PolygonGrain, KindsNamesAndMassAgreeWithBox2dsPolygonShape) {
  for (const std::string name : {"polygon3", "polygon4", "polygon5", "polygon6", "polygon8", "rectangle3", "rectangle2.5"}) {
    const GrainKind k = GrainKind::parse(name);
    EXPECT_EQ(k.name(), name);
    EXPECT_TRUE(k.isPolygon());
    const GrainShape s = k.shape(d);
    ASSERT_EQ(s.parts.size(), 1u);
    EXPECT_NEAR(planeArea_m2(s) / k.planeArea_m2(d), 1.0, 1e-12) << name;
    // Box2D in units of d (its tolerances are for objects of about 1): area, centroid and
    // polar moment, which ComputeMass gives as I about the origin for density 1.
    b2Vec2 v[8];
    const ConvexPolygon& p = s.parts[0].core;
    for (int i = 0; i < p.count; ++i) v[i].Set(static_cast<float>(p.v[i].x / d), static_cast<float>(p.v[i].y / d));
    b2PolygonShape box;
    box.Set(v, p.count);
    b2MassData md;
    box.ComputeMass(&md, 1.0f);
    EXPECT_NEAR(md.mass * d * d / polygonArea_m2(p), 1.0, 1e-5) << name;
    EXPECT_NEAR(md.center.x, 0.0, 1e-5);
    EXPECT_NEAR(md.I * d * d * d * d / polygonPolarMoment_m4(p), 1.0, 1e-4) << name;
  }
  for (const char* bad : {"polygon2", "polygon9", "polygon", "rectangle1", "rectangle", "polygon4x"})
    EXPECT_THROW(GrainKind::parse(bad), std::invalid_argument) << bad;
  // A polygon of the circle's area has the sphere's mass (prism of thickness 2 d_A / 3).
  const Material m = test::thesisMaterial(0.5, 0.5);
  EXPECT_NEAR(massProperties(polygonKind(6).shape(d), m.density_kg_m3, MassModel::Sphere).mass_kg /
                  massProperties(circleGrain(d), m.density_kg_m3, MassModel::Sphere).mass_kg,
              1.0, 1e-12);
}

// A square falling flat onto the floor without gravity: a linear spring-dashpot of constant
// length L, whose rebound ratio is e. Velocity Verlet with the dashpot of the half-step velocity
// undershoots it at t_c / 20 (measured: 0.482 for e = 0.5, 0.271 for 0.3, 0.899 for 0.9) and
// converges to it (0.5007 at t_c / 200, 0.4997 at t_c / 2000): bounds 4%, 10% and 1% at t_c / 20,
// 0.5% at t_c / 200.
TEST(PolygonGrain, FlatImpactReboundsWithTheRestitution) {
  struct Case {
    double e, steps_factor, tolerance;
  };
  for (const Case c : {Case{0.3, 1, 0.10}, Case{0.5, 1, 0.04}, Case{0.9, 1, 0.01}, Case{0.5, 10, 0.005},
                       Case{0.3, 10, 0.005}}) {
    const Material m = test::thesisMaterial(c.e, 0.0);
    const double v = 0.1;
    WorldSettings s = test::settings(m, 0.0, polygonStep(m, v).dt_s / c.steps_factor);
    World w(s);
    w.addWall(floorWall(0.0));
    const GrainShape sq = polygonKind(4).shape(d);
    const double half = 0.5 * std::sqrt(polygonArea_m2(sq.parts[0].core));
    w.addGrain(sq, 0, half + 0.01 * d, kPi / 4, 0, -v);
    ASSERT_TRUE(test::stepThroughOneCollision(w, 1000000));
    EXPECT_NEAR(w.grains().vy_m_s[0] / v, c.e, c.tolerance * c.e) << "e = " << c.e << ", dt = t_c / " << 20 * c.steps_factor;
    EXPECT_NEAR(w.grains().omega_rad_s[0], 0.0, 1e-9) << "a flat impact makes no torque";
  }
}

// The area law's force on a square held with its lowest point at a fixed depth (1% of d) while it
// turns from face-down to corner-down: continuous as the contact passes from edge to corner (the
// overlap goes from rectangle to trapezoid to triangle). The largest change between neighbouring
// angles shrinks with the angle step as a continuous function's does (measured: 0.87% of the
// largest force for steps of 1e-4 rad, just after the second corner leaves the floor, and ten
// times less for 1e-5 rad); a law on the deepest point alone would keep a jump there.
TEST(PolygonGrain, ForceIsContinuousFromEdgeToCorner) {
  const ConvexPolygon body = polygonKind(4).shape(d).parts[0].core;
  ConvexPolygon floor;
  floor.add({-10 * d, -10 * d});
  floor.add({10 * d, -10 * d});
  floor.add({10 * d, 0});
  floor.add({-10 * d, 0});
  auto largestJump = [&](double step) {
    double largest = 0, jump = 0, last = -1;
    for (double th = 0; th <= kPi / 4; th += step) {
      ConvexPolygon sq = placed(body, {0, 0}, kPi / 4 + th);
      double low = 1e9;
      for (int i = 0; i < sq.count; ++i) low = std::min(low, sq.v[i].y);
      sq = placed(body, {0, -low - 0.01 * d}, kPi / 4 + th);
      const PolygonOverlap o = polygonOverlap(sq, floor);
      EXPECT_TRUE(o.touching());
      const double F = o.area_m2 * o.chord_m;  // W'(S) L with k / l^2 = 1
      largest = std::max(largest, F);
      if (last >= 0) jump = std::max(jump, std::fabs(F - last));
      last = F;
    }
    return jump / largest;
  };
  const double coarse = largestJump(1e-4), fine = largestJump(1e-5);
  EXPECT_LT(coarse, 0.012);
  EXPECT_LT(fine, 0.15 * coarse);
}

// A square dropped on its corner turns onto a face and comes to rest there.
TEST(PolygonGrain, CornerLandingEndsAtRestOnAFace) {
  const Material m = test::thesisMaterial(0.5, 0.5);
  World w(test::settings(m, kG0_m_s2, polygonStep(m, 0.3).dt_s, TangentialLaw::History));
  w.addWall(floorWall(0.0));
  const GrainShape sq = polygonKind(4).shape(d);
  const double R = std::hypot(sq.parts[0].core.v[0].x, sq.parts[0].core.v[0].y);
  w.addGrain(sq, 0, R + 0.5 * d, 0.25);  // a corner 0.25 rad off pointing down
  for (int i = 0; i < 400000; ++i) w.step();
  const double a = w.grains().angle_rad[0] - kPi / 4;
  EXPECT_NEAR(std::remainder(a, kPi / 2), 0.0, 1e-3);
  EXPECT_LT(std::fabs(w.grains().vy_m_s[0]), 1e-5);
  EXPECT_LT(std::fabs(w.grains().omega_rad_s[0]), 1e-3);
}

// Elastic (e = 1), frictionless polygons of mixed kinds and orientations in a closed box, no
// gravity: kinetic plus elastic energy constant within 0.1% over 1e5 steps at t_c / 20.
TEST(PolygonGrain, ElasticBoxKeepsItsEnergy) {
  const Material m = test::thesisMaterial(1.0, 0.0);
  World w(test::settings(m, 0.0, polygonStep(m, 0.2).dt_s));
  const double L = 8 * d;
  w.addWall(floorWall(0.0, "floor"));
  w.addWall({"top", 0, -1, -L, true});
  w.addWall(verticalWall(0.0, true, "left"));
  w.addWall(verticalWall(L, false, "right"));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const char* kinds[] = {"polygon3", "polygon4", "polygon5", "polygon6", "rectangle2"};
  int n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const GrainShape s = GrainKind::parse(kinds[n % 5]).shape(d);
      w.addGrain(s, (1.5 + 2.5 * i) * d, (1.5 + 2.5 * j) * d, 3 * u(rng), 0.1 * u(rng), 0.1 * u(rng), 50 * u(rng));
      ++n;
    }
  w.prepare();
  auto energy = [&] { return w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J() + w.elasticEnergy_J(); };
  const double e0 = energy();
  double worst = 0;
  int touching_steps = 0;
  for (int i = 0; i < 100000; ++i) {
    w.step();
    if (i % 100 == 0) {
      worst = std::max(worst, std::fabs(energy() / e0 - 1));
      touching_steps += !w.contacts().empty();
    }
  }
  EXPECT_GT(touching_steps, 100) << "the grains collided";
  EXPECT_LT(worst, 1e-3);
}

// A square resting on a face on the floor (gravity, friction): no drift, no rocking over 1e5 steps.
TEST(PolygonGrain, SquareAtRestStaysPut) {
  const Material m = test::thesisMaterial(0.5, 0.5);
  World w(test::settings(m, kG0_m_s2, polygonStep(m, 0.1).dt_s, TangentialLaw::History));
  w.addWall(floorWall(0.0));
  const GrainShape sq = polygonKind(4).shape(d);
  const double half = 0.5 * std::sqrt(polygonArea_m2(sq.parts[0].core));
  w.addGrain(sq, 0, half, kPi / 4);
  for (int i = 0; i < 20000; ++i) w.step();  // settles onto its static overlap
  const double x0 = w.grains().x_m[0], y0 = w.grains().y_m[0], a0 = w.grains().angle_rad[0];
  for (int i = 0; i < 100000; ++i) w.step();
  EXPECT_NEAR(w.grains().x_m[0], x0, 1e-12);
  EXPECT_NEAR(w.grains().y_m[0], y0, 1e-9 * d);
  EXPECT_NEAR(w.grains().angle_rad[0], a0, 1e-10);
}

// A square on a slope of angle theta: it stays below the friction angle (tan theta < mu) and
// slides with a = g (sin theta - mu cos theta) above it, within 1%.
TEST(PolygonGrain, SquareOnASlopeStaysBelowItsFrictionAngleAndSlidesAboveIt) {
  const double mu = 0.5;
  for (double deg : {20.0, 35.0}) {
    const double th = deg * kPi / 180;
    const Material m = test::thesisMaterial(0.5, mu);
    World w(test::settings(m, kG0_m_s2, polygonStep(m, 0.1).dt_s, TangentialLaw::History));
    // The slope: the line through the origin with unit normal (-sin, cos), grains above it.
    w.addWall({"slope", -std::sin(th), std::cos(th), 0.0, true});
    const GrainShape sq = polygonKind(4).shape(d);
    const double half = 0.5 * std::sqrt(polygonArea_m2(sq.parts[0].core));
    w.addGrain(sq, -half * std::sin(th), half * std::cos(th), kPi / 4 + th);
    for (int i = 0; i < 5000; ++i) w.step();  // the contact forms
    auto along = [&] { return w.grains().x_m[0] * std::cos(th) + w.grains().y_m[0] * std::sin(th); };
    auto speed = [&] { return w.grains().vx_m_s[0] * std::cos(th) + w.grains().vy_m_s[0] * std::sin(th); };
    const double s0 = along(), v0 = speed(), t0 = w.time_s();
    for (int i = 0; i < 20000; ++i) w.step();
    const double t = w.time_s() - t0;
    if (std::tan(th) < mu) {
      EXPECT_LT(std::fabs(along() - s0), 1e-6 * d) << deg << " degrees";
    } else {
      const double a = (speed() - v0) / t;
      EXPECT_NEAR(a / (-kG0_m_s2 * (std::sin(th) - mu * std::cos(th))), 1.0, 0.01) << deg << " degrees";
    }
  }
}

}  // namespace
}  // namespace gc

namespace gc {
namespace {

// The numerical guard measures a polygon by its own geometry: a rectangle of elongation 3 lying
// flat on the floor passes (its bounding circle reaches 1.1 d below the floor), one pushed 0.7 of
// its width into the floor is stopped, naming the wall.
TEST(PolygonGrain, TheGuardReadsPolygonsByTheirVertices) {
  const Material m = test::thesisMaterial(0.5, 0.5);
  const GrainShape rect = rectangleKind(3).shape(d);
  double half_width = 0;
  for (int i = 0; i < rect.parts[0].core.count; ++i) half_width = std::max(half_width, rect.parts[0].core.v[i].y);
  auto worldAt = [&](double y) {
    World w(test::settings(m, kG0_m_s2, polygonStep(m, 0.1).dt_s, TangentialLaw::History));
    w.addWall(floorWall(0.0));
    w.addGrain(rect, 0, y, 0);
    w.prepare();
    return w;
  };
  EXPECT_NO_THROW(checkWorld(worldAt(half_width), GuardLimits{}));
  try {
    checkWorld(worldAt(half_width - 0.7 * half_width * 2), GuardLimits{});
    ADD_FAILURE() << "a rectangle deep in the floor passed";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("floor"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gc
