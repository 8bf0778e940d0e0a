// `odolab drive`: run a drive script in a world and record what the robot's sensors said and
// where it really was.
#ifndef ODOLAB_TOOLS_CLI_DRIVE_H_
#define ODOLAB_TOOLS_CLI_DRIVE_H_

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "tools/cli/output_set.h"
#include "tools/lab/drive_record.h"

namespace odolab::tools {

// The files of 'record' (see README "odolab drive") as their bytes, by name: encoders.csv
// (t_s,left_ticks,right_ticks), truth.csv and odometry.csv (t_s,x_m,y_m,yaw_rad), scans.jsonl (one
// LaserScan per line) and summary.json.
std::vector<std::pair<std::string, std::string>> DriveFiles(const DriveRecord& record);

// summary.json: {"world", "robot", "seed", "dt_s", "completed", "duration_s", "start_truth",
// "end_truth", "end_odometry", "left_ticks", "right_ticks" (unwrapped), "scans", "lidar_mount",
// "contact_steps", "incidents", "config" (tools/cli/run_config.h)}.
nlohmann::json DriveSummaryJson(const DriveRecord& record);

// The names DriveFiles returns, in its order.
const std::vector<std::string>& DriveFileNames();

// Records the drive and writes its files into out_dir, all or none (tools/cli/output_set.h).
// Throws base::InputError on bad input, std::runtime_error when the robot got stuck (after
// writing the record up to then).
void RunDrive(const DriveOptions& options, std::ostream& log);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_DRIVE_H_
