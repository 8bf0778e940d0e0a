#include "tools/cli/replay.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "mapper/base/input_error.h"
#include "mapper/base/map_io.h"
#include "mapper/carmen_log.h"
#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "tools/cli/atomic_file.h"
#include "tools/lab/cancel.h"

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

}  // namespace

nlohmann::json RunReplay(const ReplayOptions& options, std::ostream& log) {
  if (!(options.resolution_m > 0.0)) throw base::InputError("--resolution", 0, "", "must be > 0");
  mapper::ScanInserterOptions inserter_options;
  try {
    inserter_options = mapper::ScanInserterOptions::Preset(options.preset);
  } catch (const std::invalid_argument& e) {
    throw base::InputError("--preset", 0, "", e.what());
  }
  mapper::CarmenLog carmen = mapper::ReadCarmenLog(options.log);
  if (carmen.scans.empty()) {
    throw base::InputError(options.log, 0, "", "no FLASER, RLASER or ROBOTLASER1 lines");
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
  const base::Pose2 origin{xmin - kMarginM, ymin - kMarginM, 0.0};
  const int width = static_cast<int>(std::ceil((xmax - xmin + 2 * kMarginM) / res));
  const int height = static_cast<int>(std::ceil((ymax - ymin + 2 * kMarginM) / res));
  if (static_cast<double>(width) * height > 4e8) {
    throw base::InputError("--resolution", 0, "", "the map would exceed 400 M cells");
  }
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

  std::filesystem::create_directories(options.out_dir);
  const std::filesystem::path out(options.out_dir);
  WriteFileAtomically((out / "map.pgm").string(), base::EncodeMapServerPgm(values));
  WriteFileAtomically((out / "map.yaml").string(), base::MapServerYaml(values, "map.pgm"));
  std::vector<std::uint8_t> picture = base::MapPicture(values);
  WriteImageAtomically((out / "map.png").string(), cv::Mat(height, width, CV_8UC1, picture.data()));
  nlohmann::json summary = {
      {"log", options.log},
      {"preset", options.preset},
      {"scans", carmen.scans.size()},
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
  WriteFileAtomically((out / "summary.json").string(), summary.dump(2) + "\n");
  log << "replayed " << carmen.scans.size() << " scans into " << width << " x " << height
      << " cells of " << res << " m; hit consistency " << summary["hit_consistency"].get<double>()
      << " (within one cell " << summary["hit_consistency_tol1"].get<double>() << ")\n"
      << "wrote " << out.string() << "/{map.pgm,map.yaml,map.png,summary.json}\n";
  return summary;
}

}  // namespace odolab::tools
