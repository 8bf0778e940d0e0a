// Tests for tools/cli/drive.h and tools/lab/drive_script.h: `odolab drive` end to end, determinism.
#include "tools/cli/drive.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mapper/base/input_error.h"
#include "tests/temp_files.h"
#include "tools/lab/drive_script.h"

namespace odolab::tools {
namespace {

using odolab::testing::ReadAll;

// 64-bit FNV-1a of the bytes.
std::uint64_t Hash(const std::string& bytes, std::uint64_t hash = 0xcbf29ce484222325ULL) {
  for (const char c : bytes) hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return hash;
}

// From the Lab III spawn in turtlebot3_world: every kind of step, among the pillars.
constexpr char kScript[] = R"(steps:
  - {twist: [0.0, 0.5], duration_s: 1}
  - {rotate_turns: 0.17, yaw_rate_rps: 1.0}
  - {straight_m: 0.2, speed_mps: 0.2, stop_by: truth}
  - {waypoints: [[0.55, 0.55], [-0.55, 0.55]], speed_mps: 0.2, steer_by: odometry}
  - {wait_s: 0.5}
)";

DriveOptions Options(const std::filesystem::path& dir, const std::string& out) {
  DriveOptions options;
  options.world = "turtlebot3_world";
  options.script = odolab::testing::WriteFile(dir / "script.yaml", kScript);
  options.out_dir = (dir / out).string();
  options.seed = 3;
  return options;
}

// turtlebot3_world's four range beacons: every 10 Hz sample ranges every anchor, and the true
// range is the distance from the anchor to truth.csv's pose at that instant (a 30 Hz sample:
// k / 10 = 3k / 30). A world without beacons writes no beacons.csv, and removes an earlier one.
TEST(DriveTest, RecordsTheBeaconsRangesAtTheTruthsPoses) {
  const auto dir = odolab::testing::FreshDir();
  std::ostringstream log;
  RunDrive(Options(dir, "out"), log);
  std::map<long, std::array<double, 2>> truth;  // by t in ms
  {
    std::istringstream in(ReadAll(dir / "out" / "truth.csv"));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      double t, x, y, yaw;
      ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &x, &y, &yaw), 4);
      truth[std::lround(t * 1000)] = {x, y};
    }
  }
  const std::map<std::string, std::array<double, 2>> anchors = {
      {"A0", {-2.3, 0.9}}, {"A1", {-2.3, -0.9}}, {"A2", {1.9, -1.5}}, {"A3", {1.9, 1.5}}};
  std::istringstream in(ReadAll(dir / "out" / "beacons.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t_s,anchor,range_m,true_range_m,line_of_sight");
  int rows = 0, readings = 0, blocked = 0;
  while (std::getline(in, line)) {
    char id[8] = "";
    double t = 0.0, true_range = 0.0;
    int los = -1;
    const std::size_t comma = line.find(',', line.find(',') + 1);
    const std::string range = line.substr(comma + 1, line.find(',', comma + 1) - comma - 1);
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%2s,", &t, id), 2) << line;
    ASSERT_EQ(
        std::sscanf(line.c_str() + line.find(',', comma + 1) + 1, "%lf,%d", &true_range, &los), 2)
        << line;
    const long ms = std::lround(t * 1000);
    EXPECT_EQ(ms % 100, 0) << line;  // k / 10 Hz
    ASSERT_TRUE(truth.count(ms)) << line;
    ASSERT_TRUE(anchors.count(id)) << line;
    const auto& a = anchors.at(id);
    const auto& p = truth.at(ms);
    EXPECT_NEAR(true_range, std::hypot(a[0] - p[0], a[1] - p[1]), 2e-6) << line;
    if (!range.empty()) {
      ++readings;
      // Line of sight: within 5 sigma of the 5 cm noise; through a solid, longer on average.
      if (los == 1) {
        EXPECT_NEAR(std::stod(range), true_range, 0.25) << line;
      }
    }
    blocked += los == 0;
    ++rows;
  }
  EXPECT_EQ(rows % 4, 0);
  EXPECT_GT(rows, 4 * 50);
  EXPECT_GT(readings, rows * 8 / 10);  // dropouts: 1 % in sight, 10 % through a solid
  EXPECT_GT(blocked, 0);               // the pillars hide some anchors some of the time
  // The empty world has no beacons: no beacons.csv, and the earlier run's is gone.
  DriveOptions empty = Options(dir, "out");
  empty.world = "empty";
  RunDrive(empty, log);
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "beacons.csv"));
}

TEST(DriveTest, WritesTheDocumentedFiles) {
  const auto dir = odolab::testing::FreshDir();
  std::ostringstream log;
  RunDrive(Options(dir, "out"), log);
  const auto out = dir / "out";
  const std::string encoders = ReadAll(out / "encoders.csv");
  const std::string truth = ReadAll(out / "truth.csv");
  EXPECT_EQ(encoders.rfind("t_s,left_ticks,right_ticks\n", 0), 0u);
  EXPECT_EQ(truth.rfind("t_s,x_m,y_m,yaw_rad\n", 0), 0u);
  EXPECT_EQ(ReadAll(out / "odometry.csv").rfind("t_s,x_m,y_m,yaw_rad\n", 0), 0u);
  // One row per 30 Hz sample in both.
  EXPECT_EQ(std::count(encoders.begin(), encoders.end(), '\n'),
            std::count(truth.begin(), truth.end(), '\n'));
  const nlohmann::json summary = nlohmann::json::parse(ReadAll(out / "summary.json"));
  EXPECT_TRUE(summary["completed"].get<bool>());
  std::ifstream scans(out / "scans.jsonl");
  std::string line;
  int count = 0;
  while (std::getline(scans, line)) {
    const nlohmann::json scan = nlohmann::json::parse(line);
    EXPECT_EQ(scan["ranges"].size(), 360u);
    EXPECT_EQ(scan["true_base_pose"].size(), 3u);
    ++count;
  }
  EXPECT_EQ(count, summary["scans"].get<int>());
  // 5 Hz: one scan per 0.2 s of the run.
  EXPECT_NEAR(count, summary["duration_s"].get<double>() * 5.0, 1.0);
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos);
  }
}

// Same seed, same build: identical bytes. The hash is pinned so that any change to the physics,
// the sensors or the output format shows up here and is made on purpose.
TEST(DriveTest, RunsAreDeterministicAndThePinnedHashHolds) {
  const auto dir = odolab::testing::FreshDir();
  std::ostringstream log;
  RunDrive(Options(dir, "a"), log);
  RunDrive(Options(dir, "b"), log);
  std::uint64_t hash_a = 0xcbf29ce484222325ULL;
  std::uint64_t hash_b = 0xcbf29ce484222325ULL;
  for (const char* name : {"encoders.csv", "truth.csv", "odometry.csv", "scans.jsonl"}) {
    const std::string a = ReadAll(dir / "a" / name);
    EXPECT_TRUE(a == ReadAll(dir / "b" / name)) << name;
    hash_a = Hash(a, hash_a);
    hash_b = Hash(ReadAll(dir / "b" / name), hash_b);
  }
  EXPECT_EQ(hash_a, hash_b);
  constexpr std::uint64_t kPinned =
      0x57089773378c2c05ULL;  // the Newton matrix kept inverted (each solve a product)
  EXPECT_EQ(hash_a, kPinned) << "actual 0x" << std::hex << hash_a;
  // Another seed changes the LiDAR noise.
  DriveOptions other = Options(dir, "c");
  other.seed = 4;
  RunDrive(other, log);
  EXPECT_TRUE(ReadAll(dir / "a" / "scans.jsonl") != ReadAll(dir / "c" / "scans.jsonl"));
}

// A run with one override is told apart from a plain one by its files alone: the resolved
// configuration (every true and nominal parameter, the overrides, the seed, the version).
TEST(DriveTest, TheRecordingSaysHowItWasMade) {
  const auto dir = odolab::testing::FreshDir();
  std::ostringstream log;
  RunDrive(Options(dir, "plain"), log);
  DriveOptions changed = Options(dir, "changed");
  changed.overrides = {{"robot.wheel_radius_left", "0.0325"}};
  RunDrive(changed, log);
  const auto config = [&](const char* run) {
    return nlohmann::json::parse(ReadAll(dir / run / "summary.json"))["config"];
  };
  const nlohmann::json plain = config("plain"), other = config("changed");
  EXPECT_EQ(plain["robot"]["true"]["wheel_radius_left_m"], 0.033);
  EXPECT_EQ(other["robot"]["true"]["wheel_radius_left_m"], 0.0325);
  EXPECT_EQ(other["robot"]["nominal"]["wheel_radius_left_m"], 0.033);  // what the robot believes
  EXPECT_TRUE(plain["overrides"].empty());
  ASSERT_EQ(other["overrides"].size(), 1u);
  EXPECT_EQ(other["overrides"][0]["key"], "robot.wheel_radius_left");
  EXPECT_EQ(plain["seed"], 3);
  EXPECT_EQ(plain["world"]["name"], "turtlebot3_world");
  EXPECT_EQ(plain["robot"]["preset"], "waffle_pi");
  EXPECT_EQ(plain["robot"]["encoder"]["ticks_per_rev"], 4096);
  EXPECT_FALSE(plain["odolab_version"].get<std::string>().empty());
  // The LiDAR's mount, once, and each scan's frame and stamp, its truth named as truth.
  const nlohmann::json summary = nlohmann::json::parse(ReadAll(dir / "plain" / "summary.json"));
  EXPECT_EQ(summary["lidar_mount"], plain["robot"]["lidar"]["mount"]);
  EXPECT_DOUBLE_EQ(summary["lidar_mount"][0].get<double>(), -0.064);
  std::ifstream scans(dir / "plain" / "scans.jsonl");
  std::string line;
  ASSERT_TRUE(std::getline(scans, line));
  const nlohmann::json scan = nlohmann::json::parse(line);
  EXPECT_EQ(scan["frame_id"], "base_scan");
  EXPECT_TRUE(scan.contains("stamp"));
  EXPECT_TRUE(scan.contains("true_lidar_pose"));
  EXPECT_FALSE(scan.contains("origin"));
}

// Shipped drive scripts resolve by name, as worlds and robots do; mapper keys are refused.
TEST(DriveTest, ScriptsResolveByName) {
  const auto dir = odolab::testing::FreshDir();
  DriveOptions options = Options(dir, "named");
  options.script = "lab_loop";
  std::ostringstream log;
  RunDrive(options, log);
  EXPECT_TRUE(nlohmann::json::parse(ReadAll(dir / "named" / "summary.json"))["completed"]);
  options.script = "no_such_script";
  EXPECT_THROW(RunDrive(options, log), base::InputError);
  options.script = "lab_loop";
  options.overrides = {{"mapper.preset", "lab"}};
  try {
    RunDrive(options, log);
    ADD_FAILURE() << "drive took a mapper key";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("applies to `odolab map`"), std::string::npos) << e.what();
  }
}

TEST(DriveTest, BadScriptsNameTheLineAndKey) {
  const auto dir = odolab::testing::FreshDir();
  const struct {
    std::string text;
    int line;
    std::string key;
  } cases[] = {
      {"steps:\n  - {straight_m: 1.0, sped_mps: 0.2}\n", 2, "steps[0].sped_mps"},
      {"steps:\n  - {twist: [0.2], duration_s: 1}\n", 2, "steps[0].twist"},
      {"steps:\n  - {twist: [0.2, 0], duration_s: -1}\n", 2, "steps[0].duration_s"},
      {"steps:\n  - {rotate_turns: 1, stop_by: magic}\n", 2, "steps[0].stop_by"},
      {"steps:\n  - {straight_m: 1, rotate_turns: 1}\n", 2, "steps[0]"},
      {"steps:\n  - {fly: 3}\n", 2, "steps[0]"},
      {"steps: []\n", 1, "steps"},
      {"stpes: []\n", 1, "stpes"},
  };
  for (const auto& c : cases) {
    const std::string path = odolab::testing::WriteFile(dir / "bad.yaml", c.text);
    try {
      LoadDriveScript(path);
      ADD_FAILURE() << c.text;
    } catch (const base::InputError& e) {
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
}

}  // namespace
}  // namespace odolab::tools

namespace odolab::tools {
namespace {

// The integration is a run option: the same ticks (a script that does not steer by odometry
// moves the robot identically), another odometry.csv: on an arc Euler's heading lags.
TEST(DriveTest, TheIntegrationIsARunOption) {
  const auto dir = odolab::testing::FreshDir();
  std::ostringstream log;
  const std::string arc_script = odolab::testing::WriteFile(
      dir / "arc.yaml", "steps:\n  - {twist: [0.2, 0.8], duration_s: 2}\n  - {wait_s: 0.5}\n");
  DriveOptions euler = Options(dir, "euler");
  euler.script = arc_script;
  euler.integration = mapper::Integration::kEuler;
  RunDrive(euler, log);
  DriveOptions arc = euler;
  arc.out_dir = (dir / "arc").string();
  arc.integration = mapper::Integration::kExactArc;
  RunDrive(arc, log);
  EXPECT_EQ(ReadAll(dir / "euler" / "encoders.csv"), ReadAll(dir / "arc" / "encoders.csv"));
  EXPECT_NE(ReadAll(dir / "euler" / "odometry.csv"), ReadAll(dir / "arc" / "odometry.csv"));
  EXPECT_EQ(mapper::ParseIntegration("exact_arc"), mapper::Integration::kExactArc);
  EXPECT_EQ(mapper::ParseIntegration("rk4"), std::nullopt);
}

}  // namespace
}  // namespace odolab::tools
