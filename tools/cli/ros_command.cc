#include "tools/cli/ros_command.h"

#include <cstdio>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "tools/cli/bag_command.h"
#include "tools/ros/live_node.h"

namespace odolab::tools {
namespace {

[[maybe_unused]] std::string FormatRate(double rate) {
  char text[48];
  std::snprintf(text, sizeof text, "%gx real time", rate);
  return text;
}

}  // namespace

void RunRosCommand(const RosCommandOptions& options, std::ostream& log) {
  LiveRobotOptions live = options.live;
  if (!(live.timing.jitter_s >= 0.0 && live.timing.jitter_s <= 10.0)) {
    throw base::InputError("--jitter", 0, "", "must lie in [0, 10] s");
  }
  if (!(live.timing.drop_rate >= 0.0 && live.timing.drop_rate < 1.0)) {
    throw base::InputError("--drop-rate", 0, "", "must lie in [0, 1)");
  }
  if (!options.no_return.empty()) live.overrides.push_back({"lidar.no_return", options.no_return});
  if (options.as_fast_as_possible) live.rate = 0.0;
  live.odom = options.odom == "gazebo" ? OdomSource::kGazebo : OdomSource::kFirmware;
  // The inputs are checked before anything else: a bad world needs no master (nor ROS).
  (void)LoadRunSetup(live.world, live.robot, live.overrides, live.seed);
#ifndef ODOLAB_HAVE_ROS
  (void)log;
  throw WithoutRos("ros");
#else
  ros1::LiveNode node("odolab");
  log << "odolab ros: the robot in " << live.world << " on " << node.master_uri() << " at "
      << (options.as_fast_as_possible ? std::string("full speed") : FormatRate(live.rate))
      << " (Ctrl-C stops it)\n";
  RunLiveRobot(live, node, node, options.cancel, log);
#endif
}

}  // namespace odolab::tools
