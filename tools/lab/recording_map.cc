#include "tools/lab/recording_map.h"

#include <limits>

#include "sim/model.h"
#include "tools/lab/run_maps.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

MappingRunResult MapRecording(const Recording& recording, const MappingRunOptions& options) {
  const RunSetup setup =
      LoadRunSetup(options.world, options.robot, options.overrides, options.seed);
  MappingRunResult result;
  result.model = sim::CompileModel(setup.world, setup.robot);
  result.seed = setup.seed;
  result.odometry_path = recording.odometry;
  result.truth_path = recording.truth;
  RunMaps maps(*result.model, options);
  // The estimators see the odometry in time order, up to the last beam of each scan first.
  std::size_t fed = 0;
  const auto feed_until = [&](double stamp_s) {
    while (fed < recording.odometry.size() &&
           (fed == 0 || recording.odometry[fed - 1].stamp_s < stamp_s)) {
      maps.OnOdometry(recording.odometry[fed].stamp_s, recording.odometry[fed].pose);
      ++fed;
    }
  };
  for (const base::LaserScan& scan : recording.scans) {
    feed_until(scan.stamp_s +
               scan.time_increment_s * (static_cast<double>(scan.ranges_m.size()) - 1));
    maps.Insert(scan, recording.odometry, recording.truth);
    if (!recording.truth.empty()) result.last_scan_pose = PoseAt(recording.truth, scan.stamp_s);
    result.last_scan = scan;
    ++result.scans;
  }
  feed_until(std::numeric_limits<double>::infinity());
  if (!recording.odometry.empty()) {
    result.duration_s = recording.odometry.back().stamp_s - recording.odometry.front().stamp_s;
  }
  result.completed = true;
  maps.Finish(result);
  return result;
}

}  // namespace odolab::tools
