// A mapping run: drive a script in a world and build occupancy maps from the LiDAR, one with the
// scans placed at the robot's wheel-odometry poses (as the lab does) and one at the true poses,
// both scored against the world's ground-truth raster on the same grid, over the cells that a
// noise-free LiDAR could have seen from the true poses (the observable area).
#ifndef ODOLAB_TOOLS_MAPPING_RUN_H_
#define ODOLAB_TOOLS_MAPPING_RUN_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mapper/base/occupancy_values.h"
#include "mapper/map_metrics.h"
#include "mapper/odometry.h"
#include "mapper/scan_inserter.h"
#include "sim/geometry.h"
#include "tools/control/controller.h"
#include "tools/run_setup.h"

namespace odolab::tools {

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
  // With a path (.mp4): an MP4 of the odometry map growing, one frame per scan (OpenCV
  // VideoWriter, MPEG-4 part 2 at 10 frames/s), written to a temporary name and renamed.
  std::string video_path;
  // With a path (.png): a perspective 3D view (OSMesa) of the world with the robot and its last
  // scan at the true pose where that scan began.
  std::string view_path;
  // Called after each scan with the scans inserted so far and the simulated time.
  std::function<void(int scans, double stamp_s)> on_scan;
};

struct MappingRunResult {
  base::OccupancyValues truth;           // 100 occupied, 0 free, -1 outside
  base::OccupancyValues map_odometry;    // scans at the odometry poses
  base::OccupancyValues map_truth;       // scans at the true poses
  std::vector<std::uint8_t> observable;  // cells an ideal LiDAR saw from the true poses
  mapper::MapMetrics metrics_odometry;
  mapper::MapMetrics metrics_truth;
  mapper::TrajectoryError trajectory;  // odometry against truth
  std::vector<mapper::StampedPose> truth_path;
  std::vector<mapper::StampedPose> odometry_path;
  int scans = 0;
  double duration_s = 0.0;
};

// Runs the script and maps. Throws base::InputError on bad input.
MappingRunResult RunMapping(const MappingRunOptions& options);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_MAPPING_RUN_H_
