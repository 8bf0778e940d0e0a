// OccupancyGrid: log-odds cells over a rectangle of the map frame.
//
// Grid convention (as everywhere in odolab): cell (ix, iy) has ix along the grid's x axis and iy
// along its y axis; 'origin' is the map-frame pose of the lower-left corner of cell (0, 0) (its
// yaw turns the grid, as the lab's map is aligned with the robot's start heading). A cell that no
// beam has touched is unknown (log_odds() returns NaN).
//
// Memory: the cells are one array (an update touches one cache line, not two) allocated on first
// touch (mapper/zero_pages.h), so a grid costs memory for the pages its scans touched, not for
// its bounding box. To that end an unknown cell is stored as +0.0, which an untouched page reads
// as, and a known log-odds of zero as -0.0; every update stores -0.0 for a zero result. The array
// is square tiles of 32 x 32 cells, each one 4 KiB page (the tiles row-major from cell (0, 0),
// the cells row-major within a tile), so what a scan costs is the area it saw whichever way the
// robot drives: a page of rows of the grid would cost a page of each row a corridor along y
// crosses. Index(ix, iy) is the cell's place; the last tile of a row or column is padded.
#ifndef ODOLAB_MAPPER_OCCUPANCY_GRID_H_
#define ODOLAB_MAPPER_OCCUPANCY_GRID_H_

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/base/occupancy_values.h"
#include "mapper/zero_pages.h"

namespace odolab::mapper {

class OccupancyGrid {
 public:
  // A width x height grid of 'resolution_m' cells; log-odds are clamped to [min, max]. With
  // Storage::kDense every page is touched at once (the reference: a plain array's memory).
  // Throws std::length_error when its tiles hold more cells than an int counts.
  OccupancyGrid(int width, int height, double resolution_m, const base::Pose2& origin,
                float min_log_odds, float max_log_odds, Storage storage = Storage::kOnFirstTouch);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  const base::Pose2& origin() const { return origin_; }
  float min_log_odds() const { return min_log_odds_; }
  float max_log_odds() const { return max_log_odds_; }

  // Returns the point 'p' (map frame) in grid units: cell (i, j) spans [i, i+1) x [j, j+1).
  void ToGrid(double x_m, double y_m, double& gx, double& gy) const {
    const double dx = x_m - origin_.x_m;
    const double dy = y_m - origin_.y_m;
    gx = (cos_ * dx + sin_ * dy) / resolution_m_;
    gy = (-sin_ * dx + cos_ * dy) / resolution_m_;
  }
  // The cosine and sine of the origin's yaw, as ToGrid uses them.
  double cos_yaw() const { return cos_; }
  double sin_yaw() const { return sin_; }
  // Returns the map-frame centre of cell (ix, iy).
  void CellCenter(int ix, int iy, double& x_m, double& y_m) const;
  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }

  // The tiles: kTileSide x kTileSide cells, kTileCells floats, one 4 KiB page.
  static constexpr int kTileShift = 5;
  static constexpr int kTileSide = 1 << kTileShift;
  static constexpr int kTileCells = kTileSide * kTileSide;
  // The place of cell (ix, iy) in the array: its tile's first cell plus its place in the tile,
  // the sum of a part of ix and a part of iy, so a walk may add them from its own coordinates.
  // With ix = 32 a + b and iy = 32 c + d: 1024 a + b, and c (tiles across) 1024 + 32 d.
  int Index(int ix, int iy) const { return ColumnPart(ix) + RowPart(iy); }
  static int ColumnPart(int ix) { return ix + (ix >> kTileShift) * (kTileCells - kTileSide); }
  int RowPart(int iy) const {
    return iy * kTileSide + (iy >> kTileShift) * (tile_row_cells_ - kTileCells);
  }
  // The size of the array Index places cells in: whole tiles, so at least width x height.
  std::size_t index_count() const { return log_odds_.size(); }
  // The same parts looked up (a walk's fast path): ColumnPart(ix) for 0 <= ix < width, RowPart(iy)
  // for 0 <= iy < height; each table has a spare element before and after, so that a pointer
  // walked one step past either end is still within it.
  const int* column_parts() const { return column_parts_.data() + 1; }
  const int* row_parts() const { return row_parts_.data() + 1; }

  // Adds 'delta' to the log-odds of cell 'index' (0 if unobserved), clamped.
  void Update(int index, float delta) {
    float& l = log_odds_[index];
    l = Known(Clamp(l + delta));  // an unobserved +0.0 adds as 0
  }
  // 'l', or -0.0 for a zero (+0.0 is "unobserved").
  static float Known(float l) { return l == 0.0f ? -0.0f : l; }
  // Returns the log-odds of cell 'index'; NaN if no beam has touched it.
  float log_odds(int index) const {
    return observed(index) ? log_odds_[index] : std::numeric_limits<float>::quiet_NaN();
  }
  bool observed(int index) const { return !IsUnobservedBits(log_odds_[index]); }
  static bool IsUnobservedBits(float stored) { return std::bit_cast<std::uint32_t>(stored) == 0; }
  float Clamp(float l) const { return std::min(std::max(l, min_log_odds_), max_log_odds_); }
  // Returns the probability of occupancy of cell 'index' (0.5 if unobserved).
  double Probability(int index) const;

  // Raw cells for the scan inserter's fast path (Update's semantics and storage, without the
  // call: +0.0 unobserved, -0.0 a known zero).
  float* log_odds_data() { return log_odds_.data(); }
  // The bytes of the cells' pages in memory.
  std::size_t ResidentBytes() const { return log_odds_.ResidentBytes(); }
  Storage storage() const { return log_odds_.storage(); }

  // Returns nav_msgs/OccupancyGrid values (row-major from cell (0, 0)): -1 unobserved, else
  // round(100 p).
  base::OccupancyValues ToValues() const;

 private:
  int width_;
  int height_;
  double resolution_m_;
  base::Pose2 origin_;
  double cos_;
  double sin_;
  float min_log_odds_;
  float max_log_odds_;
  int tile_row_cells_;  // the cells of a row of tiles
  std::vector<int> column_parts_, row_parts_;
  ZeroPages<float> log_odds_;
};

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_OCCUPANCY_GRID_H_
