// `odolab ros`: the live ROS 1 node that is the robot (tools/ros/live_robot.h, README "ROS 1"):
// the students' nodes, teleop and RViz run against it as against Gazebo.
#ifndef ODOLAB_TOOLS_CLI_ROS_COMMAND_H_
#define ODOLAB_TOOLS_CLI_ROS_COMMAND_H_

#include <ostream>
#include <string>

#include "tools/lab/cancel.h"
#include "tools/ros/live_robot.h"

namespace odolab::tools {

struct RosCommandOptions {
  LiveRobotOptions live;             // live.rate: times real time
  bool as_fast_as_possible = false;  // instead of live.rate
  std::string no_return;             // inf | zero; empty: the preset's
  std::string odom = "firmware";     // /odom: firmware (wheel odometry) or gazebo (the true pose)
  const CancelToken* cancel = nullptr;
};

// Joins the ROS graph at ROS_MASTER_URI and runs the robot until the node is shut down, the
// time limit passes (exit 0) or the token is cancelled (Ctrl-C: throws Cancelled). Throws
// base::InputError on bad input and std::runtime_error without ROS 1 or without a master.
void RunRosCommand(const RosCommandOptions& options, std::ostream& log);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_ROS_COMMAND_H_
