// Mapping a recording instead of a live run (`odolab map --from DIR`): the scans of a `drive`
// recording, or of the user's own code, placed at the poses of an odometry track that may be the
// user's own, with the same mapper, truth, metrics and pictures as a scenario's run.
#ifndef ODOLAB_TOOLS_LAB_RECORDING_MAP_H_
#define ODOLAB_TOOLS_LAB_RECORDING_MAP_H_

#include <optional>
#include <string>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/map_metrics.h"
#include "tools/lab/mapping_run.h"

namespace odolab::tools {

// One row of a recording's beacons.csv: one anchor's range at one instant.
struct RecordedRange {
  double stamp_s = 0.0;
  std::string anchor;             // the world file's anchor id
  std::optional<double> range_m;  // none: no reading (a dropout, or beyond the maximum range)
  int line = 0;                   // in the file, for messages
};

struct Recording {
  std::vector<base::LaserScan> scans;         // in time order; stamp = when beam 0 fired
  std::vector<mapper::StampedPose> odometry;  // base_link poses to map at, in time order
  std::vector<mapper::StampedPose> truth;     // the true base_link poses (empty: unknown)
  // The beacon ranges, in time order (rows of one stamp are one sample), and the file they
  // came from (empty: the recording has none).
  std::vector<RecordedRange> beacons;
  std::string beacons_path;
  // The gyro's samples, in time order (empty: the recording has none; gyro.csv).
  std::vector<base::GyroSample> gyro;
};

// Maps 'recording' in options.world with options.robot's LiDAR mount (after options.overrides),
// with options' mapper (preset, resolution, obstacle side, de-skew: every beam at the pose
// interpolated at its own time). map_odometry is at recording.odometry; with a truth track also
// map_truth, the observable area (noise-free scans from the true poses; else the whole world)
// and the trajectory error. The estimators (options.estimators) get the odometry and the beacon
// ranges and gyro samples in time order, as a live run gives them (an odometry sample before a
// range of the same stamp, after a gyro sample of the same stamp). Throws base::InputError on a bad
// world, robot or option, or a beacon row naming an anchor the world does not have.
MappingRunResult MapRecording(const Recording& recording, const MappingRunOptions& options);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_RECORDING_MAP_H_
