// A drive's record as a ROS 1 bag (librosbag), with the topics the real Waffle Pi and the Gazebo
// model publish and the ROB521 Lab III nodes read (README "ROS 1"):
//
//   /sensor_state     turtlebot3_msgs/SensorState  int32 ticks at 30 Hz (they wrap as on the robot)
//   /joint_states     sensor_msgs/JointState       wheel_left_joint, wheel_right_joint (rad, rad/s)
//   /odom             nav_msgs/Odometry            odom -> base_footprint, from the origin (the
//                                                  lab's reset), the firmware's wheel odometry
//   /tf               tf2_msgs/TFMessage           odom -> base_footprint -> base_link
//   /tf_static        tf2_msgs/TFMessage           base_link -> base_scan (latched)
//   /scan             sensor_msgs/LaserScan        base_scan; inf or 0.0 for no return
//   /cmd_vel          geometry_msgs/Twist          as commanded, exactly zero when a step stops
//   /clock            rosgraph_msgs/Clock          simulated time, 100 Hz
//   /ground_truth/odom nav_msgs/Odometry           the truth: world -> base_footprint
//   /map_truth        nav_msgs/OccupancyGrid       the world's ground truth (latched)
//
// The firmware's topics come from FirmwareTopics (as the live node's), the messages are written
// through ros1::BagFile (tools/ros/bag_file.h).
// The truth is on its own topics, never mixed with what the robot measures.
#ifndef ODOLAB_TOOLS_ROS_BAG_WRITER_H_
#define ODOLAB_TOOLS_ROS_BAG_WRITER_H_

#include <cstdint>
#include <string>

#include "mapper/base/occupancy_values.h"
#include "tools/lab/drive_record.h"
#include "tools/ros/firmware_topics.h"

namespace odolab::tools {

struct BagOptions {
  // Real robots' timing (README "ROS 1"): each firmware message (/sensor_state with its
  // /joint_states, /odom and /tf) is stamped up to 'jitter_s' late (uniform) and dropped with
  // probability 'drop_rate', drawn from the "bag" stream of 'seed'.
  double jitter_s = 0.0;
  double drop_rate = 0.0;
  std::uint64_t seed = 1;
  double clock_rate_hz = 100.0;
  OdomSource odom = OdomSource::kFirmware;
};

// What WriteBag wrote: message counts.
struct BagSummary {
  std::int64_t sensor_states = 0;
  std::int64_t scans = 0;
  std::int64_t commands = 0;
  std::int64_t dropped = 0;
};

// Writes 'record' to the bag 'path' (truncated first), with 'truth' as /map_truth. Throws
// std::runtime_error when the bag cannot be written.
BagSummary WriteBag(const DriveRecord& record, const base::OccupancyValues& truth,
                    const BagOptions& options, const std::string& path);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_ROS_BAG_WRITER_H_
