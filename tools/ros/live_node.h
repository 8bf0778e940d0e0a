// LiveNode: odolab on a running ROS 1 graph (roscpp), as the robot: a MessageSink whose messages
// go to publishers of the same topics, and a LiveInputs that hands over what arrived on
// `cmd_vel` (geometry_msgs/Twist) and `reset` (std_msgs/Empty). Plain values only: live_node.cc
// is one of the two C++17 files with ROS headers (tools/ros/messages.h says why).
#ifndef ODOLAB_TOOLS_ROS_LIVE_NODE_H_
#define ODOLAB_TOOLS_ROS_LIVE_NODE_H_

#include <memory>
#include <string>
#include <vector>

#include "tools/ros/messages.h"

namespace odolab::ros1 {

// What arrived since the last Poll.
struct NodeInputs {
  bool have_command = false;  // a cmd_vel arrived: the latest is below
  double linear_x = 0.0, angular_z = 0.0;
  int resets = 0;  // std_msgs/Empty messages on `reset`
};

// Where the live robot's commands come from.
class LiveInputs {
 public:
  virtual ~LiveInputs() = default;
  virtual NodeInputs Poll() = 0;
  // False once the node was asked to shut down (rosnode kill, the master's shutdown).
  virtual bool ok() const = 0;
};

class LiveNode : public MessageSink, public LiveInputs {
 public:
  // Joins the graph at ROS_MASTER_URI as node 'name' and sets /use_sim_time (odolab publishes
  // /clock, as Gazebo does). Throws std::runtime_error when no master answers.
  explicit LiveNode(const std::string& name);
  ~LiveNode() override;
  LiveNode(const LiveNode&) = delete;
  LiveNode& operator=(const LiveNode&) = delete;

  void SensorState(const std::string& topic, double stamp_s, std::uint32_t seq,
                   std::int32_t left_ticks, std::int32_t right_ticks) override;
  void JointState(const std::string& topic, double stamp_s, double left_rad, double right_rad,
                  double left_radps, double right_radps) override;
  void Odometry(const std::string& topic, double stamp_s, const std::string& frame,
                const std::string& child, const Pose3& pose, const Twist2& twist) override;
  void Tf(const std::string& topic, double stamp_s, const std::vector<Transform>& transforms,
          bool latched) override;
  void LaserScan(const std::string& topic, const Scan& scan) override;
  void Twist(const std::string& topic, double stamp_s, double linear_mps,
             double angular_radps) override;
  void Clock(const std::string& topic, double stamp_s) override;
  void OccupancyGrid(const std::string& topic, const Grid& grid) override;

  NodeInputs Poll() override;
  bool ok() const override;
  // The master's URI, for messages.
  std::string master_uri() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace odolab::ros1

#endif  // ODOLAB_TOOLS_ROS_LIVE_NODE_H_
