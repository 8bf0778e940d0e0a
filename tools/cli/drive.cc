#include "tools/cli/drive.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "mapper/odometry.h"
#include "sim/simulator.h"
#include "tools/cli/metrics_json.h"
#include "tools/cli/output_set.h"
#include "tools/cli/run_config.h"
#include "tools/cli/scan_json.h"
#include "tools/lab/drive_script.h"
#include "tools/lab/resolve.h"
#include "tools/lab/run_loop.h"

namespace odolab::tools {
namespace {

void WritePoseRow(std::ostream& out, double t, const base::Pose2& pose) {
  char row[128];
  std::snprintf(row, sizeof row, "%.6f,%.9f,%.9f,%.9f\n", t, pose.x_m, pose.y_m, pose.yaw_rad);
  out << row;
}

}  // namespace

void RunDrive(const DriveOptions& options, std::ostream& log) {
  const RunSetup setup =
      LoadRunSetup(options.world, options.robot, options.overrides, options.seed);
  if (options.script.empty()) throw base::InputError("--script", 0, "", "a script is required");
  std::unique_ptr<Controller> controller = LoadDriveScript(ResolveScript(options.script));

  sim::SimOptions sim_options;
  sim_options.dt_s = options.dt_s;
  // The step samples the sensors: one step may not span two encoder samples or two revolutions.
  const double fastest_hz = std::max(
      {setup.robot.encoder.rate_hz, setup.robot.lidar.rate_hz, sim_options.control_rate_hz});
  if (options.dt_s > 1.0 / fastest_hz) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "%g s is longer than one period of the fastest clock (%g Hz: the encoder, "
                  "LiDAR or control loop)",
                  options.dt_s, fastest_hz);
    throw base::InputError("--dt", 0, "", text);
  }
  sim::Simulator sim(setup.world, setup.robot, sim_options, setup.seed);
  mapper::Odometry odometry(NominalOdometry(setup.robot, options.integration), sim.pose());

  const std::filesystem::path out(options.out_dir);
  OutputSet files(out, {"encoders.csv", "truth.csv", "odometry.csv", "scans.jsonl", "summary.json"},
                  options.cancel);
  std::ostream& encoders = files.Stream("encoders.csv");
  std::ostream& truth = files.Stream("truth.csv");
  std::ostream& odometry_file = files.Stream("odometry.csv");
  std::ostream& scans = files.Stream("scans.jsonl");
  encoders << "t_s,left_ticks,right_ticks\n";
  truth << "t_s,x_m,y_m,yaw_rad\n";
  odometry_file << "t_s,x_m,y_m,yaw_rad\n";
  std::int64_t scan_count = 0;

  RunSinks sinks;
  sinks.On<base::EncoderSample>([&](const base::EncoderSample& sample) {
    char row[96];
    std::snprintf(row, sizeof row, "%.6f,%d,%d\n", sample.stamp_s, sample.left_ticks,
                  sample.right_ticks);
    encoders << row;
  });
  sinks.On<OdometrySample>([&](const OdometrySample& sample) {
    WritePoseRow(odometry_file, sample.stamp_s, sample.pose);
  });
  sinks.On<sim::TruthSample>(
      [&](const sim::TruthSample& sample) { WritePoseRow(truth, sample.stamp_s, sample.pose); });
  const sim::Lidar& lidar_model = sim.lidar();
  sinks.On<sim::LidarRevolution>([&](const sim::LidarRevolution& revolution) {
    nlohmann::json line =
        ScanToJson(*revolution.scan, lidar_model.SensorPose(revolution.true_start_pose));
    line["true_base_pose"] = PoseJson(revolution.true_start_pose);
    scans << line.dump() << "\n";
    ++scan_count;
  });
  const RunResult result =
      RunController(sim, *controller, odometry, sinks, options.max_duration_s, options.cancel);

  nlohmann::json summary = {
      {"world", setup.world.name},
      {"robot", setup.robot.name},
      {"seed", setup.seed},
      {"dt_s", options.dt_s},
      {"completed", result.completed},
      {"duration_s", result.duration_s},
      {"start_truth", PoseJson(result.start_truth)},
      {"end_truth", PoseJson(result.end_truth)},
      {"end_odometry", PoseJson(result.end_odometry)},
      {"left_ticks", result.left_ticks},
      {"right_ticks", result.right_ticks},
      {"scans", scan_count},
      {"lidar_mount", PoseJson(setup.robot.lidar.mount)},  // base_scan in base_link
      {"contact_steps", sim.contact_steps()},
      {"incidents", IncidentsJson(result.incidents)},
      {"config",
       RunConfigJson(setup.world, setup.robot, options.overrides, setup.seed, options.dt_s)},
  };
  files.Write("summary.json", summary.dump(2) + "\n");
  files.Commit();
  char line[256];
  std::snprintf(line, sizeof line,
                "drove %.1f s%s: true end (%.3f, %.3f, %.3f), odometry end (%.3f, %.3f, %.3f), "
                "%lld scans\n",
                result.duration_s,
                result.completed         ? ""
                : result.incidents.stuck ? " (stuck)"
                                         : " (--max-duration reached)",
                result.end_truth.x_m, result.end_truth.y_m, result.end_truth.yaw_rad,
                result.end_odometry.x_m, result.end_odometry.y_m, result.end_odometry.yaw_rad,
                static_cast<long long>(scan_count));
  log << line << "wrote " << out.string()
      << "/{encoders.csv,truth.csv,odometry.csv,scans.jsonl,summary.json}\n";
  if (!result.incidents.clean()) log << "warning: " << DescribeIncidents(result.incidents) << "\n";
  if (result.incidents.stuck) {
    throw std::runtime_error("drive: the robot got stuck; " + out.string() +
                             " holds the record up to then");
  }
}

}  // namespace odolab::tools
