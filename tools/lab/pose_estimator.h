// Pose sources for mapping: where a run's scans are placed. odometry and truth are the run's own
// tracks; the estimators correct the odometry's drift:
//   ekf                 PoseEkf (mapper/pose_ekf.h): the odometry predicts, the world's range
//                       beacons correct
//   scan_matching       each scan matched (mapper/scan_matcher.h) against this source's own map
//                       so far, from the odometry's motion since the last match
//   ekf+scan_matching   the EKF, corrected by the beacons and by each scan's match (predicted by
//                       the EKF, its pose fed back as a measurement of the pose)
// A PoseEstimator is one of the three, fed the run's messages in time order; its path is the
// base_link estimate at every odometry sample.
#ifndef ODOLAB_TOOLS_LAB_POSE_ESTIMATOR_H_
#define ODOLAB_TOOLS_LAB_POSE_ESTIMATOR_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/map_metrics.h"
#include "mapper/occupancy_grid.h"
#include "mapper/pose_ekf.h"
#include "mapper/scan_matcher.h"

namespace odolab::tools {

enum class MapPoses { kOdometry, kTruth, kEkf, kScanMatching, kEkfScanMatching };

// "odometry", "truth", "ekf", "scan_matching", "ekf+scan_matching"; nullopt for anything else.
std::optional<MapPoses> ParseMapPoses(std::string_view name);
const char* MapPosesName(MapPoses source);
// Whether 'source' needs range beacons (the EKF's).
inline bool UsesBeacons(MapPoses source) {
  return source == MapPoses::kEkf || source == MapPoses::kEkfScanMatching;
}
inline bool UsesScanMatching(MapPoses source) {
  return source == MapPoses::kScanMatching || source == MapPoses::kEkfScanMatching;
}
// The names ParseMapPoses takes, as "a, b or c" for messages.
std::string MapPosesChoices();

// How the estimators are set up. The EKF's noise (see mapper/pose_ekf.h) is the robot
// software's belief about its wheels and beacons, set per scenario (mapper.ekf.*).
struct EstimatorOptions {
  // Separation and tick are the robot's nominal ones; the wheels' random walk by default as on
  // a normal floor (the tour: ATE 2.4 cm, NEES in its bounds on 68 % of the steps).
  mapper::PoseEkfOptions ekf = {.wheel_noise_m_per_sqrt_m = 0.01};
  mapper::ScanMatcherOptions matcher;
  // The EKF's heading change from the gyro instead of the wheels (PoseEkf::PredictWithGyro;
  // mapper.ekf.heading: gyro), its noise ekf.gyro_noise_rad_per_sqrt_s.
  bool gyro_heading = false;
  // The start: the pose is known (the lab places the robot at its spawn) to about this.
  double start_stddev_m = 0.005;
  double start_stddev_rad = 0.005;
  // The least uncertainty a scan match is trusted with (its own covariance comes from the
  // refinement's curvature, which knows nothing of the map's own errors).
  double match_stddev_m = 0.01;
  double match_stddev_rad = 0.005;
};

// One anchor's valid range at one instant.
struct BeaconRange {
  Eigen::Vector2d anchor;  // map frame
  double range_m = 0.0;
};

// What an estimator did over a run.
struct EstimatorStats {
  int ranges_used = 0;      // beacon ranges that corrected the EKF
  int ranges_rejected = 0;  // failed the NIS gate
  double nis_mean = 0.0;    // over the ranges used
  int scans_matched = 0;
  int scans_unmatched = 0;        // the prediction kept (too few returns, too poor a fit)
  double match_score_mean = 0.0;  // the mean likelihood of the matched scans' points
};

class PoseEstimator {
 public:
  // 'mount' is base_scan in base_link; 'start' the pose at the first odometry sample.
  PoseEstimator(MapPoses source, const EstimatorOptions& options, const base::Pose2& mount,
                const base::Pose2& start);

  MapPoses source() const { return source_; }
  // Folds in the odometry's estimate at 'stamp_s' (the increment from the previous one).
  void OnOdometry(double stamp_s, const base::Pose2& odometry);
  // Corrects with the beacon ranges of one instant (the EKF sources; ignored by the others).
  void OnBeacons(const std::vector<BeaconRange>& ranges);
  // A gyro sample (used with options.gyro_heading; ignored otherwise). Samples come in time
  // order, each before the first odometry sample of a later stamp; an odometry sample uses the
  // ones up to its own stamp, the last one's rate carried on to it.
  void OnGyro(const base::GyroSample& sample);
  // The sensor (base_scan) poses at the first and the last beam of 'scan', which fired
  // between odometry samples this estimator already has: interpolated on its path, or, for the
  // matching sources, matched against 'map' from that prediction (and the estimate corrected).
  std::pair<base::Pose2, base::Pose2> ScanPoses(const base::LaserScan& scan,
                                                const mapper::OccupancyGrid& map);

  // The base_link estimate at every odometry sample, and (the EKF sources) its covariance.
  const std::vector<mapper::StampedPose>& path() const { return path_; }
  const std::vector<Eigen::Matrix3d>& covariances() const { return covariances_; }
  const EstimatorStats& stats() const { return stats_; }

 private:
  MapPoses source_;
  EstimatorOptions options_;
  base::Pose2 mount_;
  std::optional<mapper::PoseEkf> ekf_;
  mapper::ScanMatcher matcher_;
  // scan_matching: the estimate is correction_ * odometry.
  base::Pose2 correction_;
  std::vector<mapper::StampedPose> odometry_;  // the odometry samples received
  // The gyro's heading integral: samples not yet used (newer than the last odometry sample),
  // and the integral up to the last used one.
  std::vector<base::GyroSample> gyro_pending_;
  bool gyro_started_ = false;
  double gyro_stamp_s_ = 0.0, gyro_rate_radps_ = 0.0, gyro_yaw_rad_ = 0.0;
  double gyro_yaw_at_odometry_rad_ = 0.0;  // the integral at the last odometry sample
  // The integral at 'stamp_s', after folding in the pending samples up to it.
  double GyroYawAt(double stamp_s);
  std::vector<mapper::StampedPose> path_;
  std::vector<Eigen::Matrix3d> covariances_;
  EstimatorStats stats_;
  double nis_sum_ = 0.0;
  double score_sum_ = 0.0;
};

// The NEES of an EKF path against the truth, step by step (yaw wrapped).
struct ConsistencyStats {
  int steps = 0;
  double nees_mean = 0.0;
  double in_bounds = 0.0;  // the share of steps within the two-sided 95 % bounds of chi2(3)
  double lower_bound = 0.0, upper_bound = 0.0;
};
ConsistencyStats NeesAgainstTruth(const std::vector<mapper::StampedPose>& path,
                                  const std::vector<Eigen::Matrix3d>& covariances,
                                  const std::vector<mapper::StampedPose>& truth);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_POSE_ESTIMATOR_H_
