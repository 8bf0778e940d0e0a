// `odolab bag`: a drive script's run written as a ROS 1 bag with the real robot's and Gazebo's
// topics (tools/ros/bag_writer.h, README "ROS 1"), for the lab's own ROS nodes.
#ifndef ODOLAB_TOOLS_CLI_BAG_COMMAND_H_
#define ODOLAB_TOOLS_CLI_BAG_COMMAND_H_

#include <ostream>
#include <stdexcept>
#include <string>

#include "tools/lab/drive_record.h"

namespace odolab::tools {

struct BagCommandOptions {
  DriveOptions drive;     // drive.out_dir unused
  std::string out;        // the bag: FILE.bag
  std::string no_return;  // inf (Gazebo's) or zero (the real LDS-01 driver's); empty: the preset's
  double jitter_s = 0.0;
  double drop_rate = 0.0;
  std::string odom = "firmware";  // /odom: firmware (wheel odometry) or gazebo (the true pose)
};

// Whether this odolab was built with the ROS 1 parts.
bool HaveRos();

// The failure of 'what' ("bag", "replay --bag") in an odolab built without them: what to
// install, as a std::runtime_error (exit 1).
std::runtime_error WithoutRos(const std::string& what);

// Records the drive and writes the bag, whole or not at all. Throws base::InputError on bad
// input, std::runtime_error when odolab was built without ROS 1 or the bag cannot be written.
void RunBagCommand(const BagCommandOptions& options, std::ostream& log);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_BAG_COMMAND_H_
