// The maps a mapping run builds from its scans, live (mapping_run.h) or recorded
// (recording_map.h): at the odometry poses, at the true poses, and the area a noise-free LiDAR
// saw from the true poses, all on the world's ground-truth grid, then scored against it.
#ifndef ODOLAB_TOOLS_LAB_RUN_MAPS_H_
#define ODOLAB_TOOLS_LAB_RUN_MAPS_H_

#include <memory>
#include <utility>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/base/occupancy_values.h"
#include "mapper/map_metrics.h"
#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "sim/beacon_sensor.h"
#include "sim/lidar.h"
#include "sim/model.h"
#include "sim/rng.h"
#include "tools/lab/mapping_run.h"
#include "tools/lab/pose_estimator.h"

namespace odolab::tools {

class RunMaps {
 public:
  // The maps of options' mapper (preset, obstacle side, resolution, de-skew) for the robot of
  // 'model' (which must outlive them), on its world's truth grid. Throws base::InputError on a
  // bad preset or a grid too fine for the world.
  RunMaps(const sim::Model& model, const MappingRunOptions& options);

  const base::OccupancyValues& truth() const { return truth_; }
  const mapper::OccupancyGrid& odometry_map() const { return by_odometry_; }

  // Feed the estimators (options.estimators): every odometry estimate and every beacon reading
  // of the run, in time order, before the scans they precede are inserted.
  void OnOdometry(double stamp_s, const base::Pose2& odometry);
  void OnBeacons(const sim::BeaconRanges& ranges);
  void OnGyro(const base::GyroSample& sample);

  // Inserts 'scan' (beam 0 at its stamp) at the poses of 'odometry' and, where 'truth' is not
  // empty, of 'truth', and at each estimator's (matched against its own map so far, for the
  // scan-matching ones): each beam at the pose interpolated at its own time (PoseAt), and the
  // noise-free scan from the true pose at its start into the observable area. Returns the true
  // LiDAR poses at its first and last beam.
  std::pair<base::Pose2, base::Pose2> Insert(const base::LaserScan& scan,
                                             const std::vector<mapper::StampedPose>& odometry,
                                             const std::vector<mapper::StampedPose>& truth);

  // Fills result's truth, map_odometry, map_truth, observable (every cell when no truth was
  // inserted), both metrics and, from its paths, the trajectory error; and 'estimated'.
  void Finish(MappingRunResult& result);

 private:
  base::OccupancyValues truth_;
  bool deskew_;
  sim::Lidar lidar_;
  sim::Lidar exact_;  // noise-free, no-returns as +inf: what could have been seen
  mapper::OccupancyGrid by_odometry_, by_truth_, seen_;
  mapper::ScanInserter odometry_inserter_, truth_inserter_, seen_inserter_;
  // Makes the estimators, starting at 'start', unless made already.
  void StartEstimators(const base::Pose2& start);

  // One estimator per source of options.estimators, made at the first odometry sample.
  struct Estimated {
    PoseEstimator estimator;
    mapper::OccupancyGrid grid;
    mapper::ScanInserter inserter;
  };
  const sim::Model& model_;
  std::vector<MapPoses> sources_;
  EstimatorOptions estimator_options_;
  std::vector<Estimated> estimated_;
  sim::Rng unused_{0, "unused"};
  bool any_truth_ = false;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_RUN_MAPS_H_
