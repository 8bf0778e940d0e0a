// The messages that cross from the simulator (truth) to the robot's software (estimates), in the
// spirit of ROS geometry_msgs/Pose2D, sensor_msgs/LaserScan and turtlebot3_msgs/SensorState.
// sim/ produces them; mapper/ consumes them; neither side needs the other's headers for this.
#ifndef ODOLAB_MAPPER_BASE_MESSAGES_H_
#define ODOLAB_MAPPER_BASE_MESSAGES_H_

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace odolab::base {

// Returns 'angle_rad' wrapped to (-pi, pi].
inline double WrapAngle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * std::numbers::pi);  // in [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += 2.0 * std::numbers::pi;
  return wrapped;
}

// A planar pose: position in metres and heading in radians (REP-103: x forward, y left, yaw CCW).
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  // Returns this * other: 'other' is expressed in this pose's frame.
  Pose2 Compose(const Pose2& other) const {
    const double c = std::cos(yaw_rad);
    const double s = std::sin(yaw_rad);
    return {x_m + c * other.x_m - s * other.y_m, y_m + s * other.x_m + c * other.y_m,
            WrapAngle(yaw_rad + other.yaw_rad)};
  }
  bool operator==(const Pose2&) const = default;
};

// One LiDAR revolution, laid out like sensor_msgs/LaserScan. Beam i points at
// angle_min_rad + i * angle_increment_rad in the sensor frame and was measured at
// stamp_s + i * time_increment_s.
//
// Range conventions (see README "LiDAR"):
//   +inf       no return (REP 117; the simulator's default)
//   0.0        no return as the real LDS-01 driver publishes it, or a target closer than
//              range_min_m (too close / sensor inside an obstacle)
//   otherwise  a measured range in metres, in [range_min_m, range_max_m]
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

// Cumulative wheel encoder counts at one instant, as turtlebot3_msgs/SensorState carries them.
// The counters are int32 and wrap around; consumers difference consecutive samples.
struct EncoderSample {
  double stamp_s = 0.0;
  std::int32_t left_ticks = 0;
  std::int32_t right_ticks = 0;
};

}  // namespace odolab::base

#endif  // ODOLAB_MAPPER_BASE_MESSAGES_H_
