#include "tools/lab/mapping_run.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "mapper/odometry.h"
#include "sim/beacon_sensor.h"
#include "sim/gyro_sensor.h"
#include "sim/simulator.h"
#include "tools/lab/control/waypoint_follower.h"
#include "tools/lab/drive_script.h"
#include "tools/lab/run_loop.h"
#include "tools/lab/run_maps.h"

namespace odolab::tools {

base::Pose2 PoseAt(const std::vector<mapper::StampedPose>& path, double stamp_s) {
  if (path.empty()) return {};
  if (stamp_s <= path.front().stamp_s) return path.front().pose;
  if (stamp_s >= path.back().stamp_s) return path.back().pose;
  const auto after =
      std::lower_bound(path.begin(), path.end(), stamp_s,
                       [](const mapper::StampedPose& p, double t) { return p.stamp_s < t; });
  const auto before = after - 1;
  const double f = (stamp_s - before->stamp_s) / (after->stamp_s - before->stamp_s);
  return base::Interpolate(before->pose, after->pose, f);
}

MappingRunResult RunMapping(const MappingRunOptions& options) {
  const RunSetup setup =
      LoadRunSetup(options.world, options.robot, options.overrides, options.seed);
  std::unique_ptr<Controller> controller;
  if (!options.script.empty()) {
    controller = LoadDriveScript(options.script);
  } else {
    WaypointFollowerOptions follow;
    follow.waypoints = options.path;
    follow.speed_mps = options.speed_mps;
    follow.steer_by = options.steer_by;
    controller = std::make_unique<WaypointFollower>(follow);
  }
  MappingRunResult result;
  result.model = sim::CompileModel(setup.world, setup.robot);
  sim::Simulator sim(result.model, {}, setup.seed);
  result.seed = setup.seed;
  result.dt_s = sim.options().dt_s;
  mapper::Odometry odometry(NominalOdometry(setup.robot, options.integration), sim.pose());

  // The maps share the truth raster's grid.
  RunMaps maps(*result.model, options);
  // The trajectories are the run's one record that grows; reserved for the longest run at once,
  // so that memory grows only by the samples written (no reallocation peaks over an hour).
  constexpr double kMaxDurationS = 3600.0;
  const std::size_t samples =
      static_cast<std::size_t>(std::ceil(kMaxDurationS * setup.robot.encoder.rate_hz)) + 2;
  result.truth_path.reserve(samples);
  result.odometry_path.reserve(samples);
  // A scan is inserted once both paths have a sample at or after its last beam, so that every
  // beam's pose is interpolated between samples that bracket it (the last beam fires up to one
  // encoder period after the newest sample when the revolution completes).
  struct PendingScan {
    base::LaserScan scan;
    double start_s, end_s;
  };
  std::deque<PendingScan> pending;
  const auto insert_ready = [&](bool flush) {
    while (!pending.empty()) {
      const PendingScan& p = pending.front();
      const auto covers = [&](const std::vector<mapper::StampedPose>& path) {
        return !path.empty() && path.back().stamp_s >= p.end_s;
      };
      if (!flush && !(covers(result.odometry_path) && covers(result.truth_path))) return;
      MappingProgress progress;
      std::tie(progress.truth_sensor_start, progress.truth_sensor_end) =
          maps.Insert(p.scan, result.odometry_path, result.truth_path);
      ++result.scans;
      result.last_scan = p.scan;
      result.last_scan_pose = PoseAt(result.truth_path, p.start_s);
      if (options.on_scan) {
        progress.scans = result.scans;
        progress.stamp_s = p.start_s;
        progress.end_stamp_s = p.end_s;
        progress.odometry_map = &maps.odometry_map();
        options.on_scan(progress);
      }
      pending.pop_front();
    }
  };
  RunSinks sinks;
  sinks.On<sim::TruthSample>([&](const sim::TruthSample& s) {
    result.truth_path.push_back({s.stamp_s, s.pose});
    insert_ready(false);
  });
  sinks.On<OdometrySample>([&](const OdometrySample& o) {
    maps.OnOdometry(o.stamp_s, o.pose);
    result.odometry_path.push_back({o.stamp_s, o.pose});
    insert_ready(false);
  });
  sinks.On<sim::BeaconRanges>([&](const sim::BeaconRanges& ranges) { maps.OnBeacons(ranges); });
  sinks.On<sim::GyroReading>([&](const sim::GyroReading& g) { maps.OnGyro(g.sample); });
  sinks.On<sim::LidarRevolution>([&](const sim::LidarRevolution& revolution) {
    const base::LaserScan& scan = *revolution.scan;
    const double end = scan.stamp_s + scan.time_increment_s * (scan.ranges_m.size() - 1);
    pending.push_back({scan, scan.stamp_s, end});
    insert_ready(false);
  });
  const RunResult run = [&] {
    try {
      return RunController(sim, *controller, odometry, sinks, kMaxDurationS, options.cancel);
    } catch (const Cancelled& e) {
      throw Cancelled(std::string(e.what()) + ", after " + std::to_string(result.scans) + " scans");
    }
  }();
  // The run's last scans, whose last beams no sample follows, at the held end pose.
  insert_ready(true);
  result.duration_s = run.duration_s;
  result.completed = run.completed;
  result.incidents = run.incidents;
  if (!result.last_scan) result.last_scan_pose = sim.pose();
  maps.Finish(result);
  return result;
}

}  // namespace odolab::tools
