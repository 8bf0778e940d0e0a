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
#include "tools/lab/pose_estimator.h"
#include "tools/lab/run_setup.h"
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

// The stem a source's map is written under when it is not the chosen one ("the" map is map.*).
std::string MapStem(MapPoses source) {
  switch (source) {
    case MapPoses::kOdometry:
      return "map_odometry";
    case MapPoses::kTruth:
      return "map_true_poses";
    case MapPoses::kEkf:
      return "map_ekf";
    case MapPoses::kScanMatching:
      return "map_scan_matching";
    case MapPoses::kEkfScanMatching:
      return "map_ekf_scan_matching";
  }
  return "map_unknown";
}

constexpr MapPoses kAllSources[] = {MapPoses::kOdometry, MapPoses::kTruth, MapPoses::kEkf,
                                    MapPoses::kScanMatching, MapPoses::kEkfScanMatching};

// Every file `map` may write: the ones a run does not write are removed on commit, so a
// map.mp4 or map_true_poses.* of an earlier run in the folder cannot pass for this run's.
std::vector<std::string> MapOutputs() {
  std::vector<std::string> names = {"map.pgm",          "map.yaml",    "map.png",
                                    "ground_truth.png", "compare.png", "trajectory.png",
                                    "metrics.json",     "map.mp4",     "view.png"};
  for (const MapPoses source : kAllSources) {
    for (const char* ext : {".pgm", ".yaml", ".png"}) names.push_back(MapStem(source) + ext);
  }
  return names;
}

// The sources `--pose-source` names: a comma-separated list of pose sources, the first "the"
// map; `both` is odometry,truth; `all` odometry, truth and every estimator the run can feed
// (the EKF's only with beacons: the world's anchors, and from a recording its beacons.csv).
std::vector<MapPoses> ParseSourceList(const std::string& text, bool beacons) {
  const auto fail = [&](const std::string& message) {
    throw base::InputError("--pose-source", 0, "", message + ", got '" + text + "'");
  };
  if (text == "both") return {MapPoses::kOdometry, MapPoses::kTruth};
  if (text == "all") {
    std::vector<MapPoses> all = {MapPoses::kOdometry, MapPoses::kTruth, MapPoses::kScanMatching};
    if (beacons) all.insert(all.begin() + 2, MapPoses::kEkf);
    if (beacons) all.push_back(MapPoses::kEkfScanMatching);
    return all;
  }
  std::vector<MapPoses> sources;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string name = text.substr(begin, comma - begin);
    const std::optional<MapPoses> source = ParseMapPoses(name);
    if (!source) {
      fail("must be a comma-separated list of " + MapPosesChoices() + ", or both or all ('" + name +
           "' is none of them)");
    }
    if (std::find(sources.begin(), sources.end(), *source) != sources.end()) {
      fail("names " + name + " twice");
    }
    sources.push_back(*source);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return sources;
}

// One source's map, scores and path in a finished run.
struct SourceResult {
  MapPoses source;
  const base::OccupancyValues* map;
  const mapper::MapMetrics* metrics;
  mapper::TrajectoryError trajectory;
  const std::vector<mapper::StampedPose>* path;
  const EstimatedMap* estimated = nullptr;  // the estimators'
};

SourceResult ResultOf(const MappingRunResult& run, MapPoses source) {
  switch (source) {
    case MapPoses::kOdometry:
      return {source, &run.map_odometry, &run.metrics_odometry, run.trajectory, &run.odometry_path};
    case MapPoses::kTruth: {
      mapper::TrajectoryError none;
      if (!run.truth_path.empty()) {
        none = mapper::CompareTrajectories(run.truth_path, run.truth_path);
      }
      return {source, &run.map_truth, &run.metrics_truth, none, &run.truth_path};
    }
    default:
      for (const EstimatedMap& e : run.estimated) {
        if (e.source == source) return {source, &e.map, &e.metrics, e.trajectory, &e.path, &e};
      }
  }
  throw std::logic_error("map: no result for pose source " + std::string(MapPosesName(source)));
}

nlohmann::json SourceJson(const SourceResult& r) {
  nlohmann::json j = MetricsJson(*r.metrics);
  j["trajectory"] = TrajectoryJson(r.trajectory);
  if (r.estimated != nullptr) {
    const EstimatorStats& s = r.estimated->stats;
    if (UsesBeacons(r.source)) {
      j["beacon_ranges"] = {
          {"used", s.ranges_used}, {"rejected", s.ranges_rejected}, {"nis_mean", s.nis_mean}};
    }
    if (UsesScanMatching(r.source)) {
      j["scan_matches"] = {{"matched", s.scans_matched},
                           {"unmatched", s.scans_unmatched},
                           {"score_mean", s.match_score_mean}};
    }
    if (r.estimated->consistency) {
      const ConsistencyStats& c = *r.estimated->consistency;
      j["nees"] = {{"steps", c.steps},
                   {"mean", c.nees_mean},
                   {"in_bounds", c.in_bounds},
                   {"bounds_95", {c.lower_bound, c.upper_bound}}};
    }
  }
  return j;
}

// A path's colour in trajectory.png, by source (the truth's is the figure's own).
cv::Scalar PathColour(MapPoses source) {
  switch (source) {
    case MapPoses::kOdometry:
      return {40, 40, 220};
    case MapPoses::kEkf:
      return {200, 120, 20};
    case MapPoses::kScanMatching:
      return {160, 40, 160};
    case MapPoses::kEkfScanMatching:
      return {20, 160, 220};
    case MapPoses::kTruth:
      break;
  }
  return {120, 200, 100};
}

std::string PosesPhrase(MapPoses source) {
  switch (source) {
    case MapPoses::kOdometry:
      return "odometry poses";
    case MapPoses::kTruth:
      return "true poses";
    default:
      return std::string(MapPosesName(source)) + " poses";
  }
}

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
  // Range beacons: the world's anchors, and from a recording also its beacons.csv.
  const bool world_beacons = !LoadRunSetup(scenario.run.world, scenario.run.robot,
                                           scenario.run.overrides, scenario.run.seed)
                                  .world.beacons.anchors.empty();
  const bool beacons = world_beacons && (!from_recording || !recording.beacons_path.empty());
  std::vector<MapPoses> sources = {scenario.pose_source};
  if (!options.pose_source.empty()) sources = ParseSourceList(options.pose_source, beacons);
  // Where the sources were named, for messages: the flag, or the scenario's key.
  const bool by_set = std::any_of(options.overrides.begin(), options.overrides.end(),
                                  [](const Override& o) { return o.key == "mapper.pose_source"; });
  const std::string named_in = !options.pose_source.empty() ? "--pose-source"
                               : by_set                     ? "--set"
                                                            : scenario.source;
  const std::string named_key = options.pose_source.empty() ? "mapper.pose_source" : "";
  scenario.run.estimators.clear();
  for (const MapPoses source : sources) {
    if (source == MapPoses::kOdometry || source == MapPoses::kTruth) continue;
    if (from_recording && UsesBeacons(source) && world_beacons && !beacons) {
      throw base::InputError(named_in, 0, named_key,
                             std::string(MapPosesName(source)) +
                                 " needs range beacons, and the recording '" + options.from +
                                 "' has no beacons.csv");
    }
    if (from_recording && UsesBeacons(source) && scenario.run.estimator.gyro_heading &&
        recording.gyro.empty()) {
      throw base::InputError(named_in, 0, named_key,
                             std::string(MapPosesName(source)) +
                                 " with mapper.ekf.heading gyro needs the gyro, and the "
                                 "recording '" +
                                 options.from + "' has no gyro.csv");
    }
    if (UsesBeacons(source) && !beacons) {
      throw base::InputError(named_in, 0, named_key,
                             std::string(MapPosesName(source)) +
                                 " needs range beacons, and the world '" + scenario.run.world +
                                 "' has none (a world file's beacons: section)");
    }
    scenario.run.estimators.push_back(source);
  }
  const MapPoses chosen = sources.front();
  OutputSet files(options.out_dir, MapOutputs(), options.cancel);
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
      << scenario.run.resolution_m << " m cells) at the " << PosesPhrase(chosen);
  for (std::size_t i = 1; i < sources.size(); ++i) {
    log << (i + 1 == sources.size() ? " and " : ", ") << MapPosesName(sources[i]);
  }
  log << "\n";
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
  std::vector<SourceResult> results;
  for (const MapPoses source : sources) results.push_back(ResultOf(run, source));
  const SourceResult& main = results.front();
  WriteMap(files, "map", *main.map);
  for (std::size_t i = 1; i < results.size(); ++i) {
    WriteMap(files, MapStem(results[i].source), *results[i].map);
  }
  files.WriteImage("ground_truth.png", MapImage(run.truth));
  const std::string name = std::filesystem::path(scenario.source).filename().stem().string();
  std::vector<cv::Mat> panels;
  for (const SourceResult& r : results) {
    std::ostringstream title;
    title << name << ": the map at the " << PosesPhrase(r.source) << " against the truth";
    if (results.size() > 1) {
      title << std::fixed << std::setprecision(2) << " (F1 " << r.metrics->occupied_tol1.f1 << ")";
    }
    panels.push_back(CompareFigure(*r.map, run.truth, run.observable, title.str()));
  }
  files.WriteImage("compare.png", TileFigures(panels, 2));
  std::vector<LabelledPath> paths;
  for (const SourceResult& r : results) {
    if (r.source == MapPoses::kTruth) continue;
    paths.push_back({MapPosesName(r.source), r.path, PathColour(r.source)});
  }
  const std::string described =
      paths.size() == 1 ? "the true and the " + paths.front().name + " paths"
                        : "the true path and " + std::to_string(paths.size()) + " estimates";
  files.WriteImage("trajectory.png",
                   TrajectoryFigure(run.truth, run.truth_path, paths, name + ": " + described));
  nlohmann::json metrics = MetricsJson(*main.metrics);
  metrics["pose_source"] = MapPosesName(chosen);
  metrics["trajectory"] = TrajectoryJson(main.trajectory);
  nlohmann::json by_source = nlohmann::json::object();
  for (const SourceResult& r : results) by_source[MapPosesName(r.source)] = SourceJson(r);
  metrics["pose_sources"] = by_source;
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
  if (std::any_of(sources.begin(), sources.end(), UsesBeacons)) {
    const EstimatorOptions& e = scenario.run.estimator;
    metrics["mapper"]["ekf"] = {
        {"wheel_noise", e.ekf.wheel_noise_m_per_sqrt_m},
        {"slip_fraction", e.ekf.wheel_slip_fraction},
        {"range_stddev", e.ekf.range_stddev_m},
        {"ranges", e.ekf.ranges == mapper::RangeModel::kUpperBound ? "upper_bound" : "two_sided"},
        {"heading", e.gyro_heading ? "gyro" : "wheels"},
        {"gyro_noise", e.ekf.gyro_noise_rad_per_sqrt_s}};
  }
  metrics["incidents"] = IncidentsJson(run.incidents);
  if (chosen != MapPoses::kTruth &&
      std::find(sources.begin(), sources.end(), MapPoses::kTruth) != sources.end()) {
    metrics["truth_poses"] = MetricsJson(run.metrics_truth);
  }
  files.Write("metrics.json", metrics.dump(2) + "\n");
  files.Commit();
  log << "mapped " << run.scans << " scans over " << run.duration_s << " s:";
  for (const SourceResult& r : results) {
    log << "\n  " << MapPosesName(r.source) << ": occupied F1 (1 cell) "
        << r.metrics->occupied_tol1.f1;
    if (r.source != MapPoses::kTruth) log << ", ATE " << r.trajectory.ate_rmse_m << " m";
    if (r.estimated != nullptr && r.estimated->consistency) {
      log << ", NEES in its 95 % bounds on " << 100.0 * r.estimated->consistency->in_bounds
          << " % of the steps";
    }
  }
  log << "\nwrote " << out.string() << "/{map.pgm,map.yaml,map.png";
  for (std::size_t i = 1; i < results.size(); ++i) {
    const std::string stem = MapStem(results[i].source);
    log << "," << stem << ".pgm," << stem << ".yaml," << stem << ".png";
  }
  log << ",ground_truth.png,compare.png,trajectory.png,metrics.json"
      << (options.video ? ",map.mp4" : "") << (options.render_3d ? ",view.png}\n" : "}\n");
  if (!run.incidents.clean()) log << "warning: " << DescribeIncidents(run.incidents) << "\n";
  if (!run.completed) {
    throw std::runtime_error("map: the script did not finish (" + DescribeIncidents(run.incidents) +
                             "); " + out.string() + " holds the maps of the partial run");
  }
  return metrics;
}

}  // namespace odolab::tools
