#include "tools/cli/scan_command.h"

#include <cmath>
#include <cstdio>

#include "mapper/base/input_error.h"
#include "sim/lidar.h"
#include "sim/rng.h"
#include "sim/simulator.h"
#include "tools/cli/flags.h"
#include "tools/cli/scan_json.h"
#include "tools/lab/run_setup.h"

namespace odolab::tools {

ScanResult TakeScan(const ScanCommandOptions& flags, const base::Pose2& pose) {
  // --no-noise and --no-return are overrides of the preset's lidar section, after --set's.
  std::vector<Override> overrides = ParseOverrides(flags.set);
  if (flags.no_noise) overrides.push_back({"lidar.noise", "none"});
  if (!flags.no_return.empty()) overrides.push_back({"lidar.no_return", flags.no_return});
  const std::shared_ptr<const sim::Model> model = LoadModel(flags.world, flags.robot, overrides);
  if (const std::optional<sim::Vec2> at = sim::FootprintOverlap(*model, pose)) {
    throw base::InputError("--pose", 0, "", sim::DescribeOverlap(pose, *at));
  }
  const sim::Lidar lidar(model->robot.lidar, *model->ray_caster);
  sim::Rng rng(flags.seed, "lidar");
  return {lidar.Scan(pose, 0.0, rng), lidar.SensorPose(pose)};
}

void RunScanCommand(const ScanCommandOptions& flags, std::ostream& out) {
  const ScanResult taken = TakeScan(flags, ParsePose(flags.pose, "--pose"));
  const base::LaserScan& scan = taken.scan;
  const base::Pose2& sensor = taken.lidar_pose;
  if (flags.json) {
    out << ScanToJson(scan, sensor).dump() << "\n";
    return;
  }
  int hits = 0;
  for (const float r : scan.ranges_m) hits += base::IsReturn(r, scan);
  char line[160];
  std::snprintf(line, sizeof line,
                "scan of %zu beams from LiDAR pose (%.4f, %.4f, %.4f): %d returns\n",
                scan.ranges_m.size(), sensor.x_m, sensor.y_m, sensor.yaw_rad, hits);
  out << line;
  for (std::size_t i = 0; i < scan.ranges_m.size(); i += 30) {
    std::snprintf(
        line, sizeof line, "  beam %3zu  %7.2f deg  %s\n", i,
        i * scan.angle_increment_rad * 180.0 / M_PI,
        std::isfinite(scan.ranges_m[i]) ? std::to_string(scan.ranges_m[i]).c_str() : "no return");
    out << line;
  }
}

}  // namespace odolab::tools
