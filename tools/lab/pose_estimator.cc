#include "tools/lab/pose_estimator.h"

#include <Eigen/Dense>
#include <cmath>

#include "tools/lab/mapping_run.h"

namespace odolab::tools {
namespace {

struct Named {
  MapPoses source;
  const char* name;
};
constexpr Named kNames[] = {{MapPoses::kOdometry, "odometry"},
                            {MapPoses::kTruth, "truth"},
                            {MapPoses::kEkf, "ekf"},
                            {MapPoses::kScanMatching, "scan_matching"},
                            {MapPoses::kEkfScanMatching, "ekf+scan_matching"}};

}  // namespace

std::optional<MapPoses> ParseMapPoses(std::string_view name) {
  for (const Named& n : kNames) {
    if (name == n.name) return n.source;
  }
  return std::nullopt;
}

const char* MapPosesName(MapPoses source) {
  for (const Named& n : kNames) {
    if (n.source == source) return n.name;
  }
  return "?";
}

std::string MapPosesChoices() {
  std::string text;
  constexpr int kCount = sizeof(kNames) / sizeof(kNames[0]);
  for (int i = 0; i < kCount; ++i) {
    if (i > 0) text += i + 1 == kCount ? " or " : ", ";
    text += kNames[i].name;
  }
  return text;
}

PoseEstimator::PoseEstimator(MapPoses source, const EstimatorOptions& options,
                             const base::Pose2& mount, const base::Pose2& start)
    : source_(source), options_(options), mount_(mount), matcher_(options.matcher) {
  if (UsesBeacons(source)) {
    const double m2 = options.start_stddev_m * options.start_stddev_m;
    const double r2 = options.start_stddev_rad * options.start_stddev_rad;
    ekf_.emplace(options.ekf, start, Eigen::Vector3d(m2, m2, r2).asDiagonal());
  } else {
    correction_ = start;  // until the first odometry sample: the start itself
  }
}

double PoseEstimator::GyroYawAt(double stamp_s) {
  std::size_t used = 0;
  for (; used < gyro_pending_.size() && gyro_pending_[used].stamp_s <= stamp_s; ++used) {
    const base::GyroSample& g = gyro_pending_[used];
    // A sample is the mean rate since the one before (the first: since its own stamp).
    if (gyro_started_) gyro_yaw_rad_ += g.yaw_rate_radps * (g.stamp_s - gyro_stamp_s_);
    gyro_started_ = true;
    gyro_stamp_s_ = g.stamp_s;
    gyro_rate_radps_ = g.yaw_rate_radps;
  }
  gyro_pending_.erase(gyro_pending_.begin(), gyro_pending_.begin() + used);
  if (!gyro_started_) return 0.0;
  return gyro_yaw_rad_ + gyro_rate_radps_ * (stamp_s - gyro_stamp_s_);
}

void PoseEstimator::OnGyro(const base::GyroSample& sample) {
  if (ekf_ && options_.gyro_heading) gyro_pending_.push_back(sample);
}

void PoseEstimator::OnOdometry(double stamp_s, const base::Pose2& odometry) {
  if (ekf_ && options_.gyro_heading) {
    const double yaw = GyroYawAt(stamp_s);
    if (!odometry_.empty()) {
      ekf_->PredictWithGyro(odometry_.back().pose.Inverse().Compose(odometry),
                            yaw - gyro_yaw_at_odometry_rad_, stamp_s - odometry_.back().stamp_s);
    }
    gyro_yaw_at_odometry_rad_ = yaw;
  } else if (ekf_) {
    if (!odometry_.empty()) ekf_->Predict(odometry_.back().pose.Inverse().Compose(odometry));
  } else if (odometry_.empty()) {
    correction_ = correction_.Compose(odometry.Inverse());  // the first sample lands on the start
  }
  odometry_.push_back({stamp_s, odometry});
  if (ekf_) {
    path_.push_back({stamp_s, ekf_->pose()});
    covariances_.push_back(ekf_->covariance());
  } else {
    path_.push_back({stamp_s, correction_.Compose(odometry)});
  }
}

void PoseEstimator::OnBeacons(const std::vector<BeaconRange>& ranges) {
  if (!ekf_) return;
  for (const BeaconRange& range : ranges) {
    const mapper::CorrectionResult result = ekf_->CorrectRange(range.anchor, range.range_m);
    if (result.accepted) {
      ++stats_.ranges_used;
      nis_sum_ += result.nis;
      stats_.nis_mean = nis_sum_ / stats_.ranges_used;
    } else {
      ++stats_.ranges_rejected;
    }
  }
}

std::pair<base::Pose2, base::Pose2> PoseEstimator::ScanPoses(const base::LaserScan& scan,
                                                             const mapper::OccupancyGrid& map) {
  const double start = scan.stamp_s;
  const double end =
      scan.stamp_s + scan.time_increment_s * (static_cast<double>(scan.ranges_m.size()) - 1);
  const base::Pose2 predicted_start = PoseAt(path_, start);
  const base::Pose2 predicted_end = PoseAt(path_, end);
  const base::Pose2 s0 = predicted_start.Compose(mount_);
  const base::Pose2 s1 = predicted_end.Compose(mount_);
  if (!UsesScanMatching(source_)) return {s0, s1};

  const std::vector<Eigen::Vector2d> points = mapper::ScanPoints(scan, s0, &s1);
  const mapper::LikelihoodField field = matcher_.Field(map, s0, scan.range_max_m);
  const mapper::ScanMatch match = matcher_.Match(points, s0, field);
  if (!match.matched) {
    ++stats_.scans_unmatched;
    return {s0, s1};
  }
  ++stats_.scans_matched;
  score_sum_ += match.score;
  stats_.match_score_mean = score_sum_ / stats_.scans_matched;
  const base::Pose2 m0 = match.pose;
  const base::Pose2 m1 = m0.Compose(s0.Inverse().Compose(s1));
  const base::Pose2 unmount = mount_.Inverse();
  const base::Pose2 base_start = m0.Compose(unmount);
  if (!ekf_) {
    // From the scan's start on, the estimate is the odometry carried by the new correction.
    correction_ = base_start.Compose(PoseAt(odometry_, start).Inverse());
    for (std::size_t i = path_.size(); i-- > 0 && path_[i].stamp_s >= start;) {
      path_[i].pose = correction_.Compose(odometry_[i].pose);
    }
    return {m0, m1};
  }
  // The fused filter: the match, carried to now by the filter's own motion since the scan's
  // start, measures the current pose. Its covariance is the sensor pose's turned to base_link
  // (a yaw error moves base_link by the mount's lever arm), plus the floor.
  const base::Pose2 now = ekf_->pose();
  const base::Pose2 z = base_start.Compose(predicted_start.Inverse().Compose(now));
  const double c = std::cos(m0.yaw_rad);
  const double s = std::sin(m0.yaw_rad);
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
  j(0, 2) = -s * unmount.x_m - c * unmount.y_m;
  j(1, 2) = c * unmount.x_m - s * unmount.y_m;
  const double fm = options_.match_stddev_m * options_.match_stddev_m;
  const double fr = options_.match_stddev_rad * options_.match_stddev_rad;
  Eigen::Matrix3d r = j * match.covariance * j.transpose();
  r += Eigen::Vector3d(fm, fm, fr).asDiagonal();
  ekf_->CorrectPose(z, r);
  path_.back().pose = ekf_->pose();
  covariances_.back() = ekf_->covariance();
  return {m0, m1};
}

ConsistencyStats NeesAgainstTruth(const std::vector<mapper::StampedPose>& path,
                                  const std::vector<Eigen::Matrix3d>& covariances,
                                  const std::vector<mapper::StampedPose>& truth) {
  ConsistencyStats stats;
  stats.lower_bound = mapper::ChiSquareQuantile(3, 0.025);
  stats.upper_bound = mapper::ChiSquareQuantile(3, 0.975);
  if (truth.empty()) return stats;
  double sum = 0.0;
  int inside = 0;
  for (std::size_t i = 0; i < path.size() && i < covariances.size(); ++i) {
    const double t = path[i].stamp_s;
    if (t < truth.front().stamp_s || t > truth.back().stamp_s) continue;
    const base::Pose2 true_pose = PoseAt(truth, t);
    const Eigen::Vector3d e(path[i].pose.x_m - true_pose.x_m, path[i].pose.y_m - true_pose.y_m,
                            base::WrapAngle(path[i].pose.yaw_rad - true_pose.yaw_rad));
    const double nees = e.dot(covariances[i].inverse() * e);
    sum += nees;
    inside += nees >= stats.lower_bound && nees <= stats.upper_bound;
    ++stats.steps;
  }
  if (stats.steps > 0) {
    stats.nees_mean = sum / stats.steps;
    stats.in_bounds = static_cast<double>(inside) / stats.steps;
  }
  return stats;
}

}  // namespace odolab::tools
