#include "tools/demo.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "sim/lidar.h"
#include "sim/rng.h"
#include "tools/atomic_file.h"
#include "tools/render/top_down.h"
#include "tools/scan_json.h"
#include "tools/scene.h"

namespace odolab::tools {

void RunDemo(const DemoOptions& options, std::ostream& log) {
  const Scene scene = LoadScene(options.world, options.robot);
  std::filesystem::create_directories(options.out_dir);
  const std::filesystem::path out(options.out_dir);

  // The world with the robot at its spawn.
  const RobotOverlay robot{scene.world.spawn, &scene.robot};
  WriteImageAtomically((out / "world.png").string(),
                       RenderTopDown(scene.world, scene.geometry, robot, nullptr, {}));
  log << "wrote " << (out / "world.png").string() << "\n";

  // One LiDAR scan from the spawn.
  const sim::Lidar lidar(scene.robot.lidar, *scene.caster);
  sim::Rng rng(options.seed, "lidar");
  const mapper::LaserScan scan = lidar.Scan(scene.world.spawn, 0.0, rng);
  const mapper::Pose2 sensor = lidar.SensorPose(scene.world.spawn);
  WriteImageAtomically((out / "scan.png").string(),
                       RenderTopDown(scene.world, scene.geometry, robot, &scan, sensor));
  WriteFileAtomically((out / "scan.json").string(), ScanToJson(scan, sensor).dump(1) + "\n");
  log << "wrote " << (out / "scan.png").string() << " and scan.json\n";

  int hits = 0;
  double nearest = INFINITY;
  for (const float range : scan.ranges_m) {
    if (std::isfinite(range) && range >= scan.range_min_m) {
      ++hits;
      nearest = std::min(nearest, static_cast<double>(range));
    }
  }
  std::ostringstream summary;
  summary << "# odolab demo\n\n"
          << "World `" << scene.world.name << "`, robot `" << scene.robot.name << "` at spawn ("
          << scene.world.spawn.x_m << ", " << scene.world.spawn.y_m << ", "
          << scene.world.spawn.yaw_rad << "), seed " << options.seed << ".\n\n"
          << "| quantity | value |\n|---|---|\n"
          << "| beams | " << scan.ranges_m.size() << " |\n"
          << "| beams with a return | " << hits << " |\n"
          << "| nearest return | " << nearest << " m |\n\n"
          << "![world](world.png)\n\n![scan](scan.png)\n";
  WriteFileAtomically((out / "summary.md").string(), summary.str());
  log << "wrote " << (out / "summary.md").string() << ": " << hits << " of " << scan.ranges_m.size()
      << " beams returned\n";
}

}  // namespace odolab::tools
