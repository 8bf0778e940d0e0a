// The messages that cross from the simulator (truth) to the robot's software (estimates), in the
// spirit of ROS sensor_msgs/LaserScan, turtlebot3_msgs/SensorState and geometry_msgs/Twist (the
// pose, geometry_msgs/Pose2D, is mapper/base/pose2.h).
// sim/ produces them; mapper/ consumes them; neither side needs the other's headers for this.
#ifndef ODOLAB_MAPPER_BASE_MESSAGES_H_
#define ODOLAB_MAPPER_BASE_MESSAGES_H_

#include <cmath>
#include <cstdint>
#include <vector>

#include "mapper/base/pose2.h"

namespace odolab::base {

// One LiDAR revolution, laid out like sensor_msgs/LaserScan. Beam i points at
// angle_min_rad + i * angle_increment_rad in the sensor frame and was measured at
// stamp_s + i * time_increment_s.
//
// Range conventions (see README "LiDAR"; IsReturn below is the one test of them):
//   in [range_min_m, range_max_m] (and > 0)   a return: a measured range in metres
//   +inf, or above range_max_m                nothing within range (REP 117; the simulator's
//                                             default no-return)
//   0.0, NaN, or below range_min_m            no reading: the real LDS-01 driver's no-return,
//                                             a target too close, the sensor inside an obstacle
struct LaserScan {
  double stamp_s = 0.0;
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double time_increment_s = 0.0;
  double scan_time_s = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::vector<float> ranges_m;
};

// Returns true if 'range_m' is a return of a scan measuring [range_min_m, range_max_m]: a
// positive reading within those limits (the bounds included, as sensor_msgs/LaserScan reads).
inline bool IsReturn(float range_m, double range_min_m, double range_max_m) {
  return range_m > 0.0f && range_m >= range_min_m && range_m <= range_max_m;
}
inline bool IsReturn(float range_m, const LaserScan& scan) {
  return IsReturn(range_m, scan.range_min_m, scan.range_max_m);
}

// Returns true if 'range_m', not a return, says there is nothing within range_max_m (+inf, or
// beyond the limit), so a mapper may clear along the beam; false for a return and for "no
// reading" (0.0, NaN, below range_min_m).
inline bool IsNothingWithinRange(float range_m, const LaserScan& scan) {
  return range_m > scan.range_max_m;
}

// Cumulative wheel encoder counts at one instant, as turtlebot3_msgs/SensorState carries them.
// The counters are int32 and wrap around; consumers difference consecutive samples.
struct EncoderSample {
  double stamp_s = 0.0;
  std::int32_t left_ticks = 0;
  std::int32_t right_ticks = 0;
};

// The yaw rate a gyro measured at one instant (sensor_msgs/Imu's angular_velocity.z): the mean
// rate over the sample period that ends at 'stamp_s', in base_link, counter-clockwise positive.
struct GyroSample {
  double stamp_s = 0.0;
  double yaw_rate_radps = 0.0;
};

// A cmd_vel (geometry_msgs/Twist in base_link, planar): forward speed and yaw rate.
struct Twist {
  double linear_mps = 0.0;
  double angular_radps = 0.0;
};

}  // namespace odolab::base

#endif  // ODOLAB_MAPPER_BASE_MESSAGES_H_
