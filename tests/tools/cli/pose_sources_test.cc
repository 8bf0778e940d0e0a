// Tests for the pose sources of `odolab map` (tools/lab/pose_estimator.h, tools/cli/map_command.h):
// the slippery floor's drift corrected by the scan matcher and by the EKF with the world's four
// beacons, scored against the truth; the chosen source as the top-level keys; the bad inputs.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <tuple>

#include "mapper/base/input_error.h"
#include "tests/temp_files.h"
#include "tools/cli/drive.h"
#include "tools/cli/map_command.h"
#include "tools/lab/scenario.h"

namespace odolab::tools {
namespace {

nlohmann::json Map(const std::string& scenario, const std::filesystem::path& out,
                   const std::string& sources, std::vector<Override> overrides = {}) {
  MapCommandOptions options;
  options.scenario = scenario;
  options.out_dir = out.string();
  options.pose_source = sources;
  options.overrides = std::move(overrides);
  std::ostringstream log;
  return RunMapCommand(options, log);
}

double F1(const nlohmann::json& source) { return source["occupied_tol1"]["f1"].get<double>(); }
double Ate(const nlohmann::json& source) {
  return source["trajectory"]["ate_rmse_m"].get<double>();
}

std::string Bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Issue 18's acceptance on the slippery floor (mu 0.1, the robot pinned against a pillar for
// 17.6 s with its wheels turning): odometry drifts by a metre; the scan-matched and the fused
// maps score F1 (1 cell) >= 0.9 with ATE <= 5 cm; the EKF on the beacons alone (its heading from
// the gyro, its ranges upper bounds) has ATE <= 10 cm with its NEES within the 95 % bounds on at
// least 90 % of the steps.
TEST(PoseSourcesTest, TheSlipperyFloorsDriftIsCorrected) {
  const auto dir = odolab::testing::FreshDir();
  const nlohmann::json m = Map("slippery", dir, "all");
  const nlohmann::json& by = m["pose_sources"];
  ASSERT_EQ(by.size(), 5u) << by.dump();
  EXPECT_LT(F1(by["odometry"]), 0.3);
  EXPECT_GT(Ate(by["odometry"]), 1.0);
  for (const char* corrected : {"scan_matching", "ekf+scan_matching"}) {
    EXPECT_GE(F1(by[corrected]), 0.9) << corrected;
    EXPECT_LE(Ate(by[corrected]), 0.05) << corrected;
    EXPECT_GT(by[corrected]["scan_matches"]["matched"].get<int>(), 200) << corrected;
  }
  EXPECT_LE(Ate(by["ekf"]), 0.10);
  EXPECT_GE(by["ekf"]["nees"]["in_bounds"].get<double>(), 0.90);
  EXPECT_GE(F1(by["ekf"]), 0.9);
  // The ranges longer than predicted are not used (1711 valid ranges in all).
  EXPECT_GT(by["ekf"]["beacon_ranges"]["used"].get<int>(), 300);
  EXPECT_GT(by["ekf"]["beacon_ranges"]["rejected"].get<int>(), 1000);
  EXPECT_GT(by["ekf"]["nees"]["steps"].get<int>(), 1000);
  EXPECT_NEAR(by["ekf"]["nees"]["bounds_95"][0].get<double>(), 0.2158, 1e-4);
  EXPECT_NEAR(by["ekf"]["nees"]["bounds_95"][1].get<double>(), 9.3484, 1e-4);
  // The truth scores itself perfectly, and the top level is the first source's (odometry).
  EXPECT_EQ(Ate(by["truth"]), 0.0);
  EXPECT_EQ(m["pose_source"], "odometry");
  EXPECT_EQ(m["occupied_tol1"], by["odometry"]["occupied_tol1"]);
  EXPECT_EQ(m["trajectory"], by["odometry"]["trajectory"]);
  EXPECT_EQ(m["truth_poses"]["occupied_tol1"], by["truth"]["occupied_tol1"]);
  // Every source's map is written, and compare.png holds one panel per source, two a row.
  for (const char* stem :
       {"map", "map_true_poses", "map_ekf", "map_scan_matching", "map_ekf_scan_matching"}) {
    EXPECT_FALSE(cv::imread((dir / (std::string(stem) + ".pgm")).string()).empty()) << stem;
  }
  const cv::Mat single = cv::imread((dir / "map.png").string());
  const cv::Mat compare = cv::imread((dir / "compare.png").string());
  ASSERT_FALSE(compare.empty());
  EXPECT_GE(compare.cols, 2 * single.cols);
  EXPECT_GE(compare.rows, 3 * single.rows);
}

// With the scan matcher named first its map is map.*, its scores the top level; the map is
// the one a run of that source alone builds, byte for byte (the other maps do not disturb it).
TEST(PoseSourcesTest, TheFirstSourceNamedIsTheMap) {
  const auto dir = odolab::testing::FreshDir();
  const nlohmann::json both = Map("tour", dir / "both", "scan_matching,odometry");
  const nlohmann::json alone = Map("tour", dir / "alone", "scan_matching");
  EXPECT_EQ(both["pose_source"], "scan_matching");
  EXPECT_EQ(both["occupied_tol1"], both["pose_sources"]["scan_matching"]["occupied_tol1"]);
  EXPECT_EQ(both["trajectory"], alone["trajectory"]);
  EXPECT_FALSE(both.contains("truth_poses"));
  EXPECT_EQ(Bytes(dir / "both" / "map.pgm"), Bytes(dir / "alone" / "map.pgm"));
  EXPECT_TRUE(std::filesystem::exists(dir / "both" / "map_odometry.pgm"));
  EXPECT_FALSE(std::filesystem::exists(dir / "alone" / "map_odometry.pgm"));
  // The scenario's key chooses it too.
  const nlohmann::json by_key =
      Map("tour", dir / "key", "", {{"mapper.pose_source", "scan_matching"}});
  EXPECT_EQ(by_key["pose_source"], "scan_matching");
  EXPECT_EQ(Bytes(dir / "key" / "map.pgm"), Bytes(dir / "alone" / "map.pgm"));
}

// The scan matcher on a `drive` recording of the slippery loop, fed its odometry.csv, and the
// EKF, fed it and the beacons.csv, give the live run's maps and scores (the files hold 6 and 9
// decimals: the same to a millimetre).
TEST(PoseSourcesTest, EstimatorsOnARecordingMatchTheLiveRun) {
  const auto dir = odolab::testing::FreshDir();
  DriveOptions drive;
  drive.world = "turtlebot3_world";
  drive.script = "lab_loop";
  drive.out_dir = (dir / "recording").string();
  drive.seed = 1;
  drive.overrides = {{"floor.mu", "0.1"}, {"robot.caster_type", "sliding"}};
  std::ostringstream log;
  RunDrive(drive, log);
  const nlohmann::json live = Map("slippery", dir / "live", "scan_matching,ekf");
  MapCommandOptions from;
  from.from = drive.out_dir;
  from.out_dir = (dir / "from").string();
  from.pose_source = "scan_matching,ekf";
  // The slippery scenario's beliefs about its wheels, gyro and beacons, as the user sets them.
  from.overrides = {{"mapper.ekf.wheel_noise", "0.6"},  {"mapper.ekf.slip_fraction", "0.05"},
                    {"mapper.ekf.range_stddev", "0.1"}, {"mapper.ekf.ranges", "upper_bound"},
                    {"mapper.ekf.heading", "gyro"},     {"mapper.ekf.gyro_noise", "0.002"}};
  const nlohmann::json recorded = RunMapCommand(from, log);
  EXPECT_EQ(recorded["scans"], live["scans"]);
  EXPECT_NEAR(F1(recorded), F1(live), 1e-3);
  EXPECT_NEAR(Ate(recorded), Ate(live), 1e-3);
  EXPECT_LE(Ate(recorded), 0.05);
  const nlohmann::json& ekf = recorded["pose_sources"]["ekf"];
  const nlohmann::json& live_ekf = live["pose_sources"]["ekf"];
  EXPECT_NEAR(Ate(ekf), Ate(live_ekf), 1e-6);
  EXPECT_NEAR(F1(ekf), F1(live_ekf), 0.01);
  // The same ranges, and the same ones gated out (but for a range on the gate's edge).
  for (const char* count : {"used", "rejected"}) {
    EXPECT_NEAR(ekf["beacon_ranges"][count].get<int>(), live_ekf["beacon_ranges"][count].get<int>(),
                2)
        << count;
  }
  EXPECT_GT(ekf["beacon_ranges"]["used"].get<int>(), 300);
  EXPECT_NEAR(ekf["nees"]["in_bounds"].get<double>(), live_ekf["nees"]["in_bounds"].get<double>(),
              0.01);
  EXPECT_LE(Ate(ekf), 0.10);
  // Without gyro.csv the gyro's heading is refused, naming the recording.
  std::filesystem::remove(std::filesystem::path(drive.out_dir) / "gyro.csv");
  try {
    RunMapCommand(from, log);
    ADD_FAILURE();
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no gyro.csv"), std::string::npos) << e.what();
  }
}

// The EKF from a recording: a recording without beacons.csv, and bad rows in it or in gyro.csv,
// each one message naming the file, line and key.
TEST(PoseSourcesTest, BadBeaconAndGyroFilesAreNamed) {
  const auto dir = odolab::testing::FreshDir();
  DriveOptions drive;
  drive.world = "turtlebot3_world";
  drive.script_text = "steps:\n  - {wait_s: 0.5}\n  - {straight_m: 0.3, speed_mps: 0.2}\n";
  drive.out_dir = (dir / "recording").string();
  std::ostringstream log;
  RunDrive(drive, log);
  const std::filesystem::path csv = dir / "recording" / "beacons.csv";
  const std::string good = Bytes(csv);
  MapCommandOptions from;
  from.from = drive.out_dir;
  from.out_dir = (dir / "out").string();
  from.pose_source = "ekf";
  // The recording's own file maps.
  const nlohmann::json ok = RunMapCommand(from, log);
  EXPECT_GT(ok["pose_sources"]["ekf"]["beacon_ranges"]["used"].get<int>(), 20);
  const std::size_t row2 = good.find('\n') + 1;  // the first data row
  const std::string header = good.substr(0, row2);
  for (const auto& [text, line, key, fragment] :
       {std::tuple{std::string("t,anchor,range\n0,A0,1\n"), 1, "", "expected the header"},
        std::tuple{header + "0.1,A0,1.0,1.0\n", 2, "", "expected 5 fields, got 4"},
        std::tuple{header + "0.1,A0,x,1.0,1\n", 2, "range_m", "'x' is not a finite number"},
        std::tuple{header + "0.1,A0,-1,1.0,1\n", 2, "range_m", "cannot be negative"},
        std::tuple{header + "0.1,A0,1,1.0,2\n", 2, "line_of_sight", "expected 0 or 1"},
        std::tuple{header + "0.2,A0,1,1,1\n0.1,A0,1,1,1\n", 3, "t_s", "time steps backwards"},
        std::tuple{header + "0.1,pole,1,1,1\n", 2, "anchor", "has no anchor 'pole'"},
        std::tuple{header + "0.1,A0,1,1,1\n0.1,A0,1,1,1\n", 3, "anchor", "ranged twice"},
        std::tuple{std::string("t_s,anchor,range_m\n"), 0, "", "no ranges"}}) {
    odolab::testing::WriteFile(csv, text);
    try {
      RunMapCommand(from, log);
      ADD_FAILURE() << text;
    } catch (const base::InputError& e) {
      EXPECT_EQ(e.file(), csv.string()) << text;
      EXPECT_EQ(e.line(), line) << text;
      EXPECT_EQ(e.key(), key) << text;
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
  // gyro.csv's rows, read for mapper.ekf.heading gyro.
  const std::filesystem::path gyro = dir / "recording" / "gyro.csv";
  odolab::testing::WriteFile(csv, good);
  from.overrides = {{"mapper.ekf.heading", "gyro"}};
  EXPECT_GT(RunMapCommand(from, log)["pose_sources"]["ekf"]["beacon_ranges"]["used"].get<int>(),
            20);
  const std::string gyro_header = "t_s,yaw_rate_radps,true_yaw_rate_radps\n";
  for (const auto& [text, line, key, fragment] :
       {std::tuple{std::string("t,rate\n0.1,0\n"), 1, "", "expected the header"},
        std::tuple{gyro_header + "0.1,0.2\n", 2, "", "expected 3 fields, got 2"},
        std::tuple{gyro_header + "0.1,fast,0\n", 2, "yaw_rate_radps", "'fast' is not a finite"},
        std::tuple{gyro_header + "0.1,0,0\n0.1,0,0\n", 3, "t_s", "time must increase"}}) {
    odolab::testing::WriteFile(gyro, text);
    try {
      RunMapCommand(from, log);
      ADD_FAILURE() << text;
    } catch (const base::InputError& e) {
      EXPECT_EQ(e.file(), gyro.string()) << text;
      EXPECT_EQ(e.line(), line) << text;
      EXPECT_EQ(e.key(), key) << text;
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove(gyro);
  from.overrides.clear();
  // The three-column form a user's own code may write is read.
  odolab::testing::WriteFile(csv, "t_s,anchor,range_m\n0.1,A0,\n0.2,A0,1.5\n");
  EXPECT_NO_THROW(RunMapCommand(from, log));
  // No beacons.csv: the EKF is refused, naming the recording.
  std::filesystem::remove(csv);
  try {
    RunMapCommand(from, log);
    ADD_FAILURE();
  } catch (const base::InputError& e) {
    EXPECT_EQ(e.file(), "--pose-source");
    EXPECT_NE(std::string(e.what()).find("has no beacons.csv"), std::string::npos) << e.what();
  }
}

// A pose source that is none of them, named twice, or needing beacons a world lacks; an EKF
// belief out of range: one message naming the flag, or the file, line and key.
TEST(PoseSourcesTest, BadPoseSourcesNameTheFlagOrKey) {
  const auto dir = odolab::testing::FreshDir();
  for (const auto& [scenario, sources, fragment] :
       {std::tuple{"tour", "kalman", "'kalman' is none of them"},
        std::tuple{"tour", "odometry,ekf,odometry", "names odometry twice"},
        std::tuple{"tour", "odometry,", "'' is none of them"},
        std::tuple{"house", "ekf", "the world 'turtlebot3_house' has none"}}) {
    try {
      Map(scenario, dir / "out", sources);
      ADD_FAILURE() << sources;
    } catch (const base::InputError& e) {
      EXPECT_EQ(e.file(), "--pose-source");
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "metrics.json"));
  for (const auto& [key, value] :
       {std::pair{"mapper.pose_source", "kalman"}, std::pair{"mapper.ekf.range_stddev", "0"},
        std::pair{"mapper.ekf.wheel_noise", "-0.1"},
        std::pair{"mapper.ekf.slip_fraction", "lots"}}) {
    try {
      Map("tour", dir / "out", "", {{key, value}});
      ADD_FAILURE() << key << "=" << value;
    } catch (const base::InputError& e) {
      EXPECT_EQ(e.file(), "--set");
      EXPECT_EQ(e.key(), key);
    }
  }
  const std::string file = odolab::testing::WriteFile(
      dir / "s.yaml",
      "world: turtlebot3_world\npath: [[0, 0]]\nmapper:\n  pose_source: ekf\n  ekf:\n"
      "    wheel_noise: 0.1\n    range_stdev: 0.1\n");
  try {
    LoadScenario(file);
    ADD_FAILURE();
  } catch (const base::InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "mapper.ekf.range_stdev");
  }
  const std::string kind = odolab::testing::WriteFile(
      dir / "t.yaml", "world: turtlebot3_world\npath: [[0, 0]]\nmapper: {pose_source: gps}\n");
  try {
    LoadScenario(kind);
    ADD_FAILURE();
  } catch (const base::InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.key(), "mapper.pose_source");
    EXPECT_NE(std::string(e.what()).find("ekf+scan_matching"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace odolab::tools
