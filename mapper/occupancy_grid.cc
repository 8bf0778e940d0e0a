#include "mapper/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "mapper/log_odds.h"

namespace odolab::mapper {
namespace {

int Tiles(int cells) { return (cells + OccupancyGrid::kTileSide - 1) / OccupancyGrid::kTileSide; }

// The cells of the whole tiles that cover width x height, checked to fit an int (Index's type).
std::size_t TiledCells(int width, int height) {
  const auto cells = static_cast<std::uint64_t>(Tiles(std::max(width, 0))) *
                     static_cast<std::uint64_t>(Tiles(std::max(height, 0))) *
                     OccupancyGrid::kTileCells;
  if (cells > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
    throw std::length_error("an occupancy grid of " + std::to_string(width) + " x " +
                            std::to_string(height) + " cells: more cells than an int counts");
  }
  return static_cast<std::size_t>(cells);
}

}  // namespace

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
      // One row of tiles, counted (and refused past an int) before the whole array is.
      tile_row_cells_(static_cast<int>(TiledCells(width, std::min(height, 1)))),
      log_odds_(TiledCells(width, height), storage) {
  column_parts_.assign(std::max(width, 0) + 2, 0);
  row_parts_.assign(std::max(height, 0) + 2, 0);
  for (int ix = 0; ix < width; ++ix) column_parts_[ix + 1] = ColumnPart(ix);
  for (int iy = 0; iy < height; ++iy) row_parts_[iy + 1] = RowPart(iy);
}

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
  values.data.resize(static_cast<std::size_t>(width_) * height_);
  std::int8_t* out = values.data.data();
  for (int iy = 0; iy < height_; ++iy) {
    const int row = RowPart(iy);
    for (int ix = 0; ix < width_; ++ix) {
      const int i = row + ColumnPart(ix);
      *out++ =
          observed(i)
              ? static_cast<std::int8_t>(std::lround(100.0 * mapper::Probability(log_odds_[i])))
              : base::OccupancyValues::kUnknown;
    }
  }
  return values;
}

}  // namespace odolab::mapper
