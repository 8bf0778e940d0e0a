#include "tools/cli/replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <opencv2/core.hpp>
#include <sstream>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "mapper/base/map_io.h"
#include "mapper/carmen_log.h"
#include "mapper/carmen_odometry.h"
#include "mapper/grid_plan.h"
#include "mapper/occupancy_grid.h"
#include "mapper/relations.h"
#include "mapper/scan_inserter.h"
#include "mapper/scan_matcher.h"
#include "tools/cli/bag_command.h"
#include "tools/cli/output_set.h"
#include "tools/cli/run_config.h"
#include "tools/lab/cancel.h"
#include "tools/lab/matched_track.h"
#include "tools/lab/run_loop.h"
#include "tools/render/map_figures.h"
#ifdef ODOLAB_HAVE_ROS
#include "tools/ros/bag_scans.h"
#endif

namespace odolab::tools {
namespace {

// The margin of unknown cells around everything the log saw.
constexpr double kMarginM = 1.0;

struct EndPoint {
  double x, y;
};

// Calls visit(end point) for every hit of 'scan' from 'laser' (each beam from its own pose
// between 'laser' and 'laser_end' when given, as the inserter de-skews).
template <typename Visit>
void ForEachHit(const base::LaserScan& scan, const base::Pose2& laser,
                const std::optional<base::Pose2>& laser_end, const Visit& visit) {
  const double last = static_cast<double>(scan.ranges_m.size()) - 1.0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const float r = scan.ranges_m[i];
    if (!base::IsReturn(r, scan)) continue;
    const base::Pose2 from =
        laser_end && last > 0.0 ? base::Interpolate(laser, *laser_end, i / last) : laser;
    const double angle = from.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
    visit(EndPoint{from.x_m + r * std::cos(angle), from.y_m + r * std::sin(angle)});
  }
}

// A scan where the mapper puts it: base_scan in the map frame at its first beam (and its last).
struct Placed {
  base::LaserScan scan;
  base::Pose2 pose;
  std::optional<base::Pose2> pose_end;
};

// The map-frame extent [xmin, ymin, xmax, ymax] of the occupied cells between the given
// quantiles of their x and of their y (0 and 1: all of them; all zero if there are none).
nlohmann::json OccupiedExtent(const mapper::OccupancyGrid& grid,
                              const base::OccupancyValues& values, double low, double high) {
  std::vector<int> xs, ys;
  for (int iy = 0; iy < grid.height(); ++iy) {
    for (int ix = 0; ix < grid.width(); ++ix) {
      if (!base::IsOccupied(values.at(ix, iy))) continue;
      xs.push_back(ix);
      ys.push_back(iy);
    }
  }
  if (xs.empty()) return {0.0, 0.0, 0.0, 0.0};
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  const auto at = [](const std::vector<int>& v, double q) {
    return v[static_cast<std::size_t>(std::lround(q * (v.size() - 1)))];
  };
  const double res = grid.resolution_m();
  const base::Pose2& o = grid.origin();
  return {o.x_m + at(xs, low) * res, o.y_m + at(ys, low) * res, o.x_m + (at(xs, high) + 1) * res,
          o.y_m + (at(ys, high) + 1) * res};
}

// Keeps one record of the front laser: FLASER and ROBOTLASER1 lines of the same log record the
// same scans. Returns the type kept (empty when the log has only RLASER lines).
std::string PickFrontLaser(const ReplayOptions& options, std::vector<mapper::CarmenScan>& scans,
                           const std::map<std::string, int>& counts) {
  const auto count = [&](const char* type) {
    const auto it = counts.find(type);
    return it == counts.end() ? 0 : it->second;
  };
  std::string keep;
  if (options.laser == "auto") {
    keep = count("ROBOTLASER1") > 0 ? "ROBOTLASER1" : count("FLASER") > 0 ? "FLASER" : "";
  } else if (options.laser == "FLASER" || options.laser == "ROBOTLASER1") {
    keep = options.laser;
    if (count(keep.c_str()) == 0) {
      throw base::InputError("--laser", 0, "",
                             "the log " + options.log + " has no " + keep + " lines");
    }
  } else {
    throw base::InputError("--laser", 0, "", "must be auto, FLASER or ROBOTLASER1");
  }
  std::erase_if(scans, [&](const mapper::CarmenScan& s) {
    return s.message != "RLASER" && s.message != keep;
  });
  return keep;
}

// Cuts every scan to the usable range: a reading beyond it becomes a no-return that clears up to
// it; a true no-return clears only if asked, and is skipped otherwise. Cutting twice is cutting
// once.
void CutToUsableRange(std::vector<Placed>& scans, const ReplayOptions& options) {
  for (Placed& s : scans) {
    const float usable = static_cast<float>(std::min(s.scan.range_max_m, options.usable_range_m));
    for (float& r : s.scan.ranges_m) {
      if (!std::isfinite(r)) {
        r = options.clear_no_returns ? r : std::numeric_limits<float>::quiet_NaN();
      } else if (r >= usable) {
        r = std::numeric_limits<float>::infinity();
      }
    }
    s.scan.range_max_m = usable;
  }
}

// The drift of laser positions 'track' from the log's own (one per scan of 'scans'): RMS, worst
// and at the last scan in file order.
nlohmann::json DriftFromLog(const std::vector<mapper::CarmenScan>& scans,
                            const std::vector<base::Pose2>& track) {
  double sum_sq = 0.0, worst = 0.0;
  std::size_t last = 0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const base::Pose2& logged = scans[i].laser_pose;
    const double d = std::hypot(track[i].x_m - logged.x_m, track[i].y_m - logged.y_m);
    sum_sq += d * d;
    worst = std::max(worst, d);
    if (scans[i].line > scans[last].line) last = i;
  }
  const base::Pose2& end_logged = scans[last].laser_pose;
  const base::Pose2& end = track[last];
  return {
      {"rmse_m", std::sqrt(sum_sq / static_cast<double>(scans.size()))},
      {"max_m", worst},
      {"final_m", std::hypot(end.x_m - end_logged.x_m, end.y_m - end_logged.y_m)},
      {"final_yaw_rad", base::WrapAngle(end.yaw_rad - end_logged.yaw_rad)},
  };
}

// The scan matcher's window for a log: wider than a mapping run's (+-0.1 m, +-0.2 rad), as a
// log's scans are further apart (the Intel log's, 0.85 s).
mapper::ScanMatcherOptions ReplayMatcherOptions() {
  mapper::ScanMatcherOptions options;
  options.linear_window_m = 0.3;
  options.angular_window_rad = 0.3;
  return options;
}

// Maps 'scans' (cut to the usable range first) and writes the outputs; 'summary' holds the
// source's own keys, 'notes' its lines for the log.
nlohmann::json MapPlaced(std::vector<Placed>& scans, const ReplayOptions& options,
                         const mapper::ScanInserterOptions& inserter_options,
                         const std::string& source, nlohmann::json summary,
                         const std::vector<std::string>& notes, std::ostream& log) {
  CutToUsableRange(scans, options);

  // The grid covers every laser pose and end point.
  double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
  const auto extend = [&](double x, double y) {
    xmin = std::min(xmin, x);
    ymin = std::min(ymin, y);
    xmax = std::max(xmax, x);
    ymax = std::max(ymax, y);
  };
  for (const Placed& s : scans) {
    extend(s.pose.x_m, s.pose.y_m);
    if (s.pose_end) extend(s.pose_end->x_m, s.pose_end->y_m);
    ForEachHit(s.scan, s.pose, s.pose_end, [&](const EndPoint& p) { extend(p.x, p.y); });
  }
  const double res = options.resolution_m;
  // What the map will need, said before anything is allocated.
  const mapper::GridPlan plan =
      mapper::PlanGrid(xmin, ymin, xmax, ymax, res, kMarginM, options.max_grid_bytes);
  if (!plan.fits) {
    throw base::InputError(source, 0, "",
                           "the laser poses and end points need " + plan.Describe(res) +
                               " (use coarser --resolution, or check the log's poses)");
  }
  const base::Pose2 origin = plan.origin;
  const int width = static_cast<int>(plan.width_cells);
  const int height = static_cast<int>(plan.height_cells);
  OutputSet files(options.out_dir, {"map.pgm", "map.yaml", "map.png", "summary.json"},
                  options.cancel);
  mapper::OccupancyGrid grid(width, height, res, origin, inserter_options.min_log_odds,
                             inserter_options.max_log_odds);
  mapper::ScanInserter inserter(inserter_options);
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (IsCancelled(options.cancel)) {
      throw Cancelled("at scan " + std::to_string(i) + " of " + std::to_string(scans.size()) +
                      " of " + source);
    }
    const Placed& s = scans[i];
    inserter.Insert(s.scan, s.pose, grid, s.pose_end ? &*s.pose_end : nullptr);
  }
  const base::OccupancyValues values = grid.ToValues();

  // Hit consistency: do the end points land on occupied cells of the final map?
  std::int64_t hits = 0, exact = 0, within_one = 0;
  for (const Placed& s : scans) {
    ForEachHit(s.scan, s.pose, s.pose_end, [&](const EndPoint& p) {
      double gx, gy;
      grid.ToGrid(p.x, p.y, gx, gy);
      const int ix = static_cast<int>(std::floor(gx));
      const int iy = static_cast<int>(std::floor(gy));
      ++hits;
      bool on = false, near = false;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (!grid.Contains(ix + dx, iy + dy)) continue;
          const bool occupied = base::IsOccupied(values.at(ix + dx, iy + dy));
          near = near || occupied;
          if (dx == 0 && dy == 0) on = occupied;
        }
      }
      exact += on;
      within_one += near;
    });
  }

  const std::filesystem::path out(options.out_dir);
  files.Write("map.pgm", base::EncodeMapServerPgm(values));
  files.Write("map.yaml", base::MapServerYaml(values, "map.pgm"));
  files.WriteImage("map.png", MapImage(values));
  summary["odolab_version"] = OdolabVersion();
  summary["preset"] = options.preset;
  summary["scans"] = scans.size();
  summary["resolution_m"] = res;
  summary["size_cells"] = {width, height};
  summary["bounds_m"] = OccupiedExtent(grid, values, 0.0, 1.0);
  summary["bounds_m_1_to_99_percent"] = OccupiedExtent(grid, values, 0.01, 0.99);
  summary["grid_bounds_m"] = {origin.x_m, origin.y_m, origin.x_m + width * res,
                              origin.y_m + height * res};
  summary["hits"] = hits;
  summary["hit_consistency"] = hits > 0 ? static_cast<double>(exact) / hits : 0.0;
  summary["hit_consistency_tol1"] = hits > 0 ? static_cast<double>(within_one) / hits : 0.0;
  summary["cell_updates"] = inserter.cell_updates();
  files.Write("summary.json", summary.dump(2) + "\n");
  files.Commit();
  for (const std::string& note : notes) log << note << "\n";
  log << "replayed " << scans.size() << " scans into " << width << " x " << height << " cells of "
      << res << " m; hit consistency " << summary["hit_consistency"].get<double>()
      << " (within one cell " << summary["hit_consistency_tol1"].get<double>() << ")\n"
      << "wrote " << out.string() << "/{map.pgm,map.yaml,map.png,summary.json}\n";
  return summary;
}

// A bag's scans at the chosen poses (tools/ros/bag_scans.h).
nlohmann::json ReplayBag(const ReplayOptions& options,
                         const mapper::ScanInserterOptions& inserter_options, std::ostream& log) {
  const std::string poses = options.poses.empty() ? "sensor_state" : options.poses;
  if (poses != "sensor_state" && poses != "odom" && poses != "tf") {
    throw base::InputError("--poses", 0, "",
                           "a bag's poses are sensor_state, odom or tf (log and odometry are a "
                           "CARMEN log's), got '" +
                               poses + "'");
  }
  for (const Override& o : options.overrides) {
    if (o.key == "seed" || o.key.rfind("floor.", 0) == 0) {
      throw base::InputError("--set", 0, o.key,
                             "a replay takes the robot's keys only (robot., encoder., lidar.)");
    }
  }
  // The robot (nominal wheels, encoder, LiDAR mount) through the run loader: the empty world
  // stands in, which the robot's keys never touch.
  const sim::RobotSpec robot = LoadRunSetup("empty", options.robot, options.overrides, 1).robot;
#ifndef ODOLAB_HAVE_ROS
  (void)robot;
  (void)inserter_options;
  (void)log;
  throw WithoutRos("replay --bag");
#else
  BagScansOptions read;
  read.scan_topic = options.scan_topic;
  read.sensor_topic = options.sensor_topic;
  read.odom_topic = options.odom_topic;
  read.poses = poses == "odom" ? BagPoses::kOdom
               : poses == "tf" ? BagPoses::kTf
                               : BagPoses::kSensorState;
  read.odometry = NominalOdometry(robot, mapper::Integration::kMidpoint);
  read.mount = robot.lidar.mount;
  BagScans bag = ReadBagScans(options.bag, read);
  if (bag.scans.empty()) {
    throw base::InputError(options.bag, 0, options.scan_topic,
                           "no scan within the poses' time span (" +
                               std::to_string(bag.scans_outside) + " outside it)");
  }
  std::vector<Placed> placed;
  placed.reserve(bag.scans.size());
  for (BagScan& s : bag.scans) placed.push_back({std::move(s.scan), s.pose, s.pose_end});
  nlohmann::json overrides = nlohmann::json::object();
  for (const Override& o : options.overrides) overrides[o.key] = o.value;
  nlohmann::json summary = {
      {"bag", options.bag},
      {"options",
       {{"resolution_m", options.resolution_m},
        {"preset", options.preset},
        {"usable_range_m", options.usable_range_m},
        {"clear_no_returns", options.clear_no_returns},
        {"poses", poses},
        {"robot", options.robot},
        {"set", overrides},
        {"scan_topic", options.scan_topic},
        {"sensor_topic", options.sensor_topic},
        {"odom_topic", options.odom_topic}}},
      {"poses", poses},
      {"pose_samples", bag.pose_samples},
      {"pose_samples_out_of_order", bag.out_of_order},
      {"pose_span_s", {bag.start_s, bag.end_s}},
      {"scans_outside_pose_span", bag.scans_outside},
      {"final_pose", {bag.final_pose.x_m, bag.final_pose.y_m, bag.final_pose.yaw_rad}},
      {"lidar_mount", {bag.mount.x_m, bag.mount.y_m, bag.mount.yaw_rad}},
      {"lidar_mount_source", bag.mount_source},
  };
  if (poses == "sensor_state") {
    summary["odometry"] = {{"wheel_radius_left_m", read.odometry.wheel_radius_left_m},
                           {"wheel_radius_right_m", read.odometry.wheel_radius_right_m},
                           {"wheel_separation_m", read.odometry.wheel_separation_m},
                           {"ticks_per_rev", read.odometry.ticks_per_rev},
                           {"integration", "midpoint"}};
  }
  std::vector<std::string> notes;
  char note[200];
  std::snprintf(note, sizeof note, "at %s (%lld pose samples over %.2f s); base_scan from %s",
                poses.c_str(), static_cast<long long>(bag.pose_samples), bag.end_s - bag.start_s,
                bag.mount_source.c_str());
  notes.push_back(note);
  if (bag.scans_outside > 0) {
    notes.push_back("left out " + std::to_string(bag.scans_outside) +
                    " scans outside the poses' time span");
  }
  return MapPlaced(placed, options, inserter_options, options.bag, std::move(summary), notes, log);
#endif
}

}  // namespace

nlohmann::json RunReplay(const ReplayOptions& options, std::ostream& log) {
  if (!(options.resolution_m > 0.0)) throw base::InputError("--resolution", 0, "", "must be > 0");
  mapper::ScanInserterOptions inserter_options;
  try {
    inserter_options = mapper::ScanInserterOptions::Preset(options.preset);
  } catch (const std::invalid_argument& e) {
    throw base::InputError("--preset", 0, "", e.what());
  }
  if (options.log.empty() == options.bag.empty()) {
    throw base::InputError(options.log.empty() ? "--log" : "--bag", 0, "",
                           "give one of --log FILE (a CARMEN log) or --bag FILE.bag (ROS 1)");
  }
  if (!options.bag.empty()) {
    if (!options.relations.empty()) {
      throw base::InputError("--relations", 0, "", "applies to a CARMEN log (--log) only");
    }
    return ReplayBag(options, inserter_options, log);
  }
  const std::string poses = options.poses.empty() ? "log" : options.poses;
  if (poses != "log" && poses != "odometry" && poses != "scan_matching") {
    throw base::InputError("--poses", 0, "",
                           "a log's poses are log, odometry or scan_matching (sensor_state, odom "
                           "and tf are a bag's), got '" +
                               poses + "'");
  }
  const bool from_odometry = poses == "odometry" || poses == "scan_matching";
  if (!options.overrides.empty()) {
    throw base::InputError("--set", 0, "", "applies to a bag's wheel odometry (--bag) only");
  }
  mapper::CarmenOptions carmen_options;
  if (options.max_range_m) {
    if (!(*options.max_range_m > 0.0) || !std::isfinite(*options.max_range_m)) {
      throw base::InputError("--max-range", 0, "", "must be a range > 0 m");
    }
    carmen_options.front_max_range_m = carmen_options.rear_max_range_m = options.max_range_m;
  }
  mapper::CarmenLog carmen = mapper::ReadCarmenLog(options.log, carmen_options);
  if (carmen.scans.empty()) {
    throw base::InputError(options.log, 0, "", "no FLASER, RLASER or ROBOTLASER1 lines");
  }
  std::map<std::string, int> stream_counts;
  for (const mapper::CarmenScan& s : carmen.scans) ++stream_counts[s.message];
  const std::string front = PickFrontLaser(options, carmen.scans, stream_counts);
  nlohmann::json max_range = nlohmann::json::object();
  if (front == "FLASER") {
    max_range["FLASER"] = {{"m", carmen.front_max_range.m},
                           {"source", carmen.front_max_range.source}};
  }
  if (stream_counts.count("RLASER")) {
    max_range["RLASER"] = {{"m", carmen.rear_max_range.m},
                           {"source", carmen.rear_max_range.source}};
  }
  nlohmann::json odometry_json;
  std::vector<base::Pose2> odometry_poses;
  if (from_odometry) {
    const std::optional<mapper::CarmenOdometryTrack> track =
        mapper::CarmenRawOdometry(carmen, carmen.scans);
    if (!track) {
      throw base::InputError("--poses", 0, "",
                             poses + ": the log " + options.log +
                                 " keeps no raw odometry (no ODOM lines, and every scan's robot "
                                 "pose equals its laser pose)");
    }
    odometry_json = DriftFromLog(carmen.scans, track->laser_poses);
    odometry_json["source"] = track->source;
    odometry_poses = track->laser_poses;
  }
  // The robot in each scan's laser frame, from the log's own two poses (for the relations,
  // which are of the robot).
  std::vector<base::Pose2> unmount;
  std::vector<double> stamps;
  std::vector<base::Pose2> logged_laser;
  for (const mapper::CarmenScan& s : carmen.scans) {
    unmount.push_back(s.laser_pose.Inverse().Compose(s.robot_pose));
    stamps.push_back(s.timestamp_s);
    logged_laser.push_back(s.laser_pose);
  }
  std::vector<mapper::Relation> relations;
  if (!options.relations.empty()) relations = mapper::ReadRelations(options.relations);
  std::vector<Placed> placed;
  placed.reserve(carmen.scans.size());
  for (std::size_t i = 0; i < carmen.scans.size(); ++i) {
    placed.push_back({std::move(carmen.scans[i].scan),
                      from_odometry ? odometry_poses[i] : logged_laser[i], std::nullopt});
  }
  nlohmann::json matching_json;
  if (poses == "scan_matching") {
    CutToUsableRange(placed, options);
    // The matching's own grid: over what the odometry saw, grown by half its extent for the
    // corrections.
    double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
    for (const Placed& p : placed) {
      ForEachHit(p.scan, p.pose, p.pose_end, [&](const EndPoint& e) {
        xmin = std::min(xmin, e.x);
        ymin = std::min(ymin, e.y);
        xmax = std::max(xmax, e.x);
        ymax = std::max(ymax, e.y);
      });
    }
    const double grow = xmax > xmin ? 0.5 * std::max(xmax - xmin, ymax - ymin) : 0.0;
    const mapper::GridPlan plan = mapper::PlanGrid(xmin, ymin, xmax, ymax, options.resolution_m,
                                                   kMarginM + grow, options.max_grid_bytes);
    if (!plan.fits) {
      throw base::InputError(options.log, 0, "",
                             "scan matching needs " + plan.Describe(options.resolution_m) +
                                 " (use coarser --resolution)");
    }
    mapper::OccupancyGrid grid(static_cast<int>(plan.width_cells),
                               static_cast<int>(plan.height_cells), options.resolution_m,
                               plan.origin, inserter_options.min_log_odds,
                               inserter_options.max_log_odds);
    mapper::ScanInserter inserter(inserter_options);
    std::vector<const base::LaserScan*> scans;
    for (const Placed& p : placed) scans.push_back(&p.scan);
    const mapper::ScanMatcherOptions matcher = ReplayMatcherOptions();
    const MatchedTrack track =
        MatchAlongOdometry(scans, odometry_poses, matcher, inserter, grid, options.cancel);
    for (std::size_t i = 0; i < placed.size(); ++i) placed[i].pose = track.laser_poses[i];
    matching_json = {{"matched", track.matched},
                     {"unmatched", track.unmatched},
                     {"score_mean", track.score_mean},
                     {"window", {matcher.linear_window_m, matcher.angular_window_rad}},
                     {"drift", DriftFromLog(carmen.scans, track.laser_poses)}};
  }
  nlohmann::json rpe_json;
  if (!options.relations.empty()) {
    std::vector<base::Pose2> robot;
    for (std::size_t i = 0; i < placed.size(); ++i) {
      robot.push_back(placed[i].pose.Compose(unmount[i]));
    }
    const mapper::RelativePoseError e = mapper::CompareToRelations(relations, stamps, robot);
    if (e.used == 0) {
      throw base::InputError(options.relations, 0, "",
                             "none of its " + std::to_string(e.relations) +
                                 " relations has both timestamps among the log's scans (the "
                                 "relations match only the log they were made for, with its "
                                 "absolute timestamps)");
    }
    const auto stats = [](const mapper::ErrorStats& s) {
      return nlohmann::json{
          {"mean", s.mean}, {"stddev", s.stddev}, {"mean_squared", s.mean_squared}, {"max", s.max}};
    };
    rpe_json = {{"file", options.relations},
                {"relations", e.relations},
                {"used", e.used},
                {"translation_m", stats(e.translation_m)},
                {"rotation_rad", stats(e.rotation_rad)}};
  }
  nlohmann::json summary = {
      {"log", options.log},
      {"options",
       {{"resolution_m", options.resolution_m},
        {"preset", options.preset},
        {"usable_range_m", options.usable_range_m},
        {"clear_no_returns", options.clear_no_returns},
        {"max_range_m", options.max_range_m ? nlohmann::json(*options.max_range_m) : nullptr},
        {"laser", options.laser},
        {"poses", poses}}},
      {"laser_streams", stream_counts},
      {"laser_stream", front},
      {"max_range", max_range},
      {"poses", poses},
      {"odometry_lines", carmen.odometry.size()},
  };
  if (from_odometry) summary["odometry_drift"] = odometry_json;
  if (poses == "scan_matching") summary["scan_matching"] = matching_json;
  if (!options.relations.empty()) summary["relative_pose_error"] = rpe_json;
  std::vector<std::string> notes;
  if (stream_counts.count("FLASER") && stream_counts.count("ROBOTLASER1")) {
    notes.push_back("the log records the front laser twice (" +
                    std::to_string(stream_counts["FLASER"]) + " FLASER, " +
                    std::to_string(stream_counts["ROBOTLASER1"]) + " ROBOTLASER1 lines): used " +
                    front);
  }
  if (front == "FLASER") {
    std::ostringstream note;
    note << "FLASER no-returns at " << carmen.front_max_range.m << " m ("
         << carmen.front_max_range.source << ")";
    notes.push_back(note.str());
  }
  if (from_odometry) {
    std::ostringstream note;
    note << (poses == "odometry" ? "at the raw odometry (" : "the raw odometry (")
         << odometry_json["source"].get<std::string>() << "): drift from the log's poses "
         << odometry_json["rmse_m"].get<double>() << " m RMS, "
         << odometry_json["final_m"].get<double>() << " m at the end";
    notes.push_back(note.str());
  }
  if (poses == "scan_matching") {
    std::ostringstream note;
    note << "scan matched from it: " << matching_json["matched"].get<int>() << " of "
         << placed.size() << " scans matched; drift from the log's poses "
         << matching_json["drift"]["rmse_m"].get<double>() << " m RMS, "
         << matching_json["drift"]["final_m"].get<double>() << " m at the end";
    notes.push_back(note.str());
  }
  if (!options.relations.empty()) {
    std::ostringstream note;
    note << "relative pose error over " << rpe_json["used"].get<int>() << " of "
         << rpe_json["relations"].get<int>()
         << " relations: " << rpe_json["translation_m"]["mean"].get<double>() << " +- "
         << rpe_json["translation_m"]["stddev"].get<double>() << " m, "
         << rpe_json["rotation_rad"]["mean"].get<double>() << " +- "
         << rpe_json["rotation_rad"]["stddev"].get<double>() << " rad";
    notes.push_back(note.str());
  }
  return MapPlaced(placed, options, inserter_options, options.log, std::move(summary), notes, log);
}

}  // namespace odolab::tools
