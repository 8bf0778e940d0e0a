#include "tools/cli/render_command.h"

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "mapper/base/input_error.h"
#include "mapper/base/map_io.h"
#include "sim/ground_truth_raster.h"
#include "sim/lidar.h"
#include "sim/rng.h"
#include "sim/simulator.h"
#include "tools/cli/flags.h"
#include "tools/cli/output_set.h"
#include "tools/lab/run_setup.h"
#include "tools/render/perspective.h"
#include "tools/render/raster_image.h"
#include "tools/render/top_down.h"

namespace odolab::tools {

void RunRenderCommand(const RenderCommandOptions& flags, std::ostream& log) {
  const std::filesystem::path out(flags.out);
  OutputSet::RequireReplaceable(out, "--out");
  const std::string extension = out.extension().string();
  if (flags.truth_resolution > 0.0 && (extension == ".pgm" || extension == ".yaml")) {
    throw base::InputError("--out", 0, "",
                           "with --truth give the picture's name (.png): the map_server .pgm "
                           "and .yaml are written beside it");
  }
  if (out.filename().empty() || extension.empty() || !cv::haveImageWriter(flags.out)) {
    throw base::InputError(
        "--out", 0, "",
        "'" + flags.out + "': give an image file name ending in .png (or .jpg, .bmp, .pgm)");
  }
  const std::shared_ptr<const sim::Model> model = LoadModel(flags.world, flags.robot);
  const sim::Model& scene = *model;
  if (flags.truth_resolution > 0.0) {
    const base::Pose2& spawn = scene.world.spawn;
    const double cells = sim::RasterCellCount(scene.geometry, flags.truth_resolution);
    if (cells > sim::kMaxRasterCells) {
      throw base::InputError("--truth", 0, "",
                             std::to_string(static_cast<long long>(cells)) +
                                 " cells over this world; at most 25 M (use coarser cells)");
    }
    const sim::GroundTruthRaster raster =
        sim::RasterizeWorld(scene.geometry, flags.truth_resolution, {spawn.x_m, spawn.y_m});
    // Beside the picture, the same raster as a ROS map_server map (trinary PGM + YAML with its
    // origin and resolution), so a student's map can be overlaid or scored without guessing.
    const base::OccupancyValues values = sim::RasterValues(raster);
    const std::filesystem::path pgm = std::filesystem::path(out).replace_extension(".pgm");
    const std::filesystem::path yaml = std::filesystem::path(out).replace_extension(".yaml");
    OutputSet files(out.parent_path(),
                    {out.filename().string(), pgm.filename().string(), yaml.filename().string()},
                    flags.cancel);
    files.Write(pgm.filename().string(), base::EncodeMapServerPgm(values));
    files.Write(yaml.filename().string(), base::MapServerYaml(values, pgm.filename().string()));
    files.WriteImage(out.filename().string(), RasterImage(raster));
    files.Commit();
    log << "wrote " << flags.out << " (" << raster.width << " x " << raster.height << " cells of "
        << flags.truth_resolution << " m) and the map_server " << yaml.string() << " + "
        << pgm.filename().string() << "\n";
    return;
  }
  const base::Pose2 pose = flags.pose.empty() ? scene.world.spawn : ParsePose(flags.pose, "--pose");
  if (flags.pose.empty()) {
    sim::RequireFreeStart(scene, pose, false);
  } else if (const std::optional<sim::Vec2> at = sim::FootprintOverlap(scene, pose)) {
    throw base::InputError("--pose", 0, "", sim::DescribeOverlap(pose, *at));
  }
  OutputSet files(out.parent_path(), {out.filename().string()}, flags.cancel);
  TopDownOptions options;
  options.pixels_per_m = flags.pixels_per_m;
  std::optional<base::LaserScan> scan;
  const sim::Lidar lidar(scene.robot.lidar, *scene.ray_caster);
  if (flags.scan) {
    sim::Rng rng(flags.seed, "lidar");
    scan = lidar.Scan(pose, 0.0, rng);
  }
  if (flags.three_d) {
    const cv::Mat image = RenderOverview(scene.geometry, RobotOverlay{pose, &scene.robot},
                                         scan ? &*scan : nullptr, lidar.SensorPose(pose));
    files.WriteImage(out.filename().string(), image);
    files.Commit();
    log << "wrote " << flags.out << " (" << image.cols << " x " << image.rows << " px, OSMesa)\n";
    return;
  }
  const cv::Mat image = RenderTopDown(scene.world, scene.geometry, RobotOverlay{pose, &scene.robot},
                                      scan ? &*scan : nullptr, lidar.SensorPose(pose), options);
  files.WriteImage(out.filename().string(), image);
  files.Commit();
  log << "wrote " << flags.out << " (" << image.cols << " x " << image.rows << " px)\n";
}

}  // namespace odolab::tools
