// CARMEN log files (the format of the Radish / Freiburg SLAM data sets, e.g. the Intel Research
// Lab log): FLASER, RLASER, ROBOTLASER1 and ODOM lines. See README "File formats".
#ifndef ODOLAB_MAPPER_CARMEN_LOG_H_
#define ODOLAB_MAPPER_CARMEN_LOG_H_

#include <string>
#include <vector>

#include "mapper/base/messages.h"

namespace odolab::mapper {

struct CarmenScan {
  int line = 0;         // 1-based line in the file
  std::string message;  // FLASER, RLASER or ROBOTLASER1
  double timestamp_s = 0.0;
  base::LaserScan scan;    // CARMEN's no-returns (at or beyond the maximum range) read +inf
  base::Pose2 laser_pose;  // the laser in the world (or odometry) frame
  base::Pose2 robot_pose;
};

struct CarmenOdometry {
  int line = 0;
  double timestamp_s = 0.0;
  base::Pose2 pose;
  double tv_mps = 0.0;
  double rv_radps = 0.0;
};

struct CarmenLog {
  std::vector<CarmenScan> scans;         // sorted by timestamp (stable)
  std::vector<CarmenOdometry> odometry;  // sorted by timestamp (stable)
  int other_lines = 0;                   // messages of other types (PARAM, SYNC, NEFF, ...)
};

struct CarmenOptions {
  // FLASER and RLASER carry no geometry: CARMEN's readlog assumes a SICK with this maximum
  // range (80 m); a reading at or beyond it is a no-return (Intel's are 81.83), read as +inf.
  double flaser_max_range_m = 80.0;
};

// The beam geometry CARMEN guesses for an old-style laser line of 'beams' readings
// (carmen_laser_guess_fov / _angle_increment): all start at -pi/2; 181 and 180 beams step 1
// degree (180: "last beam ignored", so -90 .. +89), 361 and 360 step 0.5, 401 and 400 step 0.25;
// any other count spreads the beams evenly over 180 degrees.
void GuessFlaserGeometry(int beams, double& start_angle_rad, double& increment_rad);

// Parses the log at 'path'. Throws InputError naming the file and line of a malformed line.
CarmenLog ReadCarmenLog(const std::string& path, const CarmenOptions& options = {});

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_CARMEN_LOG_H_
