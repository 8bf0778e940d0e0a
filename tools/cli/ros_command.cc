#include "tools/cli/ros_command.h"

#include <cstdio>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "tools/cli/bag_command.h"
#ifdef ODOLAB_HAVE_ROS
#include "tools/ros/live_node.h"
#include "tools/ros/live_robot.h"
#endif

namespace odolab::tools {
namespace {

[[maybe_unused]] std::string FormatRate(double rate) {
  char text[48];
  std::snprintf(text, sizeof text, "%gx real time", rate);
  return text;
}

}  // namespace

void RunRosCommand(const RosCommandOptions& options, std::ostream& log) {
  if (!(options.jitter_s >= 0.0 && options.jitter_s <= 10.0)) {
    throw base::InputError("--jitter", 0, "", "must lie in [0, 10] s");
  }
  if (!(options.drop_rate >= 0.0 && options.drop_rate < 1.0)) {
    throw base::InputError("--drop-rate", 0, "", "must lie in [0, 1)");
  }
  // The inputs are checked before anything else: a bad world needs no master (nor ROS).
  std::vector<Override> overrides = options.overrides;
  if (!options.no_return.empty()) overrides.push_back({"lidar.no_return", options.no_return});
  (void)LoadRunSetup(options.world, options.robot, overrides, options.seed);
#ifndef ODOLAB_HAVE_ROS
  (void)log;
  throw WithoutRos("ros");
#else
  LiveRobotOptions live;
  live.world = options.world;
  live.robot = options.robot;
  live.seed = options.seed;
  live.overrides = overrides;
  live.dt_s = options.dt_s;
  live.rate = options.as_fast_as_possible ? 0.0 : options.rate;
  live.max_duration_s = options.max_duration_s;
  live.timing.jitter_s = options.jitter_s;
  live.timing.drop_rate = options.drop_rate;
  live.odom = options.odom == "gazebo" ? OdomSource::kGazebo : OdomSource::kFirmware;
  ros1::LiveNode node("odolab");
  log << "odolab ros: the robot in " << options.world << " on " << node.master_uri() << " at "
      << (options.as_fast_as_possible ? std::string("full speed") : FormatRate(options.rate))
      << " (Ctrl-C stops it)\n";
  RunLiveRobot(live, node, node, options.cancel, log);
#endif
}

}  // namespace odolab::tools
