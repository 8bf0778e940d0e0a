// Tests for mapper/carmen_log.h.
#include "mapper/carmen_log.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>

#include "mapper/base/input_error.h"
#include "tests/temp_files.h"

namespace odolab::mapper {
namespace {

std::string Repeat(const std::string& value, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += value + " ";
  return out;
}

// A PARAM value with a space, as the published fhw-corrected.log has one: the last two fields are
// the host and the timestamp, the value what lies between.
TEST(CarmenLogTest, AParamValueMayHoldSpaces) {
  const auto dir = odolab::testing::FreshDir();
  const std::string path =
      odolab::testing::WriteFile(dir / "fhw.log",
                                 "PARAM robot_frontlaser_offset 0.0 nohost 0\n"
                                 "PARAM laser_frontlaser_resolution 1 0.0 nohost 0\n"
                                 "PARAM robot_front_laser_max 50.0\n");
  const CarmenLog log = ReadCarmenLog(path);
  EXPECT_EQ(log.params.at("robot_frontlaser_offset").value, "0.0");
  EXPECT_EQ(log.params.at("laser_frontlaser_resolution").value, "1 0.0");
  EXPECT_EQ(log.params.at("laser_frontlaser_resolution").line, 2);
  EXPECT_EQ(log.params.at("robot_front_laser_max").value, "50.0");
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
  EXPECT_EQ(log.other_lines, 0);
  ASSERT_EQ(log.params.count("robot_frontlaser_offset"), 1u);
  EXPECT_EQ(log.params.at("robot_frontlaser_offset").value, "0.0");
  EXPECT_EQ(log.params.at("robot_frontlaser_offset").line, 2);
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

// Real logs mark a no-return at 50, 51.x, 32.76 or 81.83 m: the log's own PARAM says which,
// wherever it stands in the file; an explicit option beats it; without either, CARMEN's guess.
TEST(CarmenLogTest, FlaserNoReturnRangeComesFromTheLogsParam) {
  const auto dir = odolab::testing::FreshDir();
  const std::string body = "FLASER 3 49.99 50 51.1 0 0 0 0 0 0 1 h 1\n";
  const std::string with_param = odolab::testing::WriteFile(
      dir / "p.log", body + "PARAM robot_front_laser_max 50.0 nohost 0\n");
  const CarmenLog log = ReadCarmenLog(with_param);
  EXPECT_DOUBLE_EQ(log.front_max_range.m, 50.0);
  EXPECT_EQ(log.front_max_range.source, "PARAM robot_front_laser_max (line 2)");
  const auto& r = log.scans[0].scan.ranges_m;
  EXPECT_FLOAT_EQ(r[0], 49.99f);
  EXPECT_TRUE(std::isinf(r[1]));  // a reading written as the maximum is a no-return
  EXPECT_TRUE(std::isinf(r[2]));
  EXPECT_DOUBLE_EQ(log.scans[0].scan.range_max_m, 50.0);

  CarmenOptions options;
  options.front_max_range_m = 60.0;
  const CarmenLog flagged = ReadCarmenLog(with_param, options);
  EXPECT_EQ(flagged.front_max_range.source, "--max-range");
  EXPECT_FLOAT_EQ(flagged.scans[0].scan.ranges_m[2], 51.1f);

  const CarmenLog guessed = ReadCarmenLog(odolab::testing::WriteFile(dir / "g.log", body));
  EXPECT_DOUBLE_EQ(guessed.front_max_range.m, kCarmenGuessedMaxRangeM);
  EXPECT_FLOAT_EQ(guessed.scans[0].scan.ranges_m[2], 51.1f);

  try {
    ReadCarmenLog(odolab::testing::WriteFile(
        dir / "bad.log", body + "\nPARAM robot_front_laser_max fifty nohost 0\n"));
    ADD_FAILURE() << "a bad PARAM value was accepted";
  } catch (const base::InputError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_NE(std::string(e.what()).find("robot_front_laser_max"), std::string::npos) << e.what();
  }
}

std::string Gzip(const std::filesystem::path& path, const std::string& text) {
  gzFile out = gzopen(path.string().c_str(), "wb");
  gzwrite(out, text.data(), static_cast<unsigned>(text.size()));
  gzclose(out);
  return path.string();
}

// The data sets are published gzipped: read as they are, line numbers and all; a truncated
// download is an error naming the file, never a shorter log.
TEST(CarmenLogTest, GzippedLogsReadLikePlainOnesAndTruncationIsAnError) {
  const auto dir = odolab::testing::FreshDir();
  std::string text = "# a log\n";
  for (int i = 0; i < 2000; ++i) {
    text += "ODOM " + std::to_string(i * 0.01) + " 0 0 0 0 0 " + std::to_string(i) + " h 0\n";
  }
  text += "FLASER 3 1 2 3 0 0 0 0 0 0 5000 h 5000";  // no newline at the end
  const CarmenLog plain = ReadCarmenLog(odolab::testing::WriteFile(dir / "a.log", text));
  const std::string gz = Gzip(dir / "a.log.gz", text);
  const CarmenLog packed = ReadCarmenLog(gz);
  ASSERT_EQ(packed.odometry.size(), 2000u);
  ASSERT_EQ(packed.scans.size(), 1u);
  EXPECT_EQ(packed.scans[0].line, plain.scans[0].line);
  EXPECT_EQ(packed.scans[0].line, 2002);
  EXPECT_DOUBLE_EQ(packed.odometry.back().pose.x_m, plain.odometry.back().pose.x_m);

  const std::string bytes = odolab::testing::ReadAll(gz);
  const std::string cut =
      odolab::testing::WriteFile(dir / "cut.log.gz", bytes.substr(0, bytes.size() / 2));
  try {
    ReadCarmenLog(cut);
    ADD_FAILURE() << "a truncated gzip file was read";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.log.gz"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gzip"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace odolab::mapper

namespace odolab::mapper {
namespace {

// Lines end in LF, CRLF or a lone CR (old Mac files): 20 scans are 20 scans in each, and a line
// that holds more fields than its layout is an error, never silently cut.
TEST(CarmenLogTest, EveryLineEndingReadsTheSameScansAndExtraFieldsAreAnError) {
  const auto dir = odolab::testing::FreshDir();
  std::vector<std::string> lines;
  for (int i = 0; i < 20; ++i) {
    lines.push_back("FLASER 3 1.0 2.0 3.0 " + std::to_string(i) + " 0 0 " + std::to_string(i) +
                    " 0 0 " + std::to_string(i) + ".5 host 0.1");
  }
  for (const std::string& end : {std::string("\n"), std::string("\r\n"), std::string("\r")}) {
    std::string text;
    for (const std::string& line : lines) text += line + end;
    const CarmenLog log =
        ReadCarmenLog(odolab::testing::WriteFile(dir / "log.txt", text.substr(0, text.size() - 1)));
    ASSERT_EQ(log.scans.size(), 20u) << "line end of " << end.size() << " bytes";
    for (int i = 0; i < 20; ++i) {
      EXPECT_EQ(log.scans[i].line, i + 1);
      EXPECT_DOUBLE_EQ(log.scans[i].laser_pose.x_m, i);
    }
  }
  const std::string extra = odolab::testing::WriteFile(dir / "extra.log", lines[0] + " 7\n");
  try {
    ReadCarmenLog(extra);
    FAIL();
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":1: FLASER: expected at most 14 fields"),
              std::string::npos)
        << e.what();
  }
  // A FIFO would block: it is refused, not read.
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_THROW(ReadCarmenLog((dir / "fifo").string()), base::InputError);
}

}  // namespace
}  // namespace odolab::mapper
