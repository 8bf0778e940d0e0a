#include "tools/bench/walk_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "mapper/base/messages.h"
#include "mapper/ray_trace.h"
#include "mapper/scan_kernels.h"

namespace odolab::tools {
namespace {

using mapper::scan_kernels::ExactWalk;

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

std::int64_t MarkWalks(const std::vector<FreeWalk>& walks, int width,
                       std::vector<std::uint8_t>& marks) {
  // As the inserter: the walks longest first (a counting sort), their states computed together,
  // then the walks stepped.
  std::int64_t visits = 0;
  const int n = static_cast<int>(walks.size());
  std::vector<int> counts(n), place(n), buckets;
  for (int i = 0; i < n; ++i) counts[i] = walks[i].count;
  mapper::scan_kernels::LongestFirst(counts.data(), n, buckets, place.data());
  std::vector<const FreeWalk*> ordered(walks.size());
  for (int i = 0; i < n; ++i) ordered[place[i]] = &walks[i];  // FreeWalks keeps counts > 0
  std::vector<mapper::scan_kernels::WalkStart> starts;
  starts.reserve(walks.size());
  for (const FreeWalk* w : ordered) {
    starts.push_back({w->x0, w->y0, w->x1, w->y1, w->ix0, w->iy0,
                      static_cast<std::int64_t>(w->iy0) * width + w->ix0});
  }
  std::vector<ExactWalk> states(walks.size());
  mapper::scan_kernels::StartExactWalks(starts.data(), static_cast<int>(starts.size()), width,
                                        states.data());
  std::size_t next = 0;
  mapper::scan_kernels::MarkExactWalks(marks.data(), static_cast<int>(marks.size()) - 1, 1,
                                       [&](ExactWalk& walk, int& count) {
                                         if (next == walks.size()) return false;
                                         walk = states[next];
                                         count = ordered[next++]->count;
                                         visits += count;
                                         return true;
                                       });
  return visits;
}

ScanMarks MarksOf(const std::vector<FreeWalk>& walks, int grid_width) {
  ScanMarks scan;
  if (walks.empty()) return scan;
  int max_x = walks[0].ix0, max_y = walks[0].iy0;
  scan.min_x = max_x;
  scan.min_y = max_y;
  std::vector<int> cells;
  for (const FreeWalk& w : walks) {
    ExactWalk walk(w.x0, w.y0, w.x1, w.y1, w.ix0, w.iy0, grid_width);
    for (int i = 0; i < w.count; ++i, walk.Step()) cells.push_back(walk.index);
  }
  for (const int index : cells) {
    scan.min_x = std::min(scan.min_x, index % grid_width);
    max_x = std::max(max_x, index % grid_width);
    scan.min_y = std::min(scan.min_y, index / grid_width);
    max_y = std::max(max_y, index / grid_width);
  }
  scan.width = max_x - scan.min_x + 1;
  scan.height = max_y - scan.min_y + 1;
  scan.marks.assign(static_cast<std::size_t>(scan.width) * scan.height, 0);
  for (const int index : cells) {
    scan.marks[static_cast<std::size_t>(index / grid_width - scan.min_y) * scan.width +
               (index % grid_width - scan.min_x)] = 1;
  }
  return scan;
}

std::int64_t ApplyMarks(const ScanMarks& scan, float miss_log_odds,
                        std::vector<std::uint8_t>& scratch, mapper::OccupancyGrid& grid) {
  using namespace mapper::scan_kernels;  // NOLINT(google-build-using-namespace)
  scratch.resize(scan.marks.size());
  std::memcpy(scratch.data(), scan.marks.data(), scan.marks.size());
  const Lane delta[3] = {SetLane(0.0f), SetLane(miss_log_odds), SetLane(0.0f)};
  return ApplyMarkedBox(grid, scratch.data(), scan.min_x, scan.min_y, scan.width, scan.height,
                        delta);
}

CoverableVisits CountCoverableVisits(const std::vector<FreeWalk>& walks) {
  CoverableVisits result;
  const int n = static_cast<int>(walks.size());
  if (n == 0) return result;
  constexpr double kHalfDiagonal = 0.70710678118654752;
  constexpr double kMargin = 0.01;  // cells
  std::vector<double> angle(n), free_length(n), gap(n), radius(n);
  for (int b = 0; b < n; ++b) {
    const FreeWalk& w = walks[b];
    const double dx = w.x1 - w.x0, dy = w.y1 - w.y0;
    angle[b] = std::atan2(dy, dx);
    const int ix1 = static_cast<int>(std::floor(w.x1)), iy1 = static_cast<int>(std::floor(w.y1));
    const bool hit = w.count == std::abs(ix1 - w.ix0) + std::abs(iy1 - w.iy0);  // end cell left
    free_length[b] = std::hypot(dx, dy) - (hit ? 2.0 * kHalfDiagonal : 0.0);
  }
  for (int b = 0; b < n; ++b) {  // wedge b: from beam b to beam b + 1, and its covered radius
    const int c = (b + 1) % n;
    gap[b] = std::remainder(angle[c] - angle[b], 2.0 * M_PI);
    if (gap[b] < 0.0) gap[b] += 2.0 * M_PI;
    const double by_gap =
        n > 1 && gap[b] < M_PI ? (1.0 - kMargin) / (2.0 * std::sin(0.5 * gap[b])) : 0.0;
    radius[b] =
        std::min(by_gap, std::min(free_length[b], free_length[c]) - kHalfDiagonal - kMargin);
  }
  // Whether the centre (cx, cy), relative to the sensor, lies in its wedge's covered radius: the
  // wedges searched outward from beam 'near' (a cell beside a beam close to the sensor may lie in
  // a wedge several beams away).
  const auto covered = [&](double cx, double cy, int near) {
    const double phi = std::atan2(cy, cx);
    for (int k = 0; k < n; ++k) {
      const int w = (near + (k % 2 == 0 ? k / 2 : n - (k + 1) / 2)) % n;
      double off = std::remainder(phi - angle[w], 2.0 * M_PI);
      if (off < 0.0) off += 2.0 * M_PI;
      if (off <= gap[w]) return std::hypot(cx, cy) <= radius[w];
    }
    return false;
  };
  std::vector<mapper::Cell> cells;
  for (int b = 0; b < n; ++b) {
    const FreeWalk& w = walks[b];
    cells.clear();
    mapper::TraceRay(w.x0, w.y0, w.x1, w.y1, cells);  // the reference walk: its first 'count'
    for (int i = 0; i < w.count; ++i) {
      result.visits += 1;
      result.coverable += covered(cells[i].x + 0.5 - w.x0, cells[i].y + 0.5 - w.y0, b);
    }
  }
  return result;
}

}  // namespace odolab::tools
