// Tests for the shipped worlds/ data, against the reference geometry (../shared/reference).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/lidar.h"
#include "sim/ray_caster.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"
#include "tools/lab/resolve.h"

namespace odolab::tools {
namespace {

TEST(ShippedWorldsTest, EveryWorldAndRobotLoads) {
  const std::vector<std::string> worlds = ShippedNames(".");
  for (const char* name :
       {"turtlebot3_world", "turtlebot3_house", "calibration_hall", "office_corridors", "empty"}) {
    EXPECT_NE(std::find(worlds.begin(), worlds.end(), name), worlds.end()) << name;
  }
  for (const std::string& name : worlds) {
    SCOPED_TRACE(name);
    const sim::WorldSpec world = sim::LoadWorldSpec(ResolveWorld(name));
    const sim::WorldGeometry geometry = sim::BuildWorldGeometry(world);
    EXPECT_TRUE(geometry.bounds.Contains({world.spawn.x_m, world.spawn.y_m}));
    EXPECT_FALSE(sim::IsInsideSolid(geometry, {world.spawn.x_m, world.spawn.y_m}));
  }
  for (const std::string& name : ShippedNames("robots")) {
    EXPECT_NO_THROW(sim::LoadRobotSpec(ResolveRobot(name))) << name;
  }
}

// From the Lab III spawn, the walls and pillars of turtlebot3_world are where worlds.md puts them.
TEST(ShippedWorldsTest, Turtlebot3WorldMatchesTheReferenceGeometry) {
  const sim::WorldGeometry geometry =
      sim::BuildWorldGeometry(sim::LoadWorldSpec(ResolveWorld("turtlebot3_world")));
  const sim::RayCaster caster(geometry);
  // Flat wall faces at y = +-2.54 (seen from x = 0.5, between the limb notches).
  EXPECT_NEAR(caster.Cast({0.5, 0}, {0, 1}, 10), 2.54, 1e-9);
  EXPECT_NEAR(caster.Cast({0.5, 0}, {0, -1}, 10), 2.54, 1e-9);
  // Pillar (1.1, 0) r 0.15 and (0, 0) r 0.15 on either side of the spawn.
  EXPECT_NEAR(caster.Cast({0.5, 0}, {1, 0}, 10), 0.45, 1e-9);
  EXPECT_NEAR(caster.Cast({0.5, 0}, {-1, 0}, 10), 0.35, 1e-9);
  // The head cuts the +x corner back to x = 2.3268 and the wall vertex is at x = -2.9329.
  EXPECT_NEAR(caster.Cast({1.7, 0}, {1, 0}, 10), 2.3268 - 1.7, 1e-9);
  EXPECT_NEAR(caster.Cast({-1.7, 0}, {-1, 0}, 10), 2.9329 - 1.7, 1e-9);
  // A limb notch reaches down to y = 2.0015 between x = 1.3967 and 2.2033.
  EXPECT_NEAR(caster.Cast({1.6, 0.5}, {0, 1}, 10), 2.0015 - 0.5, 1e-9);
  EXPECT_NEAR(caster.Cast({-1.6, -0.5}, {0, -1}, 10), 2.0015 - 0.5, 1e-9);
}

TEST(ShippedWorldsTest, HouseMarksItsApproximations) {
  const sim::WorldSpec house = sim::LoadWorldSpec(ResolveWorld("turtlebot3_house"));
  int approximate = 0;
  for (const sim::Obstacle& obstacle : house.obstacles) approximate += obstacle.approximate;
  EXPECT_EQ(approximate, 4);  // mailbox, two trash cans, the marble table
  EXPECT_GE(house.obstacles.size(), 55u);
  // The outer wall Wall_94 runs along y = -5.275 between x = 4.825 and 7.575 (0.15 thick).
  const sim::RayCaster caster(sim::BuildWorldGeometry(house));
  EXPECT_NEAR(caster.Cast({6.0, -4.0}, {0, -1}, 10), 5.275 - 0.075 - 4.0, 1e-9);
}

TEST(ShippedWorldsTest, CalibrationHallHasRoomAndFrictionZones) {
  const sim::WorldSpec hall = sim::LoadWorldSpec(ResolveWorld("calibration_hall"));
  const sim::WorldGeometry geometry = sim::BuildWorldGeometry(hall);
  EXPECT_GE(geometry.bounds.max.x() - geometry.bounds.min.x(), 25.0);
  EXPECT_GE(geometry.bounds.max.y() - geometry.bounds.min.y(), 25.0);
  EXPECT_DOUBLE_EQ(sim::FrictionAt(hall, {0, 0}), 0.8);      // tile
  EXPECT_DOUBLE_EQ(sim::FrictionAt(hall, {0, -6.5}), 0.05);  // ice
  EXPECT_DOUBLE_EQ(sim::FrictionAt(hall, {0, 6.5}), 0.5);    // carpet
  // A 10 m straight run from the spawn stays on tile, far from the walls.
  for (double x = hall.spawn.x_m; x <= hall.spawn.x_m + 10.0; x += 0.5) {
    EXPECT_DOUBLE_EQ(sim::FrictionAt(hall, {x, hall.spawn.y_m}), 0.8);
  }
}

}  // namespace
}  // namespace odolab::tools
