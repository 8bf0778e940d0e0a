// A bag's scans placed where the robot believed it was (`odolab replay --bag`): /scan (as
// sensor_msgs/LaserScan reads, the real driver's 0.0 "no reading" included) at base_scan poses
// from one of three sources, interpolated at each scan's first and last beam:
//
//   sensor_state  wheel odometry integrated from /sensor_state's int32 counters (wrap-around
//                 handled; counters may start anywhere) with the given, usually nominal, wheel
//                 radius, separation and ticks per turn: what the robot's own software knows
//   odom          the poses of /odom (nav_msgs/Odometry; the firmware's, or Gazebo's truth)
//   tf            tf odom -> base_footprint (-> base_link) from /tf
//
// base_link -> base_scan comes from /tf_static when the bag has it, else from the robot preset.
#ifndef ODOLAB_TOOLS_ROS_BAG_SCANS_H_
#define ODOLAB_TOOLS_ROS_BAG_SCANS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/odometry.h"

namespace odolab::tools {

enum class BagPoses { kSensorState, kOdom, kTf };

struct BagScansOptions {
  std::string scan_topic = "/scan";
  std::string sensor_topic = "/sensor_state";
  std::string odom_topic = "/odom";
  BagPoses poses = BagPoses::kSensorState;
  mapper::OdometryOptions odometry;  // kSensorState: the wheels the robot's software assumes
  base::Pose2 mount;                 // base_scan in base_link when /tf_static lacks it
};

// One scan with the base_scan pose (in odom) when its first beam fired and when its last did.
struct BagScan {
  base::LaserScan scan;
  base::Pose2 pose, pose_end;
};

struct BagScans {
  std::vector<BagScan> scans;
  std::int64_t scans_outside = 0;  // scans left out: not within the poses' time span
  std::int64_t pose_samples = 0;
  std::int64_t out_of_order = 0;  // pose samples left out: stamped before the one before
  base::Pose2 mount;
  std::string mount_source;           // "/tf_static" or "the robot preset"
  base::Pose2 final_pose;             // base_link at the last pose sample
  double start_s = 0.0, end_s = 0.0;  // the poses' time span (header stamps)
};

// Reads and places the scans. Throws base::InputError naming the bag (and topic) when it is not
// a bag, lacks a topic, or has no poses of the chosen source.
BagScans ReadBagScans(const std::string& path, const BagScansOptions& options);

// "sensor_state", "odom" or "tf".
const char* BagPosesName(BagPoses poses);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_ROS_BAG_SCANS_H_
