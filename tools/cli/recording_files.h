// Reading a recording folder back (`odolab map --from DIR`): what `odolab drive` writes
// (README "odolab drive"), or the same files written by the user's own code.
#ifndef ODOLAB_TOOLS_CLI_RECORDING_FILES_H_
#define ODOLAB_TOOLS_CLI_RECORDING_FILES_H_

#include <string>

#include "tools/lab/recording_map.h"
#include "tools/lab/scenario.h"

namespace odolab::tools {

// Reads DIR/scans.jsonl (required: one LaserScan per line, the fields `odolab scan --json`
// prints), DIR/odometry.csv (required: t_s,x_m,y_m,yaw_rad; the poses to map at), DIR/truth.csv
// (optional, same columns), DIR/beacons.csv (optional: t_s,anchor,range_m[,true_range_m,
// line_of_sight], the ranges the EKF pose sources correct with), DIR/gyro.csv (optional:
// t_s,yaw_rate_radps[,true_yaw_rate_radps], the EKF's heading with mapper.ekf.heading: gyro)
// and DIR/summary.json (optional: the
// world, robot, overrides and seed the recording was made with). 'world', when not empty, names the
// world instead (it is needed without a summary). Fills 'recording' and returns a scenario holding
// the setup, with the default mapper. Throws base::InputError naming the file, line and key of
// anything malformed.
Scenario ReadRecordingFolder(const std::string& dir, const std::string& world,
                             Recording& recording);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_RECORDING_FILES_H_
