// RunLiveRobot: odolab as the robot on a ROS 1 graph (`odolab ros`, README "ROS 1"). The
// simulated TurtleBot3 drives with the latest cmd_vel (the firmware's 30 Hz control loop latches
// it; the last one stays, as in Gazebo), zeroes its counters and odometry on `reset`, and
// publishes what the firmware, the LiDAR driver and Gazebo publish (FirmwareTopics; /scan,
// /ground_truth/odom, the latched /tf_static and /map_truth) stamped in simulated time, with
// /clock at 100 Hz, paced at 'rate' times real time or as fast as it can.
#ifndef ODOLAB_TOOLS_ROS_LIVE_ROBOT_H_
#define ODOLAB_TOOLS_ROS_LIVE_ROBOT_H_

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "tools/lab/cancel.h"
#include "tools/lab/run_setup.h"
#include "tools/ros/firmware_topics.h"
#include "tools/ros/live_node.h"
#include "tools/ros/messages.h"

namespace odolab::tools {

struct LiveRobotOptions {
  std::string world;
  std::string robot = "waffle_pi";
  std::uint64_t seed = 1;
  std::vector<Override> overrides;
  double dt_s = 0.005;
  double rate = 1.0;             // simulated s per wall-clock s; 0: as fast as possible
  double max_duration_s = 0.0;   // stop after this many simulated s; 0: run until stopped
  FirmwareTiming timing;         // timing.seed is set from the run's seed
  double clock_rate_hz = 100.0;  // /clock
  // /odom: the firmware's (reset zeroes it) or Gazebo's (the true pose; reset leaves it, as
  // Gazebo has no reset).
  OdomSource odom = OdomSource::kFirmware;
};

struct LiveRobotSummary {
  double duration_s = 0.0;  // simulated
  std::int64_t sensor_states = 0, dropped = 0, scans = 0;
  std::int64_t commands = 0, resets = 0;  // received
  std::int64_t contact_steps = 0;
};

// Loads the world and robot (throws base::InputError on bad input) and runs until 'inputs' is
// no longer ok, 'max_duration_s' has passed or 'cancel' is cancelled (then throws Cancelled,
// after logging the summary). 'ready' is called once the inputs are loaded and checked.
LiveRobotSummary RunLiveRobot(const LiveRobotOptions& options, ros1::MessageSink& sink,
                              ros1::LiveInputs& inputs, const CancelToken* cancel,
                              std::ostream& log);

// One line a person reads: "ran 12.00 simulated s: 360 /sensor_state, 60 /scan; received 41
// cmd_vel, 1 reset".
std::string DescribeLiveRun(const LiveRobotSummary& summary);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_ROS_LIVE_ROBOT_H_
