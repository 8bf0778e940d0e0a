// A mapping run: drive a script in a world and build occupancy maps from the LiDAR, one with the
// scans placed at the robot's wheel-odometry poses (as the lab does) and one at the true poses,
// both scored against the world's ground-truth raster on the same grid, over the cells that a
// noise-free LiDAR could have seen from the true poses (the observable area).
#ifndef ODOLAB_TOOLS_LAB_MAPPING_RUN_H_
#define ODOLAB_TOOLS_LAB_MAPPING_RUN_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mapper/base/occupancy_values.h"
#include "mapper/map_metrics.h"
#include "mapper/occupancy_grid.h"
#include "mapper/odometry.h"
#include "mapper/scan_inserter.h"
#include "sim/geometry.h"
#include "sim/model.h"
#include "tools/lab/cancel.h"
#include "tools/lab/control/controller.h"
#include "tools/lab/pose_estimator.h"
#include "tools/lab/run_loop.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

// What a mapping run has done so far, as its on_scan hook sees it after each scan.
struct MappingProgress {
  int scans = 0;             // inserted so far
  double stamp_s = 0.0;      // when the last one began
  double end_stamp_s = 0.0;  // when its last beam fired
  // The true LiDAR poses the last scan was placed at, at its first and its last beam (each
  // interpolated between the truth samples that bracket the beam).
  base::Pose2 truth_sensor_start;
  base::Pose2 truth_sensor_end;
  const mapper::OccupancyGrid* odometry_map = nullptr;  // the map at the odometry poses
};

struct MappingRunOptions {
  std::string world = "turtlebot3_world";
  std::string robot = "waffle_pi";
  std::string script;           // a drive script (see README "Drive scripts"), or else:
  std::vector<sim::Vec2> path;  // waypoints (world frame), followed at speed_mps
  double speed_mps = 0.2;
  PoseSource steer_by = PoseSource::kOdometry;
  std::string preset = "default";  // mapper preset
  // Where a hit beam's obstacle cells go (see mapper/scan_inserter.h).
  mapper::ObstacleSide obstacle_side = mapper::ObstacleSide::kBeforeHit;
  double resolution_m = 0.05;
  bool deskew = true;  // place each beam at its own (interpolated) pose
  mapper::Integration integration = mapper::Integration::kMidpoint;  // the robot's odometry
  std::uint64_t seed = 1;
  std::vector<Override> overrides;
  // The maps to build besides the odometry's and the truth's, at the poses of these estimators
  // (pose_estimator.h: ekf, scan_matching, ekf+scan_matching; the EKF's need a world with
  // beacons), and how the estimators are set up.
  std::vector<MapPoses> estimators;
  EstimatorOptions estimator;
  // Called after each scan is inserted (a progress line, a video frame of the odometry map).
  std::function<void(const MappingProgress&)> on_scan;
  const CancelToken* cancel = nullptr;  // stops the run at the next encoder sample
};

// A map at an estimator's poses, scored as the odometry's is.
struct EstimatedMap {
  MapPoses source = MapPoses::kOdometry;
  base::OccupancyValues map;
  mapper::MapMetrics metrics;
  mapper::TrajectoryError trajectory;     // against the truth (empty without a truth track)
  std::vector<mapper::StampedPose> path;  // base_link, at every odometry sample
  EstimatorStats stats;
  std::optional<ConsistencyStats> consistency;  // the EKF sources, against a truth track
};

struct MappingRunResult {
  std::shared_ptr<const sim::Model> model;  // the world and robot the run was compiled from
  std::uint64_t seed = 0;                   // the run's seed (after any `seed` override)
  double dt_s = 0.0;                        // the physics step
  base::OccupancyValues truth;              // 100 occupied, 0 free, -1 outside
  base::OccupancyValues map_odometry;       // scans at the odometry poses
  base::OccupancyValues map_truth;          // scans at the true poses
  std::vector<std::uint8_t> observable;     // cells an ideal LiDAR saw from the true poses
  mapper::MapMetrics metrics_odometry;
  mapper::MapMetrics metrics_truth;
  mapper::TrajectoryError trajectory;   // odometry against truth
  std::vector<EstimatedMap> estimated;  // one per options.estimators, in that order
  std::vector<mapper::StampedPose> truth_path;
  std::vector<mapper::StampedPose> odometry_path;
  int scans = 0;
  double duration_s = 0.0;
  bool completed = false;  // the script finished (else stuck or out of time: see incidents)
  RunIncidents incidents;  // contact, stuck, time limit (tools/lab/run_loop.h)
  std::optional<base::LaserScan> last_scan;
  base::Pose2 last_scan_pose;  // the true base_link pose when it began (the end pose if none)
};

// The pose of 'path' (in time order) at 'stamp_s', interpolated linearly (the ends held).
base::Pose2 PoseAt(const std::vector<mapper::StampedPose>& path, double stamp_s);

// Runs the script and maps. Throws base::InputError on bad input.
MappingRunResult RunMapping(const MappingRunOptions& options);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_MAPPING_RUN_H_
