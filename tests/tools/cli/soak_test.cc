// Soak tests (ctest label "soak"; the sanitizer stage leaves them out for time): a simulated hour
// of mapping stays finite and valid, and a 10,000-trial sweep split into shards and merged is the
// unsharded result byte for byte. Memory over the hour is a benchmark (mapper_bench), not a test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/temp_files.h"
#include "tools/bench/bench.h"
#include "tools/cli/sweep.h"
#include "tools/lab/mapping_run.h"

namespace odolab::tools {
namespace {

using odolab::testing::ReadAll;

MappingRunOptions AnHourOfLaps() {
  MappingRunOptions options;
  // More laps of turtlebot3_world's lanes than an hour can drive: the run's one-hour limit ends it.
  options.path = LanesPath(200);
  options.steer_by = PoseSource::kTruth;
  return options;
}

bool Finite(const base::Pose2& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad);
}

TEST(SoakTest, AnHourOfMappingStaysFiniteAndValid) {
  const MappingRunResult run = RunMapping(AnHourOfLaps());
  EXPECT_NEAR(run.duration_s, 3600.0, 0.01);
  EXPECT_EQ(run.scans, 5 * 3600);  // 5 Hz for an hour
  for (const auto* path : {&run.truth_path, &run.odometry_path}) {
    ASSERT_GT(path->size(), 30u * 3599);  // 30 Hz
    for (const mapper::StampedPose& s : *path) {
      ASSERT_TRUE(std::isfinite(s.stamp_s) && Finite(s.pose)) << s.stamp_s;
    }
  }
  for (const auto* map : {&run.map_truth, &run.map_odometry}) {
    for (const std::int8_t v : map->data) ASSERT_TRUE(v == -1 || (v >= 0 && v <= 100)) << int{v};
  }
  // With true poses the map an hour in is as good as after one lap; the clamped log-odds let
  // no cell run away.
  EXPECT_GE(run.metrics_truth.occupied_tol1.f1, 0.9);
  for (const double m : {run.metrics_odometry.coverage, run.metrics_odometry.occupied_tol1.f1,
                         run.metrics_odometry.chamfer_m, run.trajectory.ate_rmse_m}) {
    EXPECT_TRUE(std::isfinite(m));
  }
  // The wheel odometry drifts over the hour but stays on the map (turtlebot3_world is 5 m wide).
  EXPECT_GT(run.trajectory.ate_rmse_m, 0.0);
  EXPECT_LT(run.trajectory.final_position_error_m, 2.5);
}

TEST(SoakTest, TenThousandTrialsShardedAndMergedEqualTheUnshardedSweep) {
  const auto dir = odolab::testing::FreshDir();
  const auto options = [&](const std::string& name) {
    SweepOptions o;
    o.experiment = "radius";
    o.axes = {ParseSweepAxis("robot.wheel_radius_left=0.0325,0.033"),
              ParseSweepAxis("floor.mu=0.8,0.3")};
    o.trials = 2500;  // 4 grid points: 10,000 trials
    o.seed = 11;
    o.out_dir = (dir / name).string();
    return o;
  };
  std::ostringstream log;
  RunSweep(options("whole"), log);
  std::vector<std::string> parts;
  for (int k = 0; k < 4; ++k) {
    SweepOptions shard = options("part" + std::to_string(k));
    shard.shard = k;
    shard.shards = 4;
    RunSweep(shard, log);
    parts.push_back(shard.out_dir);
  }
  MergeSweep({parts[3], parts[1], parts[0], parts[2]}, (dir / "merged").string(), log);
  const std::string trials = ReadAll(dir / "whole" / "trials.csv");
  EXPECT_EQ(std::count(trials.begin(), trials.end(), '\n'), 10000 + 1);  // a header and the rows
  for (const char* name : {"trials.csv", "sweep.csv", "sweep.md"}) {
    EXPECT_TRUE(ReadAll(dir / "whole" / name) == ReadAll(dir / "merged" / name)) << name;
  }
  // The run's description is the same but for the merge's own note of where it came from.
  nlohmann::json merged = nlohmann::json::parse(ReadAll(dir / "merged" / "sweep.json"));
  EXPECT_EQ(merged["merged_from_shards"], 4);
  merged.erase("merged_from_shards");
  EXPECT_EQ(merged, nlohmann::json::parse(ReadAll(dir / "whole" / "sweep.json")));
}

}  // namespace
}  // namespace odolab::tools
