#include "tools/bench/walk_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "mapper/base/messages.h"
#include "mapper/scan_kernels.h"

namespace odolab::tools {
namespace {

using mapper::scan_kernels::ExactWalk;

ExactWalk Start(const FreeWalk& w, int width) {
  return ExactWalk(w.x0, w.y0, w.x1, w.y1, w.ix0, w.iy0, width);
}

// Calls visit(index) for every cell of the walks, in the inserter's order; returns the count.
template <typename Visit>
std::int64_t Walk(const std::vector<FreeWalk>& walks, int width, int at_once, Visit&& visit) {
  std::int64_t visits = 0;
  std::size_t i = 0;
  for (; at_once == 2 && i + 1 < walks.size(); i += 2) {
    const FreeWalk& a = walks[i];
    const FreeWalk& b = walks[i + 1];
    ExactWalk wa = Start(a, width);
    ExactWalk wb = Start(b, width);
    const int both = std::min(a.count, b.count);
    int j = 0;
    for (; j < both; ++j) {
      visit(wa.index);
      wa.Step();
      visit(wb.index);
      wb.Step();
    }
    for (int m = j; m < a.count; ++m, wa.Step()) visit(wa.index);
    for (int m = j; m < b.count; ++m, wb.Step()) visit(wb.index);
    visits += a.count + b.count;
  }
  for (; i < walks.size(); ++i) {
    ExactWalk wa = Start(walks[i], width);
    for (int m = 0; m < walks[i].count; ++m, wa.Step()) visit(wa.index);
    visits += walks[i].count;
  }
  return visits;
}

}  // namespace

std::vector<std::vector<FreeWalk>> FreeWalks(const ScanSet& scans,
                                             const mapper::OccupancyGrid& grid) {
  std::vector<std::vector<FreeWalk>> all;
  for (std::size_t k = 0; k < scans.scans.size(); ++k) {
    const base::LaserScan& scan = scans.scans[k];
    const base::Pose2& sensor = scans.sensors[k];
    std::vector<FreeWalk>& walks = all.emplace_back();
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const float r = scan.ranges_m[i];
      const bool hit = base::IsReturn(r, scan);
      if (!hit && !base::IsNothingWithinRange(r, scan)) continue;
      const double length = hit ? r : scan.range_max_m;
      const double a = sensor.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
      FreeWalk w;
      grid.ToGrid(sensor.x_m, sensor.y_m, w.x0, w.y0);
      grid.ToGrid(sensor.x_m + length * std::cos(a), sensor.y_m + length * std::sin(a), w.x1, w.y1);
      w.ix0 = static_cast<int>(std::floor(w.x0));
      w.iy0 = static_cast<int>(std::floor(w.y0));
      const int ix1 = static_cast<int>(std::floor(w.x1));
      const int iy1 = static_cast<int>(std::floor(w.y1));
      w.count = std::abs(ix1 - w.ix0) + std::abs(iy1 - w.iy0) + (hit ? 0 : 1);
      if (w.count > 0) walks.push_back(w);
    }
  }
  return all;
}

std::int64_t StepWalks(const std::vector<FreeWalk>& walks, int width, int at_once,
                       std::uint32_t& sink) {
  std::uint32_t sum = 0;  // wraps: only kept, never read
  const std::int64_t visits =
      Walk(walks, width, at_once, [&](int index) { sum += static_cast<std::uint32_t>(index); });
  sink += sum;
  return visits;
}

std::vector<int> WalkCells(const std::vector<FreeWalk>& walks, int width) {
  std::vector<int> cells;
  Walk(walks, width, 2, [&](int index) { cells.push_back(index); });
  return cells;
}

std::int64_t ApplyMisses(const std::vector<int>& cells, std::uint32_t id, float miss_log_odds,
                         std::vector<std::uint32_t>& stamp, mapper::OccupancyGrid& grid) {
  using namespace mapper::scan_kernels;  // NOLINT(google-build-using-namespace)
  const Lane miss = SetLane(miss_log_odds);
  const Lane lo = SetLane(grid.min_log_odds());
  const Lane hi = SetLane(grid.max_log_odds());
  float* log_odds = grid.log_odds_data();
  std::uint32_t* stamps = stamp.data();
  for (const int index : cells) AddOncePerScan(log_odds, stamps, id, index, miss, lo, hi);
  return static_cast<std::int64_t>(cells.size());
}

}  // namespace odolab::tools
