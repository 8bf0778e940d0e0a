// A laser log's trajectory by scan matching (`odolab replay --poses scan_matching`): the scans,
// in the order recorded, each matched (mapper/scan_matcher.h) against the map of the ones before
// it from a prediction by the log's raw odometry (the last match's correction, carried by the
// odometry's motion since), then inserted at the pose found. Incremental, as the scan-matching
// pose source of a mapping run (tools/lab/pose_estimator.h): no loop closure, so the drift is
// reduced, not removed.
#ifndef ODOLAB_TOOLS_LAB_MATCHED_TRACK_H_
#define ODOLAB_TOOLS_LAB_MATCHED_TRACK_H_

#include <vector>

#include "mapper/base/messages.h"
#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "mapper/scan_matcher.h"
#include "tools/lab/cancel.h"

namespace odolab::tools {

struct MatchedTrack {
  std::vector<base::Pose2> laser_poses;  // one per scan, in its order
  int matched = 0;
  int unmatched = 0;        // the prediction kept (too few returns, too poor a fit, the first scan)
  double score_mean = 0.0;  // the mean likelihood of the matched scans' points
};

// Places 'scans' (laser poses 'odometry' by the odometry, one per scan) on 'grid' with
// 'inserter', matching each first. Throws Cancelled (run_loop.h) when 'cancel' is set.
MatchedTrack MatchAlongOdometry(const std::vector<const base::LaserScan*>& scans,
                                const std::vector<base::Pose2>& odometry,
                                const mapper::ScanMatcherOptions& options,
                                mapper::ScanInserter& inserter, mapper::OccupancyGrid& grid,
                                const CancelToken* cancel = nullptr);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_MATCHED_TRACK_H_
