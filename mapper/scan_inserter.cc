#include "mapper/scan_inserter.h"

#include <cmath>
#include <stdexcept>

#include "mapper/log_odds.h"

namespace odolab::mapper {
namespace {

// The lab's log-odds are plain floats that never saturate in practice; this bound keeps float
// arithmetic finite without ever binding (p = 1 - 4e-44).
constexpr float kUnclamped = 100.0f;

}  // namespace

ScanInserterOptions ScanInserterOptions::Default() { return {}; }

ScanInserterOptions ScanInserterOptions::Lab() {
  ScanInserterOptions options;
  options.hit_log_odds = 1.0f;    // ALPHA
  options.miss_log_odds = -1.0f;  // BETA
  options.min_log_odds = -kUnclamped;
  options.max_log_odds = kUnclamped;
  options.obstacle_cells = 3;  // NUM_PTS_OBSTACLE
  options.once_per_scan = false;
  options.clear_no_return = false;
  options.ray_walk = RayWalk::kBresenham;
  return options;
}

ScanInserterOptions ScanInserterOptions::Preset(const std::string& name) {
  if (name == "default") return Default();
  if (name == "lab") return Lab();
  throw std::invalid_argument("unknown mapper preset '" + name + "' (default or lab)");
}

ScanInserter::ScanInserter(const ScanInserterOptions& options) : options_(options) {}

void ScanInserter::Walk(const OccupancyGrid& grid, double x0, double y0, double x1, double y1) {
  cells_.clear();
  double gx0, gy0, gx1, gy1;
  grid.ToGrid(x0, y0, gx0, gy0);
  grid.ToGrid(x1, y1, gx1, gy1);
  if (options_.ray_walk == RayWalk::kExact) {
    TraceRay(gx0, gy0, gx1, gy1, cells_);
  } else {
    BresenhamLine({static_cast<int>(std::floor(gx0)), static_cast<int>(std::floor(gy0))},
                  {static_cast<int>(std::floor(gx1)), static_cast<int>(std::floor(gy1))}, cells_);
  }
}

void ScanInserter::Insert(const LaserScan& scan, const Pose2& sensor, OccupancyGrid& grid,
                          const Pose2* sensor_end) {
  const std::size_t cell_count = static_cast<std::size_t>(grid.width()) * grid.height();
  if (stamp_.size() != cell_count) {
    stamp_.assign(cell_count, 0);
    scan_id_ = 0;
  }
  if (++scan_id_ == 0) {  // wrapped: start the stamps afresh
    std::fill(stamp_.begin(), stamp_.end(), 0);
    scan_id_ = 1;
  }
  const int n = static_cast<int>(scan.ranges_m.size());
  const double yaw_change = sensor_end ? WrapAngle(sensor_end->yaw_rad - sensor.yaw_rad) : 0.0;

  // Classify every beam and find its end point.
  struct Beam {
    double x0, y0, x1, y1;
    bool hit;
  };
  std::vector<Beam> beams;
  beams.reserve(n);
  for (int i = 0; i < n; ++i) {
    const float r = scan.ranges_m[i];
    if (std::isnan(r) || r <= scan.range_min_m) continue;  // no reading (0.0 included)
    const bool hit = r < scan.range_max_m;
    if (!hit && !options_.clear_no_return) continue;
    const double length = hit ? r : scan.range_max_m;
    Pose2 pose = sensor;
    if (sensor_end != nullptr && n > 1) {
      const double f = static_cast<double>(i) / (n - 1);
      pose = {sensor.x_m + f * (sensor_end->x_m - sensor.x_m),
              sensor.y_m + f * (sensor_end->y_m - sensor.y_m), sensor.yaw_rad + f * yaw_change};
    }
    const double angle = pose.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
    beams.push_back({pose.x_m, pose.y_m, pose.x_m + length * std::cos(angle),
                     pose.y_m + length * std::sin(angle), hit});
  }

  const int k = options_.obstacle_cells;
  const auto update = [&](const Cell& cell, float delta, bool dedupe) {
    if (!grid.Contains(cell.x, cell.y)) return;
    const int index = grid.Index(cell.x, cell.y);
    if (dedupe) {
      if (stamp_[index] == scan_id_) return;
      stamp_[index] = scan_id_;
    }
    grid.Update(index, delta);
    ++cell_updates_;
  };
  if (options_.once_per_scan) {
    // Occupied first, so that a cell some beam ends in is never freed by another in this scan.
    for (const Beam& beam : beams) {
      if (!beam.hit) continue;
      Walk(grid, beam.x0, beam.y0, beam.x1, beam.y1);
      const int first = std::max(0, static_cast<int>(cells_.size()) - k);
      for (std::size_t c = first; c < cells_.size(); ++c)
        update(cells_[c], options_.hit_log_odds, true);
    }
    for (const Beam& beam : beams) {
      Walk(grid, beam.x0, beam.y0, beam.x1, beam.y1);
      const int free_end = beam.hit ? std::max(0, static_cast<int>(cells_.size()) - k)
                                    : static_cast<int>(cells_.size());
      for (int c = 0; c < free_end; ++c) update(cells_[c], options_.miss_log_odds, true);
    }
    return;
  }
  // Beam by beam, as the lab's ray_trace_update: free cells first, then the obstacle cells.
  for (const Beam& beam : beams) {
    Walk(grid, beam.x0, beam.y0, beam.x1, beam.y1);
    const int free_end = beam.hit ? std::max(0, static_cast<int>(cells_.size()) - k)
                                  : static_cast<int>(cells_.size());
    for (int c = 0; c < free_end; ++c) update(cells_[c], options_.miss_log_odds, false);
    for (std::size_t c = free_end; c < cells_.size(); ++c) {
      update(cells_[c], options_.hit_log_odds, false);
    }
  }
}

}  // namespace odolab::mapper
