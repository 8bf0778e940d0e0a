#include "tools/cli/map_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "mapper/base/map_io.h"
#include "tools/cli/metrics_json.h"
#include "tools/cli/output_set.h"
#include "tools/cli/recording_files.h"
#include "tools/cli/run_config.h"
#include "tools/lab/scenario.h"
#include "tools/render/map_figures.h"
#include "tools/render/map_video.h"
#include "tools/render/perspective.h"

namespace odolab::tools {
namespace {

void WriteMap(OutputSet& files, const std::string& stem, const base::OccupancyValues& map) {
  files.Write(stem + ".pgm", base::EncodeMapServerPgm(map));
  files.Write(stem + ".yaml", base::MapServerYaml(map, stem + ".pgm"));
  files.WriteImage(stem + ".png", MapImage(map));
}

// Every file `map` may write: the ones a run does not write are removed on commit, so a
// map.mp4 or map_true_poses.* of an earlier run in the folder cannot pass for this run's.
const std::vector<std::string> kMapOutputs = {"map.pgm",
                                              "map.yaml",
                                              "map.png",
                                              "map_true_poses.pgm",
                                              "map_true_poses.yaml",
                                              "map_true_poses.png",
                                              "ground_truth.png",
                                              "compare.png",
                                              "trajectory.png",
                                              "metrics.json",
                                              "map.mp4",
                                              "view.png"};

}  // namespace

nlohmann::json RunMapCommand(const MapCommandOptions& options, std::ostream& log) {
  const bool from_recording = !options.from.empty();
  if (from_recording == !options.scenario.empty()) {
    throw base::InputError("--scenario", 0, "", "give exactly one of --scenario and --from");
  }
  if (from_recording && options.video) {
    throw base::InputError("--video", 0, "", "is for a scenario's run, not --from");
  }
  Recording recording;
  Scenario scenario = from_recording ? ReadRecordingFolder(options.from, options.world, recording)
                                     : LoadScenario(options.scenario);
  for (const Override& o : options.overrides) {
    if (IsMapperKey(o.key)) {
      ApplyMapperOverride(scenario, o);
    } else {
      scenario.run.overrides.push_back(o);
    }
  }
  if (options.seed) scenario.run.seed = *options.seed;
  if (options.integration) scenario.run.integration = *options.integration;
  scenario.run.cancel = options.cancel;
  const std::string source = !options.pose_source.empty()                 ? options.pose_source
                             : scenario.pose_source == PoseSource::kTruth ? "truth"
                                                                          : "odometry";
  if (source != "odometry" && source != "truth" && source != "both") {
    throw base::InputError("--pose-source", 0, "", "must be odometry, truth or both");
  }
  OutputSet files(options.out_dir, kMapOutputs, options.cancel);
  const std::string video_path = options.video ? files.StagePath("map.mp4") : std::string();
  std::unique_ptr<MapVideo> video;
  scenario.run.on_scan = [&](const MappingProgress& progress) {
    if (options.video) {
      if (!video) {
        video = std::make_unique<MapVideo>(video_path, progress.odometry_map->width(),
                                           progress.odometry_map->height());
      }
      video->AddFrame(progress.odometry_map->ToValues());
    }
    if (options.progress && progress.scans % 10 == 0) {
      std::ostringstream line;  // its own stream: the log's format flags stay as they were
      line << "\r  simulated " << std::fixed << std::setprecision(1) << progress.stamp_s << " s, "
           << progress.scans << " scans";
      log << line.str() << std::flush;
    }
  };
  log << "mapping " << scenario.source << " (" << scenario.run.preset << " preset, "
      << scenario.run.resolution_m << " m cells)\n";
  const MappingRunResult run =
      from_recording ? MapRecording(recording, scenario.run) : RunMapping(scenario.run);
  if (options.progress) log << "\n";
  if (options.video && !video) {  // no scan: a video of no frames, as the run had none
    video = std::make_unique<MapVideo>(video_path, run.truth.width, run.truth.height);
  }
  if (video) video->Finish(files.Path("map.mp4").string());
  if (options.render_3d) {
    const sim::Model& model = *run.model;
    const base::Pose2 sensor = run.last_scan_pose.Compose(model.robot.lidar.mount);
    files.WriteImage("view.png",
                     RenderOverview(model.geometry, RobotOverlay{run.last_scan_pose, &model.robot},
                                    run.last_scan ? &*run.last_scan : nullptr, sensor));
  }

  const std::filesystem::path out(options.out_dir);
  const bool truth_only = source == "truth";
  const base::OccupancyValues& map = truth_only ? run.map_truth : run.map_odometry;
  WriteMap(files, "map", map);
  if (source == "both") WriteMap(files, "map_true_poses", run.map_truth);
  files.WriteImage("ground_truth.png", MapImage(run.truth));
  const std::string name = std::filesystem::path(scenario.source).filename().stem().string();
  const std::string poses = truth_only ? "true poses" : "odometry poses";
  files.WriteImage("compare.png",
                   CompareFigure(map, run.truth, run.observable,
                                 name + ": the map at the " + poses + " against the truth"));
  files.WriteImage("trajectory.png", TrajectoryFigure(run.truth, run.truth_path, run.odometry_path,
                                                      name + ": the true and the odometry paths"));
  nlohmann::json metrics = MetricsJson(truth_only ? run.metrics_truth : run.metrics_odometry);
  metrics["pose_source"] = truth_only ? "truth" : "odometry";
  metrics["trajectory"] = TrajectoryJson(run.trajectory);
  metrics["scans"] = run.scans;
  metrics["duration_s"] = run.duration_s;
  metrics["scenario"] = scenario.source;
  metrics["completed"] = run.completed;
  std::vector<Override> all_overrides = scenario.run.overrides;
  all_overrides.insert(all_overrides.end(), scenario.mapper_overrides.begin(),
                       scenario.mapper_overrides.end());
  metrics["config"] =
      RunConfigJson(run.model->world, run.model->robot, all_overrides, run.seed, run.dt_s);
  metrics["mapper"] = {
      {"preset", scenario.run.preset},
      {"resolution_m", scenario.run.resolution_m},
      {"obstacle_side",
       scenario.run.obstacle_side == mapper::ObstacleSide::kPastHit ? "past_hit" : "before_hit"},
      {"deskew", scenario.run.deskew}};
  metrics["incidents"] = IncidentsJson(run.incidents);
  if (source == "both") metrics["truth_poses"] = MetricsJson(run.metrics_truth);
  files.Write("metrics.json", metrics.dump(2) + "\n");
  files.Commit();
  log << "mapped " << run.scans << " scans over " << run.duration_s << " s: occupied F1 (1 cell) "
      << metrics["occupied_tol1"]["f1"].get<double>() << ", odometry ATE "
      << run.trajectory.ate_rmse_m << " m\nwrote " << out.string()
      << "/{map.pgm,map.yaml,map.png,ground_truth.png,compare.png,trajectory.png,metrics.json"
      << (options.video ? ",map.mp4" : "") << (options.render_3d ? ",view.png}\n" : "}\n");
  if (!run.incidents.clean()) log << "warning: " << DescribeIncidents(run.incidents) << "\n";
  if (!run.completed) {
    throw std::runtime_error("map: the script did not finish (" + DescribeIncidents(run.incidents) +
                             "); " + out.string() + " holds the maps of the partial run");
  }
  return metrics;
}

}  // namespace odolab::tools
