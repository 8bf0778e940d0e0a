#include "tools/lab/matched_track.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace odolab::tools {

MatchedTrack MatchAlongOdometry(const std::vector<const base::LaserScan*>& scans,
                                const std::vector<base::Pose2>& odometry,
                                const mapper::ScanMatcherOptions& options,
                                mapper::ScanInserter& inserter, mapper::OccupancyGrid& grid,
                                const CancelToken* cancel) {
  if (scans.size() != odometry.size()) {
    throw std::invalid_argument("MatchAlongOdometry: one odometry pose per scan");
  }
  const mapper::ScanMatcher matcher(options);
  MatchedTrack track;
  track.laser_poses.reserve(scans.size());
  base::Pose2 correction;  // world frame: the estimate is correction * odometry
  double score_sum = 0.0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (IsCancelled(cancel)) {
      throw Cancelled("at scan " + std::to_string(i) + " of " + std::to_string(scans.size()) +
                      " of the scan matching");
    }
    const base::LaserScan& scan = *scans[i];
    const base::Pose2 predicted = correction.Compose(odometry[i]);
    base::Pose2 pose = predicted;
    double farthest = 0.0;
    for (const float r : scan.ranges_m) {
      if (base::IsReturn(r, scan)) farthest = std::max(farthest, static_cast<double>(r));
    }
    const std::vector<Eigen::Vector2d> points = mapper::ScanPoints(scan, predicted);
    const mapper::ScanMatch match =
        matcher.Match(points, predicted, matcher.Field(grid, predicted, farthest));
    if (match.matched) {
      pose = match.pose;
      correction = pose.Compose(odometry[i].Inverse());
      ++track.matched;
      score_sum += match.score;
    } else {
      ++track.unmatched;
    }
    inserter.Insert(scan, pose, grid);
    track.laser_poses.push_back(pose);
  }
  track.score_mean = track.matched > 0 ? score_sum / track.matched : 0.0;
  return track;
}

}  // namespace odolab::tools
