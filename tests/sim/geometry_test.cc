// Tests for sim/geometry.h.
#include "sim/geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace odolab::sim {
namespace {

TEST(GeometryTest, SignedAreaIsPositiveForCounterClockwise) {
  const Polygon square{{0, 0}, {2, 0}, {2, 3}, {0, 3}};
  EXPECT_DOUBLE_EQ(SignedArea(square), 6.0);
  const Polygon reversed{{0, 3}, {2, 3}, {2, 0}, {0, 0}};
  EXPECT_DOUBLE_EQ(SignedArea(reversed), -6.0);
}

TEST(GeometryTest, FindsTheCrossingOfABowtie) {
  const Polygon bowtie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const auto crossing = FindSelfIntersection(bowtie);
  ASSERT_TRUE(crossing.has_value());
  EXPECT_EQ(crossing->first, 0);   // (0,0)-(1,1)
  EXPECT_EQ(crossing->second, 2);  // (1,0)-(0,1)
}

TEST(GeometryTest, SimplePolygonsHaveNoSelfIntersection) {
  EXPECT_FALSE(FindSelfIntersection({{0, 0}, {1, 0}, {0.5, 0.8}}));
  // A concave "C" shape.
  EXPECT_FALSE(
      FindSelfIntersection({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}}));
}

TEST(GeometryTest, RepeatedVertexAndFoldBackAreNotSimple) {
  EXPECT_TRUE(FindSelfIntersection({{0, 0}, {1, 0}, {1, 0}, {0, 1}}));
  // The second edge runs back over the first.
  EXPECT_TRUE(FindSelfIntersection({{0, 0}, {2, 0}, {1, 0}, {1, 1}}));
  // A polygon touching itself at a vertex.
  EXPECT_TRUE(FindSelfIntersection({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}));
}

TEST(GeometryTest, PointInPolygonUsesInteriors) {
  const Polygon concave{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}};
  EXPECT_TRUE(PointInPolygon({0.5, 1.5}, concave));
  EXPECT_FALSE(PointInPolygon({2.0, 1.5}, concave));  // in the notch
  EXPECT_FALSE(PointInPolygon({-1.0, 1.5}, concave));
}

TEST(GeometryTest, RaySegmentDistanceMatchesClosedForm) {
  // A wall x = 2 from y = -2 to 2; a ray from the origin at 30 degrees meets it at 2 / cos 30.
  const double angle = M_PI / 6.0;
  const Vec2 dir(std::cos(angle), std::sin(angle));
  EXPECT_NEAR(RaySegmentDistance({0, 0}, dir, {2, -2}, {2, 2}), 2.0 / std::cos(angle), 1e-12);
  // Behind the ray, parallel to it, or past the segment's end: no hit.
  EXPECT_EQ(RaySegmentDistance({0, 0}, {-1, 0}, {2, -1}, {2, 1}), kInfinity);
  EXPECT_EQ(RaySegmentDistance({0, 0}, {0, 1}, {2, -1}, {2, 1}), kInfinity);
  EXPECT_EQ(RaySegmentDistance({0, 0}, Vec2(1, 1).normalized(), {2, -1}, {2, 1}), kInfinity);
}

TEST(GeometryTest, RayCircleDistanceMatchesClosedForm) {
  // Circle r = 0.5 at (3, 0.3): along +x the entry is at x = 3 - sqrt(0.25 - 0.09) = 2.6.
  EXPECT_NEAR(RayCircleDistance({0, 0}, {1, 0}, {3, 0.3}, 0.5), 2.6, 1e-12);
  EXPECT_EQ(RayCircleDistance({0, 0}, {1, 0}, {3, 0.6}, 0.5), kInfinity);
  EXPECT_EQ(RayCircleDistance({0, 0}, {-1, 0}, {3, 0.3}, 0.5), kInfinity);
  // From the centre, the exit is one radius away.
  EXPECT_NEAR(RayCircleDistance({3, 0.3}, {0, 1}, {3, 0.3}, 0.5), 0.5, 1e-12);
}

TEST(GeometryTest, SegmentTouchesBoxIsExactOnDiagonals) {
  // The segment passes just beside the box corner (1, 1), then just through it.
  EXPECT_FALSE(SegmentTouchesBox({0, 2.01}, {2.01, 0}, {0, 0}, {1, 1}));
  EXPECT_TRUE(SegmentTouchesBox({0, 1.99}, {1.99, 0}, {0, 0}, {1, 1}));
  EXPECT_TRUE(SegmentTouchesBox({0.2, 0.2}, {0.3, 0.3}, {0, 0}, {1, 1}));  // inside
}

TEST(GeometryTest, BoxCornersTurnAboutTheCentre) {
  const Polygon corners = BoxCorners({1, 2}, 2.0, 1.0, M_PI / 2.0);
  ASSERT_EQ(corners.size(), 4u);
  EXPECT_NEAR(corners[0].x(), 1.5, 1e-12);  // local (-1, -0.5) turned by 90 degrees
  EXPECT_NEAR(corners[0].y(), 1.0, 1e-12);
  EXPECT_NEAR(SignedArea(corners), 2.0, 1e-12);
}

// A small turn by its Taylor series is the libm cosine and sine of the turned angle, to a few
// ulps, over every heading and every turn up to kSmallTurnRad.
TEST(GeometryTest, ASmallTurnIsTheCosineAndSineOfTheTurnedAngle) {
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double a = -M_PI + 2.0 * M_PI * i / 200000.0;  // a wrapped heading
    const double d = kSmallTurnRad * std::sin(1.7 * i);  // every turn in [-max, max]
    const Vec2 turned = TurnBySmallAngle(Vec2(std::cos(a), std::sin(a)), d);
    worst = std::max(worst,
                     (turned - Vec2(std::cos(a + d), std::sin(a + d))).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst, 1e-15);
  EXPECT_GT(worst, 0.0);  // it is a different computation: rounding shows
  // Past the series' range it would drift: one tenth of a radian is already off by more.
  const Vec2 far = TurnBySmallAngle({1.0, 0.0}, 1.0);
  EXPECT_GT(std::abs(far.x() - std::cos(1.0)), 1e-9);
}

}  // namespace
}  // namespace odolab::sim
