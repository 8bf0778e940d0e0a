// Tests for tools/cli/replay.h on the real Intel Research Lab log (../shared/data/intel.gfs.log).
#include "tools/cli/replay.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "mapper/base/input_error.h"
#include "mapper/carmen_log.h"
#include "tests/temp_files.h"

namespace odolab::tools {
namespace {

std::string IntelLog() { return std::string(ODOLAB_TEST_SHARED_DIR) + "/data/intel.gfs.log"; }
std::string Freiburg101() {
  return std::string(ODOLAB_TEST_SHARED_DIR) + "/data/freiburg-101-corrected.log.gz";
}

TEST(ReplayTest, IntelLabMapIsConsistentWithItsScans) {
  if (!std::filesystem::exists(IntelLog())) {
    GTEST_SKIP() << "the Intel log is not at " << IntelLog() << " (it lives in ../shared/data)";
  }
  const auto dir = odolab::testing::FreshDir();
  ReplayOptions options;
  options.log = IntelLog();
  options.out_dir = (dir / "out").string();
  std::ostringstream log;
  const nlohmann::json summary = RunReplay(options, log);
  EXPECT_EQ(summary["scans"], 910);
  // The building is about 30 m x 30 m (the occupied cells between their 1st and 99th percentiles).
  const auto& b = summary["bounds_m_1_to_99_percent"];
  EXPECT_NEAR(b[2].get<double>() - b[0].get<double>(), 30.0, 3.0);
  EXPECT_NEAR(b[3].get<double>() - b[1].get<double>(), 30.0, 3.0);
  EXPECT_GE(summary["hit_consistency_tol1"].get<double>(), 0.9);
  EXPECT_GE(summary["hit_consistency"].get<double>(), 0.6);
  for (const char* name : {"map.pgm", "map.yaml", "map.png", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / name)) << name;
  }
}

TEST(ReplayTest, LabPresetReplaysToo) {
  if (!std::filesystem::exists(IntelLog())) GTEST_SKIP() << "no Intel log at " << IntelLog();
  const auto dir = odolab::testing::FreshDir();
  ReplayOptions options;
  options.log = IntelLog();
  options.out_dir = (dir / "out").string();
  options.preset = "lab";
  std::ostringstream log;
  EXPECT_GE(RunReplay(options, log)["hit_consistency_tol1"].get<double>(), 0.9);
}

// A room 4 m across seen from its middle: each scan written twice, as FLASER and ROBOTLASER1
// lines (CARMEN's logger does), with the FLASER no-return at 50 m as PARAM says.
std::string TwiceRecordedLog(const std::filesystem::path& dir, int scans) {
  std::string text = "PARAM robot_front_laser_max 50.0 nohost 0\n";
  for (int k = 0; k < scans; ++k) {
    std::string ranges;
    for (int i = 0; i < 181; ++i) ranges += (i % 30 == 0 ? "50.0 " : "2.0 ");
    const std::string pose = "0 0 0 0 0 0 ";
    const std::string t = std::to_string(k) + " h " + std::to_string(k) + "\n";
    text += "FLASER 181 " + ranges + pose + t;
    text +=
        "ROBOTLASER1 0 -1.5707963267948966 3.141592653589793 0.017453292519943295 50.0 0.01 0 "
        "181 " +
        ranges + "0 " + pose + "0 0 0 0 0 " + t;
  }
  return odolab::testing::WriteFile(dir / "twice.log", text);
}

TEST(ReplayTest, ALogRecordingTheFrontLaserTwiceIsInsertedOnce) {
  const auto dir = odolab::testing::FreshDir();
  ReplayOptions options;
  options.log = TwiceRecordedLog(dir, 6);
  std::ostringstream log;
  for (const std::string laser : {"auto", "FLASER", "ROBOTLASER1"}) {
    options.laser = laser;
    options.out_dir = (dir / laser).string();
    const nlohmann::json summary = RunReplay(options, log);
    EXPECT_EQ(summary["scans"], 6) << laser;
    EXPECT_EQ(summary["laser_streams"]["FLASER"], 6);
    EXPECT_EQ(summary["laser_streams"]["ROBOTLASER1"], 6);
    EXPECT_EQ(summary["laser_stream"], laser == "auto" ? "ROBOTLASER1" : laser);
    // Each scan's 174 hits, once: the 7 beams at 50 m are no-returns either way.
    EXPECT_EQ(summary["hits"], 6 * 174) << laser;
  }
  EXPECT_NE(log.str().find("records the front laser twice"), std::string::npos) << log.str();
  options.laser = "FLASER";
  options.out_dir = (dir / "flaser").string();
  EXPECT_EQ(RunReplay(options, log)["max_range"]["FLASER"]["source"],
            "PARAM robot_front_laser_max (line 1)");
}

TEST(ReplayTest, TheRawOdometryOfTheIntelLogDriftsAndBlursTheMap) {
  if (!std::filesystem::exists(IntelLog())) GTEST_SKIP() << "no Intel log at " << IntelLog();
  const auto dir = odolab::testing::FreshDir();
  ReplayOptions options;
  options.log = IntelLog();
  options.out_dir = (dir / "log").string();
  std::ostringstream log;
  const nlohmann::json corrected = RunReplay(options, log);
  EXPECT_EQ(corrected["poses"], "log");
  EXPECT_FALSE(corrected.contains("odometry_drift"));
  options.poses = "odometry";
  options.out_dir = (dir / "odometry").string();
  const nlohmann::json raw = RunReplay(options, log);
  EXPECT_EQ(raw["poses"], "odometry");
  EXPECT_EQ(raw["scans"], 910);
  EXPECT_GT(raw["odometry_drift"]["final_m"].get<double>(), 1.0);
  EXPECT_LT(raw["hit_consistency_tol1"].get<double>(),
            0.5 * corrected["hit_consistency_tol1"].get<double>());
}

TEST(ReplayTest, PublishedGzippedLogsReplayAsTheyAre) {
  const std::string gz = Freiburg101();
  if (!std::filesystem::exists(gz)) GTEST_SKIP() << "no " << gz << " (it lives in ../shared/data)";
  const auto dir = odolab::testing::FreshDir();
  ReplayOptions options;
  options.log = gz;
  options.out_dir = (dir / "out").string();
  std::ostringstream log;
  const nlohmann::json summary = RunReplay(options, log);
  EXPECT_EQ(summary["scans"], 292);
  EXPECT_EQ(summary["max_range"]["FLASER"]["m"], 80.99);  // its PARAM robot_front_laser_max
  EXPECT_GE(summary["hit_consistency_tol1"].get<double>(), 0.9);
  // The fhw log, whose PARAM laser_frontlaser_resolution holds a space ("1 0.0"), reads too.
  const std::string fhw = std::string(ODOLAB_TEST_SHARED_DIR) + "/data/fhw-corrected.log.gz";
  if (!std::filesystem::exists(fhw)) return;
  options.log = fhw;
  options.out_dir = (dir / "fhw").string();
  EXPECT_EQ(RunReplay(options, log)["scans"], 488);
}

// The relations of the log's own corrected poses (the robot's), between each scan and the next
// and the tenth after, written as the benchmark's files are (Kümmerle et al. 2009).
std::string WriteRelationsOf(const std::string& log, const std::filesystem::path& path) {
  const mapper::CarmenLog carmen = mapper::ReadCarmenLog(log, {});
  std::string text;
  char line[256];
  for (std::size_t i = 0; i < carmen.scans.size(); ++i) {
    for (const std::size_t j : {i + 1, i + 10}) {
      if (j >= carmen.scans.size()) continue;
      const base::Pose2 d =
          carmen.scans[i].robot_pose.Inverse().Compose(carmen.scans[j].robot_pose);
      std::snprintf(line, sizeof line, "%.6f %.6f %.9f %.9f 0 0 0 %.9f\n",
                    carmen.scans[i].timestamp_s, carmen.scans[j].timestamp_s, d.x_m, d.y_m,
                    d.yaw_rad);
      text += line;
    }
  }
  return odolab::testing::WriteFile(path, text);
}

// Scan matching from the raw odometry of the Freiburg building 101 log (33.6 m RMS of drift)
// brings the laser back to within 0.5 m RMS of the log's corrected poses and its map to at least
// the corrected poses' hit consistency; scored by relations made from the corrected poses, the
// log's own poses score zero and the matched ones far less than the odometry.
TEST(ReplayTest, ScanMatchingTheRawOdometryRemovesMostOfTheDrift) {
  const std::string gz = Freiburg101();
  if (!std::filesystem::exists(gz)) GTEST_SKIP() << "no " << gz << " (it lives in ../shared/data)";
  const auto dir = odolab::testing::FreshDir();
  ReplayOptions options;
  options.log = gz;
  options.relations = WriteRelationsOf(gz, dir / "freiburg-101.relations");
  std::ostringstream log;
  std::map<std::string, nlohmann::json> by;
  for (const char* poses : {"log", "odometry", "scan_matching"}) {
    options.poses = poses;
    options.out_dir = (dir / poses).string();
    by[poses] = RunReplay(options, log);
  }
  const nlohmann::json& matched = by["scan_matching"];
  EXPECT_GT(matched["odometry_drift"]["rmse_m"].get<double>(), 10.0);
  EXPECT_LT(matched["scan_matching"]["drift"]["rmse_m"].get<double>(), 0.5);
  EXPECT_GT(matched["scan_matching"]["matched"].get<int>(), 280);
  EXPECT_GE(matched["hit_consistency_tol1"].get<double>(),
            by["log"]["hit_consistency_tol1"].get<double>());
  EXPECT_GT(matched["hit_consistency_tol1"].get<double>(),
            2 * by["odometry"]["hit_consistency_tol1"].get<double>());
  const auto rpe = [&](const char* poses, const char* part) {
    return by[poses]["relative_pose_error"][part]["mean"].get<double>();
  };
  EXPECT_EQ(by["log"]["relative_pose_error"]["used"], 2 * 292 - 11);
  EXPECT_LT(rpe("log", "translation_m"), 1e-5);
  EXPECT_LT(rpe("log", "rotation_rad"), 1e-5);
  EXPECT_LT(rpe("scan_matching", "translation_m"), 0.5 * rpe("odometry", "translation_m"));
  EXPECT_LT(rpe("scan_matching", "rotation_rad"), 0.5 * rpe("odometry", "rotation_rad"));
  // Relations of another log match none of this one's scans: said, not scored as zero.
  options.relations = odolab::testing::WriteFile(dir / "other.relations",
                                                 "976052905.167303 976052911.885496 0 0 0 0 0 0\n");
  options.out_dir = (dir / "other").string();
  options.poses = "log";
  EXPECT_THROW(RunReplay(options, log), base::InputError);
}

TEST(ReplayTest, OdometryPosesNeedALogThatKeepsThem) {
  const auto dir = odolab::testing::FreshDir();
  ReplayOptions options;
  options.log = odolab::testing::WriteFile(dir / "c.log", "FLASER 3 1 2 3 0 0 0 0 0 0 1 h 1\n");
  options.out_dir = (dir / "out").string();
  options.poses = "odometry";
  std::ostringstream log;
  try {
    RunReplay(options, log);
    ADD_FAILURE() << "mapped at odometry the log does not keep";
  } catch (const base::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--poses"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no raw odometry"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "summary.json"));
}

}  // namespace
}  // namespace odolab::tools
