#include "tools/cli/bag_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "tools/cli/output_set.h"
#ifdef ODOLAB_HAVE_ROS
#include "tools/ros/bag_writer.h"
#include "tools/ros/firmware_topics.h"
#endif

namespace odolab::tools {

bool HaveRos() {
#ifdef ODOLAB_HAVE_ROS
  return true;
#else
  return false;
#endif
}

std::runtime_error WithoutRos(const std::string& what) {
  return std::runtime_error(what +
                            ": this odolab was built without ROS 1 (Debian's librosbag-dev, "
                            "libroscpp-dev and the message packages; `bash tools/setup.sh test` "
                            "installs them and builds with them)");
}

void RunBagCommand(const BagCommandOptions& options, std::ostream& log) {
  const std::filesystem::path out(options.out);
  if (out.extension() != ".bag" || out.filename() == ".bag") {
    throw base::InputError("--out", 0, "",
                           "a ROS 1 bag's name ends in .bag, got '" + options.out + "'");
  }
  if (!(options.jitter_s >= 0.0 && options.jitter_s <= 10.0)) {
    throw base::InputError("--jitter", 0, "", "must lie in [0, 10] s");
  }
  if (!(options.drop_rate >= 0.0 && options.drop_rate < 1.0)) {
    throw base::InputError("--drop-rate", 0, "", "must lie in [0, 1)");
  }
#ifndef ODOLAB_HAVE_ROS
  (void)log;
  throw WithoutRos("bag");
#else
  DriveOptions drive = options.drive;
  if (!options.no_return.empty()) drive.overrides.push_back({"lidar.no_return", options.no_return});
  std::filesystem::path dir = out.parent_path();
  if (dir.empty()) dir = ".";
  const std::string name = out.filename().string();
  std::unique_ptr<OutputSet> files;
  const DriveRecord record = RecordDrive(drive, [&] {
    files = std::make_unique<OutputSet>(dir, std::vector<std::string>{name}, drive.cancel);
  });
  const base::OccupancyValues truth = TruthGrid(record.setup.world);
  BagOptions bag;
  bag.jitter_s = options.jitter_s;
  bag.drop_rate = options.drop_rate;
  bag.seed = record.setup.seed;
  bag.odom = options.odom == "gazebo" ? OdomSource::kGazebo : OdomSource::kFirmware;
  const BagSummary summary = WriteBag(record, truth, bag, files->StagePath(name));
  files->Commit();
  char line[256];
  std::snprintf(line, sizeof line,
                "wrote %s: %.1f s, %lld /sensor_state (%lld dropped), %lld /scan, %lld /cmd_vel\n",
                options.out.c_str(), record.result.duration_s,
                static_cast<long long>(summary.sensor_states),
                static_cast<long long>(summary.dropped), static_cast<long long>(summary.scans),
                static_cast<long long>(summary.commands));
  log << line;
  if (!record.result.incidents.clean()) {
    log << "warning: " << DescribeIncidents(record.result.incidents) << "\n";
  }
#endif
}

}  // namespace odolab::tools
