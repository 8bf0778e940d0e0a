// Tests for mapper/carmen_log.h.
#include "mapper/carmen_log.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mapper/base/input_error.h"
#include "tests/temp_files.h"

namespace odolab::mapper {
namespace {

std::string Repeat(const std::string& value, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += value + " ";
  return out;
}

TEST(CarmenLogTest, ReadsFlaserOdomAndRobotLaserLines) {
  const auto dir = odolab::testing::FreshDir();
  const std::string path = odolab::testing::WriteFile(
      dir / "log.clf",
      "# CARMEN Logfile\n"
      "PARAM robot_frontlaser_offset 0.0\n"
      "ODOM 1.0 2.0 0.5 0.1 0.2 0 10.5 host 10.5\n"
      "FLASER 180 " +
          Repeat("1.5", 179) +
          "81.83 0.6 -0.03 -0.35 0.6 -0.03 -0.35 12.25 host 12.25\n"
          "ROBOTLASER1 0 -1.570796 3.141593 0.017453 80.0 0.01 0 3 1.0 2.0 81.91 0 "
          "0.1 0.2 0.3 0.4 0.5 0.6 0 0 0 0 0 11.0 host 11.0\n");
  const CarmenLog log = ReadCarmenLog(path);
  ASSERT_EQ(log.scans.size(), 2u);
  ASSERT_EQ(log.odometry.size(), 1u);
  EXPECT_EQ(log.other_lines, 1);
  // Sorted by time: the ROBOTLASER1 (11.0) before the FLASER (12.25).
  const CarmenScan& robot = log.scans[0];
  EXPECT_EQ(robot.message, "ROBOTLASER1");
  EXPECT_EQ(robot.line, 5);
  EXPECT_EQ(robot.scan.ranges_m.size(), 3u);
  EXPECT_NEAR(robot.scan.angle_min_rad, -1.570796, 1e-12);
  EXPECT_NEAR(robot.scan.angle_increment_rad, 0.017453, 1e-12);
  EXPECT_DOUBLE_EQ(robot.scan.range_max_m, 80.0);
  EXPECT_DOUBLE_EQ(robot.laser_pose.x_m, 0.1);
  EXPECT_DOUBLE_EQ(robot.robot_pose.yaw_rad, 0.6);
  const CarmenScan& flaser = log.scans[1];
  EXPECT_EQ(flaser.message, "FLASER");
  EXPECT_EQ(flaser.scan.ranges_m.size(), 180u);
  EXPECT_NEAR(flaser.scan.angle_min_rad, -M_PI / 2, 1e-15);
  EXPECT_NEAR(flaser.scan.angle_increment_rad, M_PI / 180, 1e-15);  // -90 .. +89 degrees
  EXPECT_GE(flaser.scan.ranges_m[179], flaser.scan.range_max_m);    // 81.83: a no-return
  EXPECT_DOUBLE_EQ(flaser.laser_pose.x_m, 0.6);
  EXPECT_DOUBLE_EQ(flaser.timestamp_s, 12.25);
  EXPECT_DOUBLE_EQ(log.odometry[0].pose.y_m, 2.0);
  EXPECT_DOUBLE_EQ(log.odometry[0].tv_mps, 0.1);
}

TEST(CarmenLogTest, BeamGeometryFollowsCarmensGuesses) {
  double start, increment;
  GuessFlaserGeometry(181, start, increment);
  EXPECT_NEAR(start + 180 * increment, M_PI / 2, 1e-12);  // -90 .. +90
  GuessFlaserGeometry(361, start, increment);
  EXPECT_NEAR(increment, M_PI / 360, 1e-15);
  GuessFlaserGeometry(360, start, increment);
  EXPECT_NEAR(start + 359 * increment, M_PI / 2 - M_PI / 360, 1e-12);  // -90 .. +89.5
}

TEST(CarmenLogTest, MalformedLinesNameTheirLine) {
  const auto dir = odolab::testing::FreshDir();
  const struct {
    std::string text;
    int line;
    std::string fragment;
  } cases[] = {
      {"ODOM 1 2 3\n", 1, "expected at least 8 fields"},
      {"ODOM 1 2 x 0 0 0 1 h 1\n", 1, "'x' is not a finite number"},
      {"\nFLASER 3 1 2\n", 2, "expected at least 12 fields"},
      {"FLASER 2.5 1 2 3 4 5 6 7 8 9 h 9\n", 1, "whole number"},
      {"FLASER 2 1 nan 0 0 0 0 0 0 9 h 9\n", 1, "not a finite number"},
      {"ROBOTLASER1 0 0 3 0.01 0 0.01 0 1 1 0 0 0 0 0 0 0 0 0 0 0 0 1 h 1\n", 1,
       "maximum_range must be > 0"},
  };
  for (const auto& c : cases) {
    const std::string path = odolab::testing::WriteFile(dir / "bad.clf", c.text);
    try {
      ReadCarmenLog(path);
      ADD_FAILURE() << c.text;
    } catch (const base::InputError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ReadCarmenLog((dir / "missing.clf").string()), base::InputError);
}

}  // namespace
}  // namespace odolab::mapper
