#include "tools/bench/sparse_run.h"

#include <cmath>
#include <cstdint>

#include "mapper/base/messages.h"
#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "tools/bench/bench.h"

namespace odolab::tools {

SparseRunBytes RunSparseGrid(double side_m, mapper::Storage storage) {
  const mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Default();
  constexpr double kCell = 0.05, kHalfWidth = 2.0, kStep = 0.5;
  const int cells = static_cast<int>(side_m / kCell);
  const double loop = 0.8 * side_m, margin = 0.1 * side_m;
  SparseRunBytes bytes;
  const double before_kb = ResidentKb();
  mapper::OccupancyGrid grid(cells, cells, kCell, {-margin, -margin, 0.0}, options.min_log_odds,
                             options.max_log_odds, storage);
  mapper::ScanInserter inserter(options);
  base::LaserScan scan;
  scan.angle_increment_rad = 2 * M_PI / 360;
  scan.range_min_m = 0.12;
  scan.range_max_m = 3.5;
  scan.ranges_m.resize(360);
  for (int b = 0; b < 360; ++b) {  // the corridor's walls, seen from its centre line
    const double s = std::abs(std::sin(b * scan.angle_increment_rad));
    const double r = s > 0.0 ? kHalfWidth / s : INFINITY;
    scan.ranges_m[b] = r <= scan.range_max_m ? static_cast<float>(r) : INFINITY;
  }
  const double corners[5][2] = {{0, 0}, {loop, 0}, {loop, loop}, {0, loop}, {0, 0}};
  for (int k = 0; k < 4; ++k) {
    const double yaw =
        std::atan2(corners[k + 1][1] - corners[k][1], corners[k + 1][0] - corners[k][0]);
    for (double d = 0.0; d < loop; d += kStep) {
      const base::Pose2 sensor{corners[k][0] + d * std::cos(yaw), corners[k][1] + d * std::sin(yaw),
                               yaw};
      inserter.Insert(scan, sensor, grid);
      ++bytes.scans;
    }
  }
  bytes.rss_growth = (ResidentKb() - before_kb) * 1e3;
  bytes.resident = static_cast<double>(grid.ResidentBytes() + inserter.ResidentBytes());
  // The observed cells lie within the LiDAR's 3.5 m (and a cell) of the perimeter: counted in its
  // four bands only (reading the rest would map the zero page under all of it).
  double observed = 0.0;
  const int band = static_cast<int>((scan.range_max_m + 0.2) / kCell);
  const int near = static_cast<int>(margin / kCell), far = near + static_cast<int>(loop / kCell);
  for (int iy = near - band; iy < far + band; ++iy) {
    const bool edge_row = iy < near + band || iy >= far - band;
    for (int ix = near - band; ix < far + band; ++ix) {
      if (!edge_row && ix >= near + band && ix < far - band) ix = far - band;
      observed += grid.observed(grid.Index(ix, iy));
    }
  }
  // The map is the log-odds; the inserter's per-cell stamps are scratch, which its two-pass
  // insertion of a scan inside the grid does not write (a page of them is backed only when a
  // beam leaves the grid).
  bytes.observed = sizeof(float) * observed;
  constexpr double kBytesPerCell = sizeof(float) + sizeof(std::uint32_t);  // log-odds, stamp
  bytes.plain_arrays = kBytesPerCell * cells * static_cast<double>(cells);
  return bytes;
}

}  // namespace odolab::tools
