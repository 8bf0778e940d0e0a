#include "tools/bench/match_scans.h"

#include <cmath>
#include <vector>

#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "mapper/scan_matcher.h"
#include "tools/bench/bench.h"

namespace odolab::tools {
namespace {

const mapper::OccupancyGrid& TurtlebotMap() {
  static const mapper::OccupancyGrid* map = [] {
    const ScanSet& scans = TurtlebotScans();
    const mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Default();
    auto* grid = new mapper::OccupancyGrid(200, 200, 0.05, {-5.0, -5.0, 0.0}, options.min_log_odds,
                                           options.max_log_odds);
    mapper::ScanInserter inserter(options);
    for (std::size_t i = 0; i < scans.scans.size(); ++i) {
      inserter.Insert(scans.scans[i], scans.sensors[i], *grid);
    }
    return grid;
  }();
  return *map;
}

}  // namespace

std::int64_t MatchTurtlebotScans(bool fast, std::int64_t first, std::int64_t count) {
  const ScanSet& scans = TurtlebotScans();
  const mapper::OccupancyGrid& map = TurtlebotMap();
  const mapper::ScanMatcher matcher{mapper::ScanMatcherOptions()};
  const base::Pose2 offset{0.06, -0.02, 0.08};
  std::int64_t recovered = 0;
  for (std::int64_t k = first; k < first + count; ++k) {
    const std::size_t i = static_cast<std::size_t>(k) % scans.scans.size();
    const base::Pose2 predicted = scans.sensors[i].Compose(offset);
    const std::vector<Eigen::Vector2d> points = mapper::ScanPoints(scans.scans[i], predicted);
    const mapper::LikelihoodField field = matcher.Field(map, predicted, scans.scans[i].range_max_m);
    base::Pose2 found;
    if (fast) {
      found = matcher.Match(points, predicted, field).pose;
    } else {
      double score = 0.0;
      const base::Pose2 best = matcher.CorrelativeSearchReference(points, predicted, field, score);
      found = matcher.Refine(points, best, field).pose;
    }
    const base::Pose2 error = scans.sensors[i].Inverse().Compose(found);
    recovered += std::hypot(error.x_m, error.y_m) < 0.01 && std::abs(error.yaw_rad) < 0.005;
  }
  return recovered;
}

}  // namespace odolab::tools
