// Closest points of two segments in every configuration a capsule contact meets.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/geometry/segment_distance.hpp"

namespace gc {
namespace {

double dist(Vec2 p1, Vec2 q1, Vec2 p2, Vec2 q2) { return std::sqrt(closestPoints(p1, q1, p2, q2).distance2); }

TEST(SegmentDistance, CrossingSegmentsAreAtDistanceZeroAtTheCrossing) {
  const SegmentClosest c = closestPoints({-1, 0}, {1, 0}, {0.5, -1}, {0.5, 1});
  EXPECT_NEAR(c.distance2, 0.0, 1e-30);
  EXPECT_NEAR(c.c1.x, 0.5, 1e-15);
  EXPECT_NEAR(c.s, 0.75, 1e-15);
  EXPECT_NEAR(c.t, 0.5, 1e-15);
}

TEST(SegmentDistance, SkewSegmentsMeetAtAnEnd) {
  // The second segment ends 0.3 above the first: its end is the closest point.
  const SegmentClosest c = closestPoints({0, 0}, {2, 0}, {1, 0.3}, {1.5, 2});
  EXPECT_NEAR(std::sqrt(c.distance2), 0.3, 1e-15);
  EXPECT_NEAR(c.t, 0.0, 1e-15);
  EXPECT_NEAR(c.c1.x, 1.0, 1e-15);
}

TEST(SegmentDistance, ParallelSegmentsGiveTheirSeparation) {
  EXPECT_NEAR(dist({0, 0}, {2, 0}, {0.5, 0.7}, {3, 0.7}), 0.7, 1e-15);
  EXPECT_NEAR(dist({0, 0}, {2, 0}, {3, 0.4}, {1, 0.4}), 0.4, 1e-15) << "opposite directions";
  // Parallel but not overlapping: the gap between the nearest ends.
  EXPECT_NEAR(dist({0, 0}, {1, 0}, {2, 1}, {3, 1}), std::sqrt(2.0), 1e-15);
}

TEST(SegmentDistance, CollinearSegments) {
  EXPECT_NEAR(dist({0, 0}, {1, 0}, {1.5, 0}, {3, 0}), 0.5, 1e-15) << "apart";
  EXPECT_NEAR(dist({0, 0}, {2, 0}, {1, 0}, {3, 0}), 0.0, 1e-15) << "overlapping";
}

TEST(SegmentDistance, TouchingEndToEnd) {
  const SegmentClosest c = closestPoints({0, 0}, {1, 0}, {1, 0}, {1, 1});
  EXPECT_EQ(c.distance2, 0.0);
  EXPECT_NEAR(c.s, 1.0, 1e-15);
  EXPECT_NEAR(c.t, 0.0, 1e-15);
}

TEST(SegmentDistance, DegenerateSegmentsArePoints) {
  EXPECT_NEAR(dist({0, 0}, {0, 0}, {3, 4}, {3, 4}), 5.0, 1e-15) << "two points";
  EXPECT_NEAR(dist({0, 1}, {0, 1}, {-1, 0}, {1, 0}), 1.0, 1e-15) << "point and segment";
  EXPECT_NEAR(dist({-1, 0}, {1, 0}, {2, 1}, {2, 1}), std::sqrt(2.0), 1e-15) << "segment and point past its end";
}

}  // namespace
}  // namespace gc
