#include "tools/cli/replay.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "mapper/base/map_io.h"
#include "mapper/carmen_log.h"
#include "mapper/carmen_odometry.h"
#include "mapper/grid_plan.h"
#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "tools/cli/output_set.h"
#include "tools/cli/run_config.h"
#include "tools/lab/cancel.h"
#include "tools/render/map_figures.h"

namespace odolab::tools {
namespace {

// The margin of unknown cells around everything the log saw.
constexpr double kMarginM = 1.0;

struct EndPoint {
  double x, y;
};

// Calls visit(end point) for every hit of 'scan' from 'laser', with readings past 'usable' cut.
template <typename Visit>
void ForEachHit(const base::LaserScan& scan, const base::Pose2& laser, const Visit& visit) {
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const float r = scan.ranges_m[i];
    if (!base::IsReturn(r, scan)) continue;
    const double angle = laser.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
    visit(EndPoint{laser.x_m + r * std::cos(angle), laser.y_m + r * std::sin(angle)});
  }
}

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

}  // namespace

nlohmann::json RunReplay(const ReplayOptions& options, std::ostream& log) {
  if (!(options.resolution_m > 0.0)) throw base::InputError("--resolution", 0, "", "must be > 0");
  mapper::ScanInserterOptions inserter_options;
  try {
    inserter_options = mapper::ScanInserterOptions::Preset(options.preset);
  } catch (const std::invalid_argument& e) {
    throw base::InputError("--preset", 0, "", e.what());
  }
  if (options.poses != "log" && options.poses != "odometry") {
    throw base::InputError("--poses", 0, "", "must be log or odometry");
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
  if (options.poses == "odometry") {
    const std::optional<mapper::CarmenOdometryTrack> track =
        mapper::CarmenRawOdometry(carmen, carmen.scans);
    if (!track) {
      throw base::InputError("--poses", 0, "",
                             "odometry: the log " + options.log +
                                 " keeps no raw odometry (no ODOM lines, and every scan's robot "
                                 "pose equals its laser pose)");
    }
    // The drift: the odometry's laser positions against the log's.
    double sum_sq = 0.0, worst = 0.0;
    std::size_t last = 0;
    for (std::size_t i = 0; i < carmen.scans.size(); ++i) {
      const base::Pose2& logged = carmen.scans[i].laser_pose;
      const base::Pose2& odo = track->laser_poses[i];
      const double d = std::hypot(odo.x_m - logged.x_m, odo.y_m - logged.y_m);
      sum_sq += d * d;
      worst = std::max(worst, d);
      if (carmen.scans[i].line > carmen.scans[last].line) last = i;
    }
    const base::Pose2& end_logged = carmen.scans[last].laser_pose;
    const base::Pose2& end_odo = track->laser_poses[last];
    odometry_json = {
        {"source", track->source},
        {"rmse_m", std::sqrt(sum_sq / carmen.scans.size())},
        {"max_m", worst},
        {"final_m", std::hypot(end_odo.x_m - end_logged.x_m, end_odo.y_m - end_logged.y_m)},
        {"final_yaw_rad", base::WrapAngle(end_odo.yaw_rad - end_logged.yaw_rad)},
    };
    for (std::size_t i = 0; i < carmen.scans.size(); ++i) {
      carmen.scans[i].laser_pose = track->laser_poses[i];
    }
  }
  // Cut every scan to the usable range: a reading beyond it becomes a no-return that clears up
  // to it; a true no-return clears only if asked, and is skipped otherwise.
  for (mapper::CarmenScan& s : carmen.scans) {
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

  // The grid covers every laser pose and end point.
  double xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
  const auto extend = [&](double x, double y) {
    xmin = std::min(xmin, x);
    ymin = std::min(ymin, y);
    xmax = std::max(xmax, x);
    ymax = std::max(ymax, y);
  };
  for (const mapper::CarmenScan& s : carmen.scans) {
    extend(s.laser_pose.x_m, s.laser_pose.y_m);
    ForEachHit(s.scan, s.laser_pose, [&](const EndPoint& p) { extend(p.x, p.y); });
  }
  const double res = options.resolution_m;
  // What the map will need, said before anything is allocated.
  const mapper::GridPlan plan =
      mapper::PlanGrid(xmin, ymin, xmax, ymax, res, kMarginM, options.max_grid_bytes);
  if (!plan.fits) {
    throw base::InputError(options.log, 0, "",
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
  for (std::size_t i = 0; i < carmen.scans.size(); ++i) {
    if (IsCancelled(options.cancel)) {
      throw Cancelled("at scan " + std::to_string(i) + " of " +
                      std::to_string(carmen.scans.size()) + " of " + options.log);
    }
    inserter.Insert(carmen.scans[i].scan, carmen.scans[i].laser_pose, grid);
  }
  const base::OccupancyValues values = grid.ToValues();

  // Hit consistency: do the end points land on occupied cells of the final map?
  std::int64_t hits = 0, exact = 0, within_one = 0;
  for (const mapper::CarmenScan& s : carmen.scans) {
    ForEachHit(s.scan, s.laser_pose, [&](const EndPoint& p) {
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
  nlohmann::json summary = {
      {"odolab_version", OdolabVersion()},
      {"log", options.log},
      {"options",
       {{"resolution_m", options.resolution_m},
        {"preset", options.preset},
        {"usable_range_m", options.usable_range_m},
        {"clear_no_returns", options.clear_no_returns},
        {"max_range_m", options.max_range_m ? nlohmann::json(*options.max_range_m) : nullptr},
        {"laser", options.laser},
        {"poses", options.poses}}},
      {"preset", options.preset},
      {"scans", carmen.scans.size()},
      {"laser_streams", stream_counts},
      {"laser_stream", front},
      {"max_range", max_range},
      {"poses", options.poses},
      {"odometry_lines", carmen.odometry.size()},
      {"resolution_m", res},
      {"size_cells", {width, height}},
      {"bounds_m", OccupiedExtent(grid, values, 0.0, 1.0)},
      {"bounds_m_1_to_99_percent", OccupiedExtent(grid, values, 0.01, 0.99)},
      {"grid_bounds_m",
       {origin.x_m, origin.y_m, origin.x_m + width * res, origin.y_m + height * res}},
      {"hits", hits},
      {"hit_consistency", hits > 0 ? static_cast<double>(exact) / hits : 0.0},
      {"hit_consistency_tol1", hits > 0 ? static_cast<double>(within_one) / hits : 0.0},
      {"cell_updates", inserter.cell_updates()},
  };
  if (options.poses == "odometry") summary["odometry_drift"] = odometry_json;
  files.Write("summary.json", summary.dump(2) + "\n");
  files.Commit();
  if (stream_counts.count("FLASER") && stream_counts.count("ROBOTLASER1")) {
    log << "the log records the front laser twice (" << stream_counts["FLASER"] << " FLASER, "
        << stream_counts["ROBOTLASER1"] << " ROBOTLASER1 lines): used " << front << "\n";
  }
  if (front == "FLASER") {
    log << "FLASER no-returns at " << carmen.front_max_range.m << " m ("
        << carmen.front_max_range.source << ")\n";
  }
  if (options.poses == "odometry") {
    log << "at the raw odometry (" << odometry_json["source"].get<std::string>()
        << "): drift from the log's poses " << odometry_json["rmse_m"].get<double>() << " m RMS, "
        << odometry_json["final_m"].get<double>() << " m at the end\n";
  }
  log << "replayed " << carmen.scans.size() << " scans into " << width << " x " << height
      << " cells of " << res << " m; hit consistency " << summary["hit_consistency"].get<double>()
      << " (within one cell " << summary["hit_consistency_tol1"].get<double>() << ")\n"
      << "wrote " << out.string() << "/{map.pgm,map.yaml,map.png,summary.json}\n";
  return summary;
}

}  // namespace odolab::tools
