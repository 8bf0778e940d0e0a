// `odolab scan`: one LiDAR scan from a base_link pose, as JSON (see README "odolab scan") or a
// short table.
#ifndef ODOLAB_TOOLS_CLI_SCAN_COMMAND_H_
#define ODOLAB_TOOLS_CLI_SCAN_COMMAND_H_

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/base/pose2.h"

namespace odolab::tools {

struct ScanCommandOptions {
  std::string world;
  std::vector<std::string> set;
  std::string robot = "waffle_pi";
  std::string pose;
  std::uint64_t seed = 1;
  bool no_noise = false;
  std::string no_return;
  bool json = false;
};

// One scan and the LiDAR's true pose (base_scan in the world) when beam 0 fired.
struct ScanResult {
  base::LaserScan scan;
  base::Pose2 lidar_pose;
};

// Takes the scan of 'flags' (its pose as a value, not flags.pose's text), as `odolab scan` and
// the Python module's odolab.scan do. Throws base::InputError on bad input.
ScanResult TakeScan(const ScanCommandOptions& flags, const base::Pose2& pose);

// Writes the scan to 'out'. Throws base::InputError on bad input.
void RunScanCommand(const ScanCommandOptions& flags, std::ostream& out);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_CLI_SCAN_COMMAND_H_
