// ScanMatcher: the pose of a scan against the map built so far, found in two stages as in
// Cartographer's local SLAM (Hess et al., "Real-Time Loop Closure in 2D LIDAR SLAM", ICRA 2016):
//
// 1. A correlative search (Olson, "Real-Time Correlative Scan Matching", ICRA 2009; Cartographer's
//    RealTimeCorrelativeScanMatcher2D) over a window around the predicted pose: every angle of
//    the window at the step that moves the farthest point by about one cell, every translation
//    at one cell; each candidate scored by the mean likelihood of the cells its points fall in,
//    times exp(-(w_t |dt|^2 + w_r dyaw^2)) so that the nearer of two equal fits wins.
// 2. A Gauss-Newton refinement (as Hector SLAM: Kohlbrecher et al., SSRR 2011) of
//    sum_i (1 - L(T p_i))^2 on the bilinear interpolation of the likelihood grid L.
//
// The likelihood grid (LikelihoodField) is the map smoothed: L = exp(-d^2 / (2 sigma^2)), d the
// distance to the nearest cell the map holds occupied (log-odds > 0), over a window of the map
// (a likelihood field: Thrun, Burgard & Fox, "Probabilistic Robotics", sec. 6.4).
//
// Poses here are of the sensor (base_scan) in the map frame; points are the scan's returns in the
// sensor frame at the scan's first beam (ScanPoints de-skews them).
#ifndef ODOLAB_MAPPER_SCAN_MATCHER_H_
#define ODOLAB_MAPPER_SCAN_MATCHER_H_

#include <Eigen/Core>
#include <vector>

#include "mapper/base/messages.h"
#include "mapper/occupancy_grid.h"

namespace odolab::mapper {

// The returns of 'scan' as points in the frame of 'sensor' (the sensor pose at beam 0). With
// 'sensor_end' (the pose at the last beam) each beam is placed at the pose interpolated at its
// own time, as ScanInserter places it, so the points are the de-skewed scan.
std::vector<Eigen::Vector2d> ScanPoints(const base::LaserScan& scan, const base::Pose2& sensor,
                                        const base::Pose2* sensor_end = nullptr);

// A smoothed likelihood grid over a window of an OccupancyGrid (same cells, same frame).
class LikelihoodField {
 public:
  // The window of cells [x0, x0 + width) x [y0, y0 + height) of 'grid' (clipped to it); 'sigma_m'
  // the smoothing. Outside the window, or with no occupied cell, the likelihood is 0.
  LikelihoodField(const OccupancyGrid& grid, int x0, int y0, int width, int height, double sigma_m);

  // The likelihood of the cell (ix, iy) of the grid (0 outside the window).
  double AtCell(int ix, int iy) const {
    const int x = ix - x0_;
    const int y = iy - y0_;
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0;
    return values_[static_cast<std::size_t>(y) * width_ + x];
  }
  // The bilinear interpolation at grid coordinates (gx, gy) between cell centres, and its
  // gradient in grid units.
  double Interpolate(double gx, double gy, double& d_gx, double& d_gy) const;

  int occupied_cells() const { return occupied_cells_; }
  const OccupancyGrid& grid() const { return *grid_; }

 private:
  const OccupancyGrid* grid_;
  int x0_, y0_, width_, height_;
  int occupied_cells_ = 0;
  std::vector<double> values_;
};

struct ScanMatcherOptions {
  double linear_window_m = 0.1;     // the search: +- this in x and y around the prediction
  double angular_window_rad = 0.2;  // and +- this in yaw
  double translation_weight = 0.1;  // w_t, per m^2
  double rotation_weight = 0.1;     // w_r, per rad^2
  double sigma_m = 0.05;            // the likelihood grid's smoothing
  int max_iterations = 10;          // Gauss-Newton
  double min_score = 0.3;           // a match whose correlative mean likelihood is below this is
                                    // not accepted (the prediction is kept)
  int min_points = 20;              // fewer returns than this: no match
};

struct ScanMatch {
  bool matched = false;  // false: the prediction was kept (too few points, too poor a fit)
  base::Pose2 pose;      // the sensor pose found (the prediction when not matched)
  double correlative_score = 0.0;  // the best candidate's mean likelihood (before weighting)
  double score = 0.0;              // the mean likelihood after the refinement
  int iterations = 0;
  // The refinement's covariance: the residual variance times (J^T J)^-1, in (x, y, yaw).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& options);

  // The likelihood field this matcher uses for a scan predicted at 'sensor' with range limit
  // 'range_max_m': the window of 'grid' the search can reach.
  LikelihoodField Field(const OccupancyGrid& grid, const base::Pose2& sensor,
                        double range_max_m) const;

  // Matches 'points' (sensor frame) around 'predicted' against 'field'.
  ScanMatch Match(const std::vector<Eigen::Vector2d>& points, const base::Pose2& predicted,
                  const LikelihoodField& field) const;

  // The correlative stage alone, the fast way (points turned once per angle and cast to cells,
  // every translation an integer shift of them): the best candidate and its score.
  base::Pose2 CorrelativeSearch(const std::vector<Eigen::Vector2d>& points,
                                const base::Pose2& predicted, const LikelihoodField& field,
                                double& score) const;
  // The same search the plain way (every candidate pose applied to every point, its cell looked
  // up): the reference CorrelativeSearch is tested against.
  base::Pose2 CorrelativeSearchReference(const std::vector<Eigen::Vector2d>& points,
                                         const base::Pose2& predicted, const LikelihoodField& field,
                                         double& score) const;
  // The Gauss-Newton refinement from 'start'.
  ScanMatch Refine(const std::vector<Eigen::Vector2d>& points, const base::Pose2& start,
                   const LikelihoodField& field) const;

  // The angular step of the search for a scan whose farthest point is 'max_range_m' away on a
  // grid of 'resolution_m' cells (Olson's: the farthest point moves by about one cell).
  static double AngularStep(double max_range_m, double resolution_m);

  const ScanMatcherOptions& options() const { return options_; }

 private:
  // The search's angular step and its half-widths in steps and in cells, for 'points' on a grid
  // of 'resolution' cells.
  struct SearchWindow {
    double step;
    int angles, shifts;
  };
  SearchWindow Window(const std::vector<Eigen::Vector2d>& points, double resolution) const;

  ScanMatcherOptions options_;
};

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_SCAN_MATCHER_H_
