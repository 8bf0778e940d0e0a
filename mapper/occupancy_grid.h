// OccupancyGrid: log-odds cells over a rectangle of the map frame.
//
// Grid convention (as everywhere in odolab): cell (ix, iy) has ix along the grid's x axis and iy
// along its y axis; 'origin' is the map-frame pose of the lower-left corner of cell (0, 0) (its
// yaw turns the grid, as the lab's map is aligned with the robot's start heading); cells are
// row-major from (0, 0). A cell that no beam has touched is unknown: its log-odds are NaN (one
// array, so an update touches one cache line, not two).
#ifndef ODOLAB_MAPPER_OCCUPANCY_GRID_H_
#define ODOLAB_MAPPER_OCCUPANCY_GRID_H_

#include <algorithm>
#include <cstdint>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/base/occupancy_values.h"

namespace odolab::mapper {

class OccupancyGrid {
 public:
  // A width x height grid of 'resolution_m' cells; log-odds are clamped to [min, max].
  OccupancyGrid(int width, int height, double resolution_m, const base::Pose2& origin,
                float min_log_odds, float max_log_odds);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  const base::Pose2& origin() const { return origin_; }
  float min_log_odds() const { return min_log_odds_; }
  float max_log_odds() const { return max_log_odds_; }

  // Returns the point 'p' (map frame) in grid units: cell (i, j) spans [i, i+1) x [j, j+1).
  void ToGrid(double x_m, double y_m, double& gx, double& gy) const;
  // Returns the map-frame centre of cell (ix, iy).
  void CellCenter(int ix, int iy, double& x_m, double& y_m) const;
  bool Contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  int Index(int ix, int iy) const { return iy * width_ + ix; }

  // Adds 'delta' to the log-odds of cell 'index' (0 if unobserved), clamped.
  void Update(int index, float delta) {
    float& l = log_odds_[index];
    l = Clamp((l == l ? l : 0.0f) + delta);  // l != l: NaN, unobserved
  }
  // Returns the log-odds of cell 'index'; NaN if no beam has touched it.
  float log_odds(int index) const { return log_odds_[index]; }
  bool observed(int index) const { return log_odds_[index] == log_odds_[index]; }
  float Clamp(float l) const { return std::min(std::max(l, min_log_odds_), max_log_odds_); }
  // Returns the probability of occupancy of cell 'index' (0.5 if unobserved).
  double Probability(int index) const;

  // Raw cells for the scan inserter's fast path (Update's semantics, without the call).
  float* log_odds_data() { return log_odds_.data(); }

  // Returns nav_msgs/OccupancyGrid values: -1 unobserved, else round(100 p).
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
  std::vector<float> log_odds_;
};

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_OCCUPANCY_GRID_H_
