// Tests for sim/ray_caster.h: closed-form geometry, the brute-force reference, and Box2D.
#include "sim/ray_caster.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/box2d_world.h"
#include "sim/rng.h"
#include "sim/world_spec.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

// Box2D works in float: its hits agree with ours to float precision over a few metres.
constexpr double kBox2dToleranceM = 1e-4;

WorldGeometry Geometry(const std::string& yaml) {
  return BuildWorldGeometry(ParseWorldSpec(yaml, "inline.yaml", "."));
}

// A 4 m x 3 m room (inner faces at x = +-2, y = +-1.5), a pillar and a turned box.
constexpr char kRoom[] = R"(name: room
bounds: [-3, -3, 3, 3]
obstacles:
  - {type: wall, points: [[-2.05, -1.55], [2.05, -1.55], [2.05, 1.55], [-2.05, 1.55]], thickness: 0.1, closed: true}
  - {type: circle, center: [1.0, 0.5], radius: 0.25}
  - {type: box, center: [-1.0, -0.5], size: [0.4, 0.2], yaw: 0.7853981633974483}
)";

TEST(RayCasterTest, RangesToWallsMatchClosedForm) {
  const RayCaster caster(Geometry(kRoom));
  // From (0, 1) straight up to the wall face y = 1.5, and along +x at y = 1 to x = 2.
  EXPECT_NEAR(caster.Cast({0, 1}, {0, 1}, 3.5), 0.5, 1e-12);
  EXPECT_NEAR(caster.Cast({0, 1}, {1, 0}, 3.5), 2.0, 1e-12);
  // Diagonally from (0, 1.2) towards the upper-right: y = 1.5 is reached first at 0.3 * sqrt 2.
  EXPECT_NEAR(caster.Cast({0, 1.2}, Vec2(1, 1).normalized(), 3.5), 0.3 * std::sqrt(2.0), 1e-12);
}

TEST(RayCasterTest, RangeToCircleMatchesClosedForm) {
  const RayCaster caster(Geometry(kRoom));
  // From (0, 0.6) along +x: the circle (1, 0.5) r 0.25 is entered at x = 1 - sqrt(0.0625 - 0.01).
  EXPECT_NEAR(caster.Cast({0, 0.6}, {1, 0}, 3.5), 1.0 - std::sqrt(0.0525), 1e-12);
}

TEST(RayCasterTest, RangeToTurnedBoxMatchesClosedForm) {
  const RayCaster caster(Geometry(kRoom));
  // The box's corner along its local +x axis lies at centre + 0.2 (cos 45, sin 45); a ray along the
  // box's long diagonal direction from far away along that axis hits the short face at 0.2 out.
  const Vec2 axis(std::cos(M_PI / 4), std::sin(M_PI / 4));
  const Vec2 origin = Vec2(-1.0, -0.5) + 1.0 * axis;
  EXPECT_NEAR(caster.Cast(origin, -axis, 3.5), 0.8, 1e-12);
}

TEST(RayCasterTest, NothingWithinRangeIsInfinity) {
  const RayCaster caster(Geometry(kRoom));
  EXPECT_EQ(caster.Cast({0, 1}, {1, 0}, 1.9), kInfinity);
  EXPECT_NEAR(caster.Cast({0, 1}, {1, 0}, 2.0), 2.0, 1e-12);
  // An empty world, and a ray that starts outside the grid and points away.
  const RayCaster empty(Geometry("name: e\n"));
  EXPECT_EQ(empty.Cast({0, 0}, {1, 0}, 3.5), kInfinity);
  EXPECT_EQ(caster.Cast({10, 10}, {1, 0}, 3.5), kInfinity);
}

TEST(RayCasterTest, InsideSolidIsDetected) {
  const RayCaster caster(Geometry(kRoom));
  EXPECT_TRUE(caster.IsInsideSolid({1.0, 0.5}));    // pillar centre
  EXPECT_TRUE(caster.IsInsideSolid({2.03, 0.0}));   // in the wall
  EXPECT_TRUE(caster.IsInsideSolid({-1.0, -0.5}));  // box centre
  EXPECT_FALSE(caster.IsInsideSolid({0.0, 0.0}));
  EXPECT_FALSE(caster.IsInsideSolid({1.0, 0.76}));   // just outside the pillar
  EXPECT_FALSE(caster.IsInsideSolid({100.0, 0.0}));  // off the grid
}

// The fast traversal must return exactly what testing every primitive returns.
void ExpectMatchesBruteForce(const WorldGeometry& geometry, std::uint64_t seed, int rays) {
  const RayCaster caster(geometry);
  Rng rng(seed, "ray_caster_test");
  int hits = 0;
  for (int i = 0; i < rays; ++i) {
    const Vec2 origin(rng.Uniform(geometry.bounds.min.x(), geometry.bounds.max.x()),
                      rng.Uniform(geometry.bounds.min.y(), geometry.bounds.max.y()));
    const double angle = rng.Uniform(-M_PI, M_PI);
    const Vec2 dir(std::cos(angle), std::sin(angle));
    const double max_range = rng.Uniform(0.1, 8.0);
    const double fast = caster.Cast(origin, dir, max_range);
    const double reference = CastBruteForce(geometry, origin, dir, max_range);
    ASSERT_EQ(fast, reference) << "ray " << i << " from (" << origin.transpose() << ") at "
                               << angle;
    hits += std::isfinite(fast);
  }
  EXPECT_GT(hits, rays / 10) << "the sample should exercise hits";
}

TEST(RayCasterTest, MatchesBruteForceInTheShippedWorlds) {
  for (const char* name :
       {"turtlebot3_world", "turtlebot3_house", "office_corridors", "calibration_hall"}) {
    SCOPED_TRACE(name);
    ExpectMatchesBruteForce(BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld(name))),
                            11, 20000);
  }
}

TEST(RayCasterTest, MatchesBruteForceForEveryCellSize) {
  const WorldGeometry geometry =
      BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld("turtlebot3_world")));
  for (const double cell : {0.05, 0.13, 0.25, 1.0, 20.0}) {
    const RayCaster caster(geometry, cell);
    Rng rng(5, "cells");
    for (int i = 0; i < 3000; ++i) {
      const Vec2 origin(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
      const double angle = rng.Uniform(-M_PI, M_PI);
      const Vec2 dir(std::cos(angle), std::sin(angle));
      ASSERT_EQ(caster.Cast(origin, dir, 3.5), CastBruteForce(geometry, origin, dir, 3.5))
          << "cell " << cell << " ray " << i;
    }
  }
}

TEST(RayCasterTest, AxisAlignedRaysAlongCellBoundaries) {
  const WorldGeometry geometry = Geometry(kRoom);
  const RayCaster caster(geometry, 0.25);
  // Origins on grid lines (bounds start at -3, so multiples of 0.25 are boundaries).
  for (const Vec2& dir : {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)}) {
    for (double y = -1.25; y <= 1.25; y += 0.25) {
      const Vec2 origin(0.0, y);
      EXPECT_EQ(caster.Cast(origin, dir, 3.5), CastBruteForce(geometry, origin, dir, 3.5))
          << origin.transpose() << " dir " << dir.transpose();
    }
  }
}

// The fan path must return exactly what one Cast per ray returns: full turns and partial fans,
// any first angle (wrapping past 2 pi), any range.
TEST(RayCasterTest, CastFanMatchesCastPerRay) {
  for (const char* name : {"turtlebot3_world", "turtlebot3_house", "office_corridors"}) {
    SCOPED_TRACE(name);
    const WorldGeometry geometry =
        BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld(name)));
    const RayCaster caster(geometry);
    RayCaster::FanScratch scratch;
    Rng rng(21, "fan");
    for (int trial = 0; trial < 400; ++trial) {
      const Vec2 origin(rng.Uniform(geometry.bounds.min.x(), geometry.bounds.max.x()),
                        rng.Uniform(geometry.bounds.min.y(), geometry.bounds.max.y()));
      const int beams = trial % 2 == 0 ? 360 : 1 + static_cast<int>(rng.Uniform(0, 200));
      const double increment = trial % 2 == 0 ? 2 * M_PI / 360 : rng.Uniform(0.001, 0.03);
      const double first = rng.Uniform(-10.0, 10.0);
      const double max_range = rng.Uniform(0.2, 6.0);
      std::vector<Vec2> dirs;
      for (int k = 0; k < beams; ++k) {
        dirs.emplace_back(std::cos(first + k * increment), std::sin(first + k * increment));
      }
      std::vector<double> fan(beams);
      caster.CastFan(origin, first, increment, dirs, max_range, fan, scratch);
      for (int k = 0; k < beams; ++k) {
        ASSERT_EQ(fan[k], caster.Cast(origin, dirs[k], max_range))
            << "trial " << trial << " beam " << k << " origin " << origin.transpose();
      }
    }
  }
}

TEST(RayCasterTest, CastFanFromOnASurfaceOrInsideACircle) {
  const WorldGeometry geometry = Geometry(kRoom);
  const RayCaster caster(geometry);
  RayCaster::FanScratch scratch;
  for (const Vec2& origin : {Vec2(1.0, 0.5), Vec2(1.0, 0.75), Vec2(0.0, 1.5), Vec2(2.0, 0.0)}) {
    std::vector<Vec2> dirs;
    for (int k = 0; k < 360; ++k)
      dirs.emplace_back(std::cos(k * M_PI / 180), std::sin(k * M_PI / 180));
    std::vector<double> fan(360);
    caster.CastFan(origin, 0.0, M_PI / 180, dirs, 3.5, fan, scratch);
    for (int k = 0; k < 360; ++k) {
      ASSERT_EQ(fan[k], caster.Cast(origin, dirs[k], 3.5)) << origin.transpose() << " beam " << k;
    }
  }
}

// Box2D is a second, independent implementation of the same ray casts.
TEST(RayCasterTest, AgreesWithBox2dRayCast) {
  for (const char* name : {"turtlebot3_world", "turtlebot3_house"}) {
    SCOPED_TRACE(name);
    const WorldGeometry geometry =
        BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld(name)));
    const RayCaster caster(geometry);
    const Box2dWorld box2d(geometry);
    Rng rng(9, "box2d");
    int compared = 0;
    for (int i = 0; i < 5000; ++i) {
      const Vec2 origin(rng.Uniform(geometry.bounds.min.x(), geometry.bounds.max.x()),
                        rng.Uniform(geometry.bounds.min.y(), geometry.bounds.max.y()));
      if (caster.IsInsideSolid(origin)) continue;  // Box2D's one-sided chains see nothing there
      const double angle = rng.Uniform(-M_PI, M_PI);
      const Vec2 dir(std::cos(angle), std::sin(angle));
      const double ours = caster.Cast(origin, dir, 3.5);
      const double theirs = box2d.RayCast(origin, dir, 3.5);
      // Grazing hits within float precision of range_max may fall either side of it.
      if (std::abs(std::min(ours, 3.5) - 3.5) < kBox2dToleranceM) continue;
      if (std::isinf(ours)) {
        EXPECT_TRUE(std::isinf(theirs)) << "ray " << i << " Box2D " << theirs;
      } else {
        EXPECT_NEAR(theirs, ours, kBox2dToleranceM) << "ray " << i;
      }
      ++compared;
    }
    EXPECT_GT(compared, 2000) << "the sample should exercise free space";
  }
}

}  // namespace
}  // namespace odolab::sim

namespace odolab::sim {
namespace {

// A world 2 km across gets larger cells (at most 2^20 of them), and still the exact distance.
TEST(RayCasterTest, AWorldTwoKilometresAcrossCastsExactly) {
  const WorldGeometry geometry = BuildWorldGeometry(
      ParseWorldSpec("name: wide\nobstacles:\n  - {type: circle, center: [999, 999], radius: 1}\n"
                     "  - {type: circle, center: [-999, -999], radius: 1}\n",
                     "inline.yaml", "."));
  const RayCaster caster(geometry);
  const Vec2 dir = Vec2(1.0, 1.0).normalized();
  EXPECT_NEAR(caster.Cast({0.0, 0.0}, dir, 2000.0), 999.0 * std::sqrt(2.0) - 1.0, 1e-9);
  EXPECT_NEAR(caster.Cast({0.0, 0.0}, -dir, 2000.0), 999.0 * std::sqrt(2.0) - 1.0, 1e-9);
  EXPECT_TRUE(std::isinf(caster.Cast({0.0, 0.0}, {1.0, 0.0}, 2000.0)));
}

}  // namespace
}  // namespace odolab::sim
