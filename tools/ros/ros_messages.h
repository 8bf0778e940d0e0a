// C++17, ROS headers (see messages.h): odolab's plain messages as ROS 1 messages, for the two
// files that send them (bag_file.cc, live_node.cc).
#ifndef ODOLAB_TOOLS_ROS_ROS_MESSAGES_H_
#define ODOLAB_TOOLS_ROS_ROS_MESSAGES_H_

#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>
#include <turtlebot3_msgs/SensorState.h>

#include <algorithm>
#include <cmath>

#include "tools/ros/messages.h"

namespace odolab::ros1::msg {

// ROS reads time 0 as "no time" (tf2 looks up the latest transform, rospy waits for a clock):
// odolab's first instant, t = 0, is stamped 1 ns, as rosbag receives it.
inline ros::Time Stamp(double t_s) {
  return std::max(ros::Time(std::max(t_s, 0.0)), ros::TIME_MIN);
}

inline geometry_msgs::Quaternion YawQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

inline turtlebot3_msgs::SensorState SensorState(double stamp_s, std::uint32_t seq,
                                                std::int32_t left_ticks, std::int32_t right_ticks) {
  turtlebot3_msgs::SensorState state;
  state.header.seq = seq;
  state.header.stamp = Stamp(stamp_s);
  state.torque = true;
  state.left_encoder = left_ticks;
  state.right_encoder = right_ticks;
  state.battery = 12.2f;
  return state;
}

inline sensor_msgs::JointState JointState(double stamp_s, double left_rad, double right_rad,
                                          double left_radps, double right_radps) {
  sensor_msgs::JointState joints;
  joints.header.stamp = Stamp(stamp_s);
  joints.name = {"wheel_left_joint", "wheel_right_joint"};
  joints.position = {left_rad, right_rad};
  joints.velocity = {left_radps, right_radps};
  return joints;
}

inline nav_msgs::Odometry Odometry(double stamp_s, const std::string& frame,
                                   const std::string& child, const Pose3& pose,
                                   const Twist2& twist) {
  nav_msgs::Odometry odom;
  odom.header.stamp = Stamp(stamp_s);
  odom.header.frame_id = frame;
  odom.child_frame_id = child;
  odom.pose.pose.position.x = pose.x;
  odom.pose.pose.position.y = pose.y;
  odom.pose.pose.position.z = pose.z;
  odom.pose.pose.orientation = YawQuaternion(pose.yaw);
  odom.twist.twist.linear.x = twist.vx;
  odom.twist.twist.linear.y = twist.vy;
  odom.twist.twist.angular.z = twist.wz;
  return odom;
}

inline tf2_msgs::TFMessage Tf(const std::vector<Transform>& transforms) {
  tf2_msgs::TFMessage message;
  for (const Transform& t : transforms) {
    geometry_msgs::TransformStamped tf;
    tf.header.stamp = Stamp(t.stamp_s);
    tf.header.frame_id = t.parent;
    tf.child_frame_id = t.child;
    tf.transform.translation.x = t.pose.x;
    tf.transform.translation.y = t.pose.y;
    tf.transform.translation.z = t.pose.z;
    tf.transform.rotation = YawQuaternion(t.pose.yaw);
    message.transforms.push_back(tf);
  }
  return message;
}

inline sensor_msgs::LaserScan LaserScan(const Scan& s) {
  sensor_msgs::LaserScan scan;
  scan.header.stamp = Stamp(s.stamp_s);
  scan.header.frame_id = s.frame_id;
  scan.angle_min = static_cast<float>(s.angle_min);
  scan.angle_max = static_cast<float>(s.angle_max);
  scan.angle_increment = static_cast<float>(s.angle_increment);
  scan.time_increment = static_cast<float>(s.time_increment);
  scan.scan_time = static_cast<float>(s.scan_time);
  scan.range_min = static_cast<float>(s.range_min);
  scan.range_max = static_cast<float>(s.range_max);
  if (s.ranges != nullptr) scan.ranges = *s.ranges;
  return scan;
}

inline geometry_msgs::Twist Twist(double linear_mps, double angular_radps) {
  geometry_msgs::Twist twist;
  twist.linear.x = linear_mps;
  twist.angular.z = angular_radps;
  return twist;
}

inline rosgraph_msgs::Clock Clock(double stamp_s) {
  rosgraph_msgs::Clock clock;
  clock.clock = Stamp(stamp_s);
  return clock;
}

inline nav_msgs::OccupancyGrid OccupancyGrid(const Grid& g) {
  nav_msgs::OccupancyGrid grid;
  grid.header.stamp = Stamp(g.stamp_s);
  grid.header.frame_id = g.frame_id;
  grid.info.map_load_time = Stamp(g.stamp_s);
  grid.info.resolution = static_cast<float>(g.resolution);
  grid.info.width = static_cast<std::uint32_t>(g.width);
  grid.info.height = static_cast<std::uint32_t>(g.height);
  grid.info.origin.position.x = g.origin.x;
  grid.info.origin.position.y = g.origin.y;
  grid.info.origin.orientation = YawQuaternion(g.origin.yaw);
  if (g.data != nullptr) grid.data = *g.data;
  return grid;
}

}  // namespace odolab::ros1::msg

#endif  // ODOLAB_TOOLS_ROS_ROS_MESSAGES_H_
