#include "tools/cli/demo.h"

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <sstream>

#include "mapper/base/map_io.h"
#include "sim/lidar.h"
#include "sim/rng.h"
#include "tools/cli/calibrate.h"
#include "tools/cli/metrics_json.h"
#include "tools/cli/output_set.h"
#include "tools/cli/run_config.h"
#include "tools/cli/scan_json.h"
#include "tools/lab/calibration/experiments.h"
#include "tools/lab/mapping_run.h"
#include "tools/lab/pose_estimator.h"
#include "tools/lab/resolve.h"
#include "tools/lab/run_setup.h"
#include "tools/lab/scenario.h"
#include "tools/render/map_figures.h"
#include "tools/render/top_down.h"

namespace odolab::tools {
namespace {

void WriteMapPicture(OutputSet& files, const std::string& name, const base::OccupancyValues& map,
                     const std::string& title) {
  files.WriteImage(name, MapFigure(map, title));
}

// The demo's files, committed together when the demo has finished.
const std::vector<std::string> kDemoOutputs = {"world.png",
                                               "scan.png",
                                               "scan.json",
                                               "calibration.json",
                                               "ground_truth.png",
                                               "map_true_poses.png",
                                               "map_odometry.png",
                                               "map_odometry_slippery.png",
                                               "map_ekf_slippery.png",
                                               "map_scan_matching_slippery.png",
                                               "map_ekf_scan_matching_slippery.png",
                                               "maps.json",
                                               "summary.md"};

// The demo's picture of an estimator's map on the slippery floor.
std::string SlipperyPicture(MapPoses source) {
  std::string name = MapPosesName(source);
  if (source == MapPoses::kEkfScanMatching) name = "ekf_scan_matching";
  return "map_" + name + "_slippery.png";
}

std::string Percent(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.3f %%", 100 * v);
  return text;
}

std::string Fixed(double v, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

// The shortest exact-enough form: "33" for 33.0, "32.9" for 32.9.
std::string Shortest(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

void RunDemo(const DemoOptions& options, std::ostream& log) {
  const std::shared_ptr<const sim::Model> model = LoadModel(options.world, options.robot);
  const sim::Model& scene = *model;
  const std::filesystem::path out(options.out_dir);
  OutputSet files(out, kDemoOutputs, options.cancel);

  // The world with the robot at its spawn.
  const RobotOverlay robot{scene.world.spawn, &scene.robot};
  files.WriteImage("world.png", RenderTopDown(scene.world, scene.geometry, robot, nullptr, {}));

  // One LiDAR scan from the spawn.
  const sim::Lidar lidar(scene.robot.lidar, *scene.ray_caster);
  sim::Rng rng(options.seed, "lidar");
  const base::LaserScan scan = lidar.Scan(scene.world.spawn, 0.0, rng);
  const base::Pose2 sensor = lidar.SensorPose(scene.world.spawn);
  files.WriteImage("scan.png", RenderTopDown(scene.world, scene.geometry, robot, &scan, sensor));
  files.Write("scan.json", ScanToJson(scan, sensor).dump(1) + "\n");

  int hits = 0;
  double nearest = INFINITY;
  for (const float range : scan.ranges_m) {
    if (base::IsReturn(range, scan)) {
      ++hits;
      nearest = std::min(nearest, static_cast<double>(range));
    }
  }

  // The calibration experiments, a few trials each, on the calibration hall: typed results,
  // turned into JSON only for calibration.json.
  constexpr int kTrials = 5;
  const RunSetup hall = LoadRunSetup("calibration_hall", options.robot, {}, options.seed);
  const RadiusExperimentOptions radius_options;
  log << "radius: " << kTrials << " trials of " << radius_options.distance_m << " m on "
      << hall.world.name << "\n";
  const RadiusResult radius = RunRadiusExperiment(hall.world, hall.robot, radius_options, kTrials,
                                                  hall.seed, 0, options.cancel);
  const SeparationExperimentOptions separation_options;
  log << "separation: " << kTrials << " trials of " << separation_options.turns << " turns on "
      << hall.world.name << "\n";
  const SeparationResult separation = RunSeparationExperiment(
      hall.world, hall.robot, separation_options, kTrials, hall.seed, 0, options.cancel);
  const RunSetup ice_hall = LoadRunSetup("calibration_hall", options.robot,
                                         {ParseOverride("floor.mu=0.05")}, options.seed);
  RadiusExperimentOptions ice_options;
  ice_options.acceleration_mps2 = 1.0;
  log << "radius: " << kTrials << " trials of " << ice_options.distance_m << " m on "
      << ice_hall.world.name << "\n";
  const RadiusResult ice = RunRadiusExperiment(ice_hall.world, ice_hall.robot, ice_options, kTrials,
                                               ice_hall.seed, 0, options.cancel);
  files.Write("calibration.json",
              nlohmann::json{{"radius", RadiusJson(radius, kTrials, hall.seed)},
                             {"separation", SeparationJson(separation, kTrials, hall.seed)},
                             {"radius_on_ice", RadiusJson(ice, kTrials, ice_hall.seed)}}
                      .dump(2) +
                  "\n");

  // Mapping: the lanes of turtlebot3_world, scans at the odometry and at the true poses.
  MappingRunOptions mapping;
  mapping.world = options.world;
  mapping.robot = options.robot;
  mapping.script = (std::filesystem::path(WorldsDir()) / "scripts" / "lab_loop.yaml").string();
  mapping.seed = options.seed;
  mapping.cancel = options.cancel;
  const MappingRunResult tile = RunMapping(mapping);
  MappingRunOptions slippery_options = mapping;
  // Gazebo's Lab III model: mu 0.1 on the wheels and on its sliding caster blocks.
  slippery_options.overrides = {ParseOverride("floor.mu=0.1"),
                                ParseOverride("robot.caster_type=sliding")};
  // The drift corrected: the slippery scenario's estimators (the EKF's with the world's
  // beacons, when it has them) and its beliefs about the wheels and the beacons.
  slippery_options.estimator = LoadScenario("slippery").run.estimator;
  if (!scene.world.beacons.anchors.empty()) slippery_options.estimators.push_back(MapPoses::kEkf);
  slippery_options.estimators.push_back(MapPoses::kScanMatching);
  if (!scene.world.beacons.anchors.empty()) {
    slippery_options.estimators.push_back(MapPoses::kEkfScanMatching);
  }
  const MappingRunResult slippery = RunMapping(slippery_options);
  for (const auto& [name, run] : {std::pair{"tile", &tile}, std::pair{"mu 0.1", &slippery}}) {
    if (!run->incidents.clean()) {
      log << "mapping on " << name << ": " << DescribeIncidents(run->incidents) << "\n";
    }
  }
  WriteMapPicture(files, "ground_truth.png", tile.truth,
                  tile.model->world.name + ": the ground truth");
  WriteMapPicture(files, "map_true_poses.png", tile.map_truth,
                  "The lab loop mapped at the true poses");
  WriteMapPicture(files, "map_odometry.png", tile.map_odometry,
                  "The lab loop mapped at the odometry poses (tile, mu 0.8)");
  WriteMapPicture(files, "map_odometry_slippery.png", slippery.map_odometry,
                  "The lab loop mapped at the odometry poses (Gazebo's mu 0.1)");
  nlohmann::json corrected = nlohmann::json::object();
  for (const EstimatedMap& e : slippery.estimated) {
    WriteMapPicture(files, SlipperyPicture(e.source), e.map,
                    std::string("The lab loop mapped at the ") + MapPosesName(e.source) +
                        " poses (Gazebo's mu 0.1)");
    nlohmann::json j = MetricsJson(e.metrics);
    j["trajectory"] = TrajectoryJson(e.trajectory);
    if (e.consistency) j["nees_in_bounds"] = e.consistency->in_bounds;
    corrected[MapPosesName(e.source)] = j;
  }
  files.Write("maps.json",
              nlohmann::json{{"odolab_version", OdolabVersion()},
                             {"config", RunConfigJson(tile.model->world, tile.model->robot, {},
                                                      tile.seed, tile.dt_s)},
                             {"tile",
                              {{"truth_poses", MetricsJson(tile.metrics_truth)},
                               {"odometry_poses", MetricsJson(tile.metrics_odometry)},
                               {"trajectory", TrajectoryJson(tile.trajectory)},
                               {"incidents", IncidentsJson(tile.incidents)}}},
                             {"slippery_mu_0.1",
                              {{"overrides", {"floor.mu=0.1", "robot.caster_type=sliding"}},
                               {"odometry_poses", MetricsJson(slippery.metrics_odometry)},
                               {"corrected_poses", corrected},
                               {"incidents", IncidentsJson(slippery.incidents)},
                               {"trajectory", TrajectoryJson(slippery.trajectory)}}}}
                      .dump(2) +
                  "\n");

  std::ostringstream summary;
  summary
      << "# odolab demo\n\n"
      << "The ROB521 Lab III on the simulated Waffle Pi (seed " << options.seed << ").\n\n"
      << "## 1. Calibration (calibration_hall, " << kTrials << " trials each)\n\n"
      << "| experiment | estimate | truth | bias | error source it shows |\n|---|---|---|---|---|\n"
      << "| radius, 10 m on tile | " << Fixed(1000 * radius.estimate.mean, 4) << " mm | "
      << Shortest(1000 * radius.truth_mean_radius_m) << " mm | " << Percent(radius.relative_bias)
      << " | tyre creep (a slip ratio) pulling the ball casters, and the loaded tyres' smaller "
         "rolling radius: encoders over-count, r low |\n"
      << "| radius, 10 m on ice (mu 0.05), 1 m/s^2 | " << Fixed(1000 * ice.estimate.mean, 4)
      << " mm | " << Shortest(1000 * ice.truth_mean_radius_m) << " mm | "
      << Percent(ice.relative_bias) << " | wheel slip: r low |\n"
      << "| separation, 10 turns, laser pointer | " << Fixed(1000 * separation.estimate.mean, 3)
      << " mm (half-track " << Fixed(1000 * separation.half_track.mean, 3) << " mm) | "
      << Shortest(1000 * separation.truth_separation_m) << " mm | "
      << Percent(separation.relative_bias)
      << " | the casters' resistance in turns: the wheels turn more than the chassis, b high |\n\n"
      << "Expected ticks per wheel: " << Fixed(radius.expected_ticks_per_wheel, 0) << " for the "
      << Fixed(radius_options.distance_m, 0) << " m run, "
      << Fixed(separation.expected_ticks_per_wheel, 0) << " for the " << separation_options.turns
      << " turns.\n\n"
      << "## 2. Mapping (turtlebot3_world lanes, " << tile.scans
      << " scans, default preset, 5 cm)\n\n"
      << "| scans placed at | floor | occupied F1 (1 cell) | chamfer | odometry ATE | final error "
         "|\n"
      << "|---|---|---|---|---|---|\n"
      << "| true poses | tile, mu 0.8 | " << Fixed(tile.metrics_truth.occupied_tol1.f1, 3) << " | "
      << Fixed(100 * tile.metrics_truth.chamfer_m, 1) << " cm | - | - |\n"
      << "| odometry poses | tile, mu 0.8 | " << Fixed(tile.metrics_odometry.occupied_tol1.f1, 3)
      << " | " << Fixed(100 * tile.metrics_odometry.chamfer_m, 1) << " cm | "
      << Fixed(100 * tile.trajectory.ate_rmse_m, 1) << " cm | "
      << Fixed(100 * tile.trajectory.final_position_error_m, 1) << " cm |\n"
      << "| odometry poses | Gazebo's mu 0.1, sliding casters | "
      << Fixed(slippery.metrics_odometry.occupied_tol1.f1, 3) << " | "
      << Fixed(100 * slippery.metrics_odometry.chamfer_m, 1) << " cm | "
      << Fixed(100 * slippery.trajectory.ate_rmse_m, 1) << " cm | "
      << Fixed(100 * slippery.trajectory.final_position_error_m, 1) << " cm |\n\n"
      << "Odometry drift (tyre creep, the contact patches' wander, caster resistance in turns) "
         "moves the walls of the odometry map; on Gazebo's slippery floor the drift and the damage "
         "grow.\n\n"
      << "| truth | true poses | odometry | odometry, mu 0.1 |\n|---|---|---|---|\n"
      << "| ![](ground_truth.png) | ![](map_true_poses.png) | ![](map_odometry.png) | "
         "![](map_odometry_slippery.png) |\n\n"
      << "## 3. Correcting the drift (the same run on mu 0.1)\n\n"
      << "Each estimator places the same scans: the EKF fuses the odometry"
      << (slippery_options.estimator.gyro_heading ? " (its distance, with the IMU gyro's heading)"
                                                  : "")
      << " with the world's " << scene.world.beacons.anchors.size()
      << " range beacons (UWB; non-line-of-sight ranges read long"
      << (slippery_options.estimator.ekf.ranges == mapper::RangeModel::kUpperBound
              ? ", so each range is read as an upper bound on the distance"
              : "")
      << "), the scan matcher matches each scan against its own map so far, and the fused "
         "filter does both.\n\n"
      << "| scans placed at | occupied F1 (1 cell) | chamfer | ATE | final error | NEES in its "
         "95 % bounds |\n|---|---|---|---|---|---|\n"
      << "| odometry | " << Fixed(slippery.metrics_odometry.occupied_tol1.f1, 3) << " | "
      << Fixed(100 * slippery.metrics_odometry.chamfer_m, 1) << " cm | "
      << Fixed(100 * slippery.trajectory.ate_rmse_m, 1) << " cm | "
      << Fixed(100 * slippery.trajectory.final_position_error_m, 1) << " cm | - |\n";
  for (const EstimatedMap& e : slippery.estimated) {
    summary << "| " << MapPosesName(e.source) << " | " << Fixed(e.metrics.occupied_tol1.f1, 3)
            << " | " << Fixed(100 * e.metrics.chamfer_m, 1) << " cm | "
            << Fixed(100 * e.trajectory.ate_rmse_m, 1) << " cm | "
            << Fixed(100 * e.trajectory.final_position_error_m, 1) << " cm | "
            << (e.consistency ? Fixed(100 * e.consistency->in_bounds, 0) + " % of steps"
                              : std::string("-"))
            << " |\n";
  }
  summary << "\n| odometry |";
  for (const EstimatedMap& e : slippery.estimated) summary << " " << MapPosesName(e.source) << " |";
  summary << "\n|---|";
  for (std::size_t i = 0; i < slippery.estimated.size(); ++i) summary << "---|";
  summary << "\n| ![](map_odometry_slippery.png) |";
  for (const EstimatedMap& e : slippery.estimated) {
    summary << " ![](" << SlipperyPicture(e.source) << ") |";
  }
  summary << "\n\n## 4. The world and one scan\n\n"
          << "World `" << scene.world.name << "`, robot `" << scene.robot.name << "` at spawn ("
          << scene.world.spawn.x_m << ", " << scene.world.spawn.y_m << ", "
          << scene.world.spawn.yaw_rad << "): " << hits << " of " << scan.ranges_m.size()
          << " beams returned, the nearest at " << nearest
          << " m.\n\n![world](world.png) ![scan](scan.png)\n";
  files.Write("summary.md", summary.str());
  files.Commit();
  log << "wrote " << out.string() << "/{world.png,scan.png,scan.json,calibration.json,"
      << "ground_truth.png,map_true_poses.png,map_odometry.png,map_odometry_slippery.png,";
  for (const EstimatedMap& e : slippery.estimated) log << SlipperyPicture(e.source) << ",";
  log << "maps.json,summary.md}\n";
}

}  // namespace odolab::tools
