#include "mapper/occupancy_grid.h"

#include <cmath>
#include <limits>

#include "mapper/log_odds.h"

namespace odolab::mapper {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m, const base::Pose2& origin,
                             float min_log_odds, float max_log_odds, Storage storage)
    : width_(width),
      height_(height),
      resolution_m_(resolution_m),
      origin_(origin),
      cos_(std::cos(origin.yaw_rad)),
      sin_(std::sin(origin.yaw_rad)),
      min_log_odds_(min_log_odds),
      max_log_odds_(max_log_odds),
      log_odds_(static_cast<std::size_t>(width) * height, storage) {}

void OccupancyGrid::CellCenter(int ix, int iy, double& x_m, double& y_m) const {
  const double gx = (ix + 0.5) * resolution_m_;
  const double gy = (iy + 0.5) * resolution_m_;
  x_m = origin_.x_m + cos_ * gx - sin_ * gy;
  y_m = origin_.y_m + sin_ * gx + cos_ * gy;
}

double OccupancyGrid::Probability(int index) const {
  return observed(index) ? mapper::Probability(log_odds_[index]) : 0.5;
}

base::OccupancyValues OccupancyGrid::ToValues() const {
  base::OccupancyValues values;
  values.width = width_;
  values.height = height_;
  values.resolution_m = resolution_m_;
  values.origin = origin_;
  values.data.resize(log_odds_.size());
  for (std::size_t i = 0; i < log_odds_.size(); ++i) {
    values.data[i] =
        observed(static_cast<int>(i))
            ? static_cast<std::int8_t>(std::lround(100.0 * mapper::Probability(log_odds_[i])))
            : base::OccupancyValues::kUnknown;
  }
  return values;
}

}  // namespace odolab::mapper
