// Rounded polygons (a convex core swept by a disk): area and mass against a grid, the capsule as the
// two-vertex case, a corner impact against Hertz's contact time and the restitution, energy through
// spinning elastic collisions, rest on the floor and on one another, the kind's name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/contact/capsule_contact.hpp"
#include "engine/contact/segment_core_contact.hpp"
#include "engine/families/registry.hpp"
#include "engine/grain_kind.hpp"
#include "engine/units.hpp"
#include "support/expect_still.hpp"
#include "support/test_world.hpp"

namespace gc {
namespace {

const double d = test::kDiameter_m;

// Distance from p to the convex polygon (0 inside).
double distanceToPolygon(const ConvexPolygon& p, Vec2 q) {
  bool inside = true;
  double best = 1e300;
  for (int i = 0; i < p.count; ++i) {
    const Vec2 a = p.v[i], b = p.v[(i + 1) % p.count];
    if (cross(b - a, q - a) < 0) inside = false;
    const SegmentClosest c = closestPoints(a, b, q, q);
    best = std::min(best, std::sqrt(c.distance2));
  }
  return inside ? 0.0 : best;
}

TEST(RoundedPolygonMass, AreaIsTheCirclesAndMassAndInertiaMatchAGrid) {
  for (int k : {3, 4, 6}) {
    for (double f : {0.05, 0.2, 0.4}) {
      const RoundedPolygon rp = regularRoundedPolygon(k, f, d);
      EXPECT_NEAR(roundedPolygonArea_m2(rp) / (kPi / 4 * d * d), 1.0, 1e-12) << k << " sides, f " << f;
      // The disk model (a prism of thickness d_A = d) integrated on a grid over the bounding box.
      const double reach = std::hypot(rp.core.v[0].x, rp.core.v[0].y) + rp.radius_m;
      const int n = 800;
      const double h = 2 * reach / n;
      double area = 0, polar = 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const Vec2 q{-reach + (i + 0.5) * h, -reach + (j + 0.5) * h};
          if (distanceToPolygon(rp.core, q) > rp.radius_m) continue;
          area += h * h;
          polar += h * h * dot(q, q);
        }
      EXPECT_NEAR(area / roundedPolygonArea_m2(rp), 1.0, 2e-3) << k << " sides, f " << f;
      EXPECT_NEAR(polar / roundedPolygonPolarMoment_m4(rp), 1.0, 2e-3) << k << " sides, f " << f;
      const MassProperties m = massProperties(roundedPolygonGrain(k, f, d), 2500, MassModel::Disk);
      EXPECT_NEAR(m.mass_kg / (2500 * d * roundedPolygonArea_m2(rp)), 1.0, 1e-12);
      EXPECT_NEAR(m.inertia_kg_m2 / (2500 * d * polar), 1.0, 2e-3);
    }
  }
}

TEST(RoundedPolygonMass, TheTwoVertexCoreIsTheStadium) {
  // A segment of length 2h swept by r: the stadium, whose disk-model capsule has thickness 2r.
  const double r = 0.5 * d, h = d;
  RoundedPolygon seg;
  seg.core.add({-h, 0});
  seg.core.add({h, 0});
  seg.radius_m = r;
  const MassProperties stadium = massProperties(capsuleGrain(3, d), 2500, MassModel::Disk);
  EXPECT_NEAR(roundedPolygonArea_m2(seg) / planeArea_m2(capsuleGrain(3, d)), 1.0, 1e-14);
  EXPECT_NEAR(2500 * 2 * r * roundedPolygonPolarMoment_m4(seg) / stadium.inertia_kg_m2, 1.0, 1e-12);
}

// A store holding one grain of `shape` at (x, y, angle) and one of `other` at (x2, y2, angle2).
GrainStore twoGrains(const GrainShape& shape, Vec2 at, double angle, const GrainShape& other, Vec2 at2, double angle2) {
  GrainStore g;
  g.addGrain(shape, massProperties(shape, 2500, MassModel::Sphere), at.x, at.y, angle);
  g.addGrain(other, massProperties(other, 2500, MassModel::Sphere), at2.x, at2.y, angle2);
  return g;
}

TEST(RoundedPolygonContact, TheTwoVertexCaseIsTheCapsuleContact) {
  // A rounded "polygon" whose core is one segment touches a capsule, and a circle, exactly as the
  // capsule of that core does: the same points, normals, overlaps and weights, at angles through the
  // parallel blend and beyond.
  const double r = 0.5 * d, h = d;
  GrainShape two;
  RoundedPolygon seg;
  seg.core.add({-h, 0});
  seg.core.add({h, 0});
  seg.radius_m = r;
  two.parts.push_back(roundedPolygonPart(seg));
  int compared = 0;
  for (const GrainShape& other : {capsuleGrain(3, d), circleGrain(d)}) {
    for (double theta : {0.0, 0.03, 0.1, 0.2, 0.5, 1.2}) {
      const Vec2 at2{0.3 * d, 0.97 * d};
      const GrainStore gr = twoGrains(two, {0, 0}, 0.0, other, at2, theta);
      const GrainStore gc = twoGrains(capsuleGrain(3, d), {0, 0}, 0.0, other, at2, theta);
      const ContactPoints a = segmentCoreContact(gr, 0, 1);
      const ContactPoints b = capsuleContact({gc.shape_x_m[0], gc.shape_y_m[0]}, {gc.shape_hx_m[0], gc.shape_hy_m[0]}, r,
                                             {gc.shape_x_m[1], gc.shape_y_m[1]}, {gc.shape_hx_m[1], gc.shape_hy_m[1]},
                                             gc.shape_radius_m[1]);
      ASSERT_EQ(a.count, b.count) << "theta " << theta;
      ASSERT_GT(a.count, 0);
      for (int i = 0; i < a.count; ++i) {
        EXPECT_EQ(a.point[i].overlap_m, b.point[i].overlap_m);
        EXPECT_EQ(a.point[i].weight, b.point[i].weight);
        EXPECT_EQ(a.point[i].normal.x, b.point[i].normal.x);
        EXPECT_EQ(a.point[i].normal.y, b.point[i].normal.y);
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 12);
}

TEST(RoundedPolygonContact, AFaceOnAFaceIsTheFacePairAndItsLoadIsContinuousAsItTurns) {
  // Square b rests on square a face to face, pressed 0.01 r in at its lower left corner and turned
  // about that corner by theta: the equal-distance corner-edge pairs never win over the faces, and
  // the Hertz load (weight x overlap^(3/2) summed) changes smoothly through the blend's end at 10 deg.
  const double f = 0.2, r = f * d;
  const GrainShape sq = roundedPolygonGrain(4, f, d);
  const RoundedPolygon core = regularRoundedPolygon(4, f, d);
  const double half = std::hypot(core.core.v[0].x, core.core.v[0].y) / std::sqrt(2.0);  // core half side
  double previous = -1, worst_jump = 0;
  for (int i = 0; i <= 2000; ++i) {
    const double theta = (i / 2000.0) * 20.0 * kPi / 180;
    // b's lower left core corner at (-half, half + 2r - 0.01 r); b's centre from it along the turned diagonal.
    const Vec2 corner{-half, half + 2 * r - 0.01 * r};
    const double c = std::cos(theta), s = std::sin(theta);
    const Vec2 centre = corner + Vec2{c * half - s * half, s * half + c * half};
    const GrainStore g = twoGrains(sq, {0, 0}, kPi / 4, sq, centre, kPi / 4 + theta);
    const ContactPoints cp = segmentCoreContact(g, 0, 1);
    ASSERT_GE(cp.count, 1) << "theta " << theta;
    double load = 0;
    for (int k = 0; k < cp.count; ++k) load += cp.point[k].weight * std::pow(cp.point[k].overlap_m, 1.5);
    if (previous >= 0) worst_jump = std::max(worst_jump, std::fabs(load - previous) / std::pow(0.01 * r, 1.5));
    previous = load;
  }
  EXPECT_LT(worst_jump, 0.05) << "largest change between steps of 0.01 degree, relative to the corner's load";
}

// Two rounded squares corner to corner along x (turned by 45 degrees: a corner points at the other),
// approaching at v: the corners are disks of radius r, so the impact is Hertz's with R* = r/2.
struct CornerImpact {
  double restitution, contact_time_s, hertz_time_s;
};

CornerImpact cornerImpact(double e, double v) {
  const double f = 0.2, r = f * d;
  const Material m = test::thesisMaterial(e, 0.0);
  const GrainShape sq = roundedPolygonGrain(4, f, d);
  const double mass = massProperties(sq, m.density_kg_m3, MassModel::Sphere).mass_kg;
  const double tc = hertzContactTime_s(0.5 * mass, 0.5 * r, combine(m, m).Ystar_Pa, v);
  World w(test::settings(m, 0.0, tc / 400));
  const double reach = std::hypot(regularRoundedPolygon(4, f, d).core.v[0].x, 0.0) + r;  // centre to corner tip
  // Turned by 0 the core vertex (R, 0) points along +x: a's to the right, b's (turned by pi) to the left.
  w.addGrain(sq, -reach - 0.01 * d, 0, 0.0, 0.5 * v, 0, 0);
  w.addGrain(sq, reach + 0.01 * d, 0, kPi, -0.5 * v, 0, 0);
  w.prepare();
  int steps = 0;
  bool touched = false;
  for (int i = 0; i < 2000000; ++i) {
    w.step();
    const bool touching = !w.contacts().empty();
    steps += touching ? 1 : 0;
    touched |= touching;
    if (touched && !touching) break;
  }
  const GrainStore& g = w.grains();
  return {(g.vx_m_s[1] - g.vx_m_s[0]) / v, steps * tc / 400, tc};
}

TEST(RoundedPolygonCollision, ACornerImpactIsHertzsWithTheRoundingRadius) {
  // Elastic: the contact lasts Hertz's 2.87 (m*^2 / (R* Y*^2 v))^(1/5) with R* = r/2 (to the step,
  // 1/400 of it, and Hertz's constant to 0.1%); damped: the rebound is the scene's e to 1%, as for
  // spheres (restitution_test.cpp).
  const CornerImpact elastic = cornerImpact(1.0, 0.2);
  EXPECT_NEAR(elastic.contact_time_s / elastic.hertz_time_s, 1.0, 0.005);
  EXPECT_NEAR(elastic.restitution, 1.0, 1e-4);
  std::printf("corner impact: contact time / Hertz's %.4f, elastic rebound %.6f", elastic.contact_time_s / elastic.hertz_time_s,
              elastic.restitution);
  for (double e : {0.3, 0.5, 0.8}) {
    const double measured = cornerImpact(e, 0.2).restitution;
    EXPECT_NEAR(measured / e, 1.0, 0.01) << "e = " << e;
    std::printf(", e %.1f -> %.4f", e, measured);
  }
  std::printf("\n");
}

TEST(RoundedPolygonCollision, ElasticSpinningRoundedPentagonsKeepEnergyToTheBlendsBound) {
  // e = 1, no friction, no gravity: two spinning pentagons meet face to face, through the capsule's
  // blend of several points (overlaps up to 0.1 r). The blend's weights are not derived from a
  // potential, so energy is kept only to what the blend allows: measured 6.3e-3 during the contact
  // and 1.3e-3 after it (bounds 1e-2 and 2e-3); a corner impact keeps it to 1e-4
  // (ACornerImpactIsHertzsWithTheRoundingRadius). At 0.4 m/s (overlaps of 0.3 r) the error during
  // the contact grows to 1.4e-2: the blend is made for overlaps small beside r.
  const double f = 0.15;
  const Material m = test::thesisMaterial(1.0, 0.0);
  const GrainShape p5 = roundedPolygonGrain(5, f, d);
  const double mass = massProperties(p5, m.density_kg_m3, MassModel::Sphere).mass_kg;
  const double tc = hertzContactTime_s(0.5 * mass, 0.5 * f * d, combine(m, m).Ystar_Pa, 0.25);
  World w(test::settings(m, 0.0, tc / 50));
  w.addGrain(p5, -1.2 * d, 0.15 * d, 0.4, 0.1, 0.0, 75.0);
  w.addGrain(p5, 1.2 * d, -0.1 * d, -0.7, -0.1, 0.0125, -50.0);
  w.prepare();
  const double e0 = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J();
  double worst = 0, deepest = 0;
  int touching = 0, several = 0;
  for (int s = 0; s < 40000; ++s) {
    w.step();
    const double e = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J() + w.elasticEnergy_J();
    worst = std::max(worst, std::fabs(e / e0 - 1));
    if (w.contacts().empty()) continue;
    ++touching;
    const ContactPoints cp = segmentCoreContact(w.grains(), 0, 1);
    several += cp.count > 1 ? 1 : 0;
    for (int k = 0; k < cp.count; ++k) deepest = std::max(deepest, cp.point[k].overlap_m / (f * d));
  }
  ASSERT_GT(touching, 20) << "they must collide";
  ASSERT_GT(several, 5) << "faces must meet (the blend of several points)";
  ASSERT_TRUE(w.contacts().empty()) << "and separate again";
  const double e1 = w.translationalKineticEnergy_J() + w.rotationalKineticEnergy_J();
  EXPECT_LT(worst, 1e-2) << touching << " steps in contact";
  EXPECT_NEAR(e1 / e0, 1.0, 2e-3);
  std::printf("rounded pentagons: %d steps in contact (%d with several points), deepest overlap %.3f r, worst "
              "energy error %.2e, final kinetic energy ratio %.6f\n", touching, several, deepest, worst, e1 / e0);
}

TEST(RoundedPolygonRest, SquaresOnTheFloorAndOnOneAnotherStayPut) {
  // Gravity, friction 0.5, e = 0.5, f = 0.2: a rounded square on the floor and one resting off centre
  // on another come to rest face down and stay (no creep of a face on a face or on the floor).
  const double f = 0.2;
  World w = test::roundedCornersOnAFloor(f * d);
  const GrainShape sq = roundedPolygonGrain(4, f, d);
  const double half = std::hypot(regularRoundedPolygon(4, f, d).core.v[0].x, 0.0) / std::sqrt(2.0) + f * d;  // half side
  w.addGrain(sq, -3 * d, half, kPi / 4);
  w.addGrain(sq, 3 * d, half, kPi / 4);
  // Off centre by 0.15 d, within the flat part of the face below (its core's half side, 0.27 d); at
  // 0.4 d it rests on the rounded corner and rolls off, as it should.
  w.addGrain(sq, 3 * d + 0.15 * d, 3 * half + 0.001 * d, kPi / 4);
  test::expectStill(w, 30000, 100000, d);
  const GrainStore& g = w.grains();
  for (std::size_t i = 0; i < g.bodyCount(); ++i)
    EXPECT_NEAR(std::remainder(g.angle_rad[i] - kPi / 4, kPi / 2), 0.0, 1e-3) << "grain " << i << " lies on a face";
  EXPECT_NEAR(g.y_m[0], half, 0.01 * d);
  EXPECT_NEAR(g.y_m[2], 3 * half, 0.02 * d) << "the third rests on the second";
}

TEST(RoundedPolygonKind, NamesReadBackAndBadFormsAreRefused) {
  const GrainKind k = GrainKind::parse("rounded4r0.1");
  EXPECT_EQ(k.family(), GrainFamily::RoundedPolygon);
  EXPECT_EQ(RoundedPolygonKind::sides(k), 4);
  EXPECT_EQ(RoundedPolygonKind::rounding(k), 0.1);
  EXPECT_EQ(k.name(), "rounded4r0.1");
  EXPECT_EQ(GrainKind::parse(roundedPolygonKind(6, 0.25).name()), roundedPolygonKind(6, 0.25));
  EXPECT_NEAR(k.planeArea_m2(d), planeArea_m2(k.shape(d)), 1e-12 * d * d);
  for (const char* bad : {"rounded4r0.5", "rounded4r0", "rounded9r0.1", "rounded2r0.1", "rounded4r", "rounded4x0.1",
                          "rounded4r0.1x", "rounded"})
    EXPECT_THROW(GrainKind::parse(bad), std::invalid_argument) << bad;
  // A world refuses sharp and rounded polygons together: their contact laws do not meet.
  World w(test::settings(test::thesisMaterial(0.5, 0.5), kG0_m_s2, 1e-6));
  w.addGrain(regularPolygonGrain(4, d), 0, 0, 0.0);
  EXPECT_THROW(w.addGrain(roundedPolygonGrain(4, 0.1, d), 3 * d, 0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace gc
