// The ROS 1 messages odolab sends, as plain values, and MessageSink, where they go: a bag
// (BagFile, tools/ros/bag_file.h) or the live node's publishers (LiveNode, tools/ros/live_node.h).
// Debian's ROS 1 message headers need C++17 (they use std::allocator<void>::rebind, which C++20
// removed), so only the two C++17 files behind these interfaces include them: the rest of odolab,
// in C++20, never sees a ROS header.
#ifndef ODOLAB_TOOLS_ROS_MESSAGES_H_
#define ODOLAB_TOOLS_ROS_MESSAGES_H_

#include <cstdint>
#include <string>
#include <vector>

namespace odolab::ros1 {

// A planar pose lifted to 3D: (x, y, z) and a yaw about z.
struct Pose3 {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
};

struct Transform {
  double stamp_s = 0.0;
  std::string parent, child;
  Pose3 pose;
};

// Planar velocities in the child frame.
struct Twist2 {
  double vx = 0.0, vy = 0.0, wz = 0.0;
};

struct Scan {
  double stamp_s = 0.0;
  std::string frame_id;
  double angle_min = 0.0, angle_max = 0.0, angle_increment = 0.0, time_increment = 0.0;
  double scan_time = 0.0, range_min = 0.0, range_max = 0.0;
  const std::vector<float>* ranges = nullptr;
};

struct Grid {
  double stamp_s = 0.0;
  std::string frame_id;
  double resolution = 0.0;
  int width = 0, height = 0;
  Pose3 origin;
  const std::vector<std::int8_t>* data = nullptr;
};

// Where messages go. Each goes on 'topic', its header stamped 'stamp_s' (simulated s); a bag
// also receives it then. Implementations throw std::runtime_error on a failed write.
class MessageSink {
 public:
  virtual ~MessageSink() = default;
  // turtlebot3_msgs/SensorState, as the real robot fills it (torque on, 12.2 V).
  virtual void SensorState(const std::string& topic, double stamp_s, std::uint32_t seq,
                           std::int32_t left_ticks, std::int32_t right_ticks) = 0;
  // sensor_msgs/JointState of the two wheel joints: positions (rad) and velocities (rad/s).
  virtual void JointState(const std::string& topic, double stamp_s, double left_rad,
                          double right_rad, double left_radps, double right_radps) = 0;
  // nav_msgs/Odometry of 'child' in 'frame'.
  virtual void Odometry(const std::string& topic, double stamp_s, const std::string& frame,
                        const std::string& child, const Pose3& pose, const Twist2& twist) = 0;
  // tf2_msgs/TFMessage; 'latched' for /tf_static.
  virtual void Tf(const std::string& topic, double stamp_s,
                  const std::vector<Transform>& transforms, bool latched) = 0;
  virtual void LaserScan(const std::string& topic, const Scan& scan) = 0;
  // geometry_msgs/Twist (planar: linear.x, angular.z).
  virtual void Twist(const std::string& topic, double stamp_s, double linear_mps,
                     double angular_radps) = 0;
  // rosgraph_msgs/Clock.
  virtual void Clock(const std::string& topic, double stamp_s) = 0;
  // nav_msgs/OccupancyGrid, latched.
  virtual void OccupancyGrid(const std::string& topic, const Grid& grid) = 0;
};

}  // namespace odolab::ros1

#endif  // ODOLAB_TOOLS_ROS_MESSAGES_H_
