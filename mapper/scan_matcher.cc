#include "mapper/scan_matcher.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "mapper/distance_transform.h"

namespace odolab::mapper {
namespace {

// A sensor pose in grid units: a point q (sensor frame, metres) falls at
// R(yaw) q / resolution + (x, y) in grid coordinates.
struct GridPose {
  double x, y, yaw;
};

GridPose ToGridPose(const OccupancyGrid& grid, const base::Pose2& sensor) {
  GridPose g;
  grid.ToGrid(sensor.x_m, sensor.y_m, g.x, g.y);
  g.yaw = sensor.yaw_rad - grid.origin().yaw_rad;
  return g;
}

// The mean of L over the points' bilinear positions under 'pose', and the sum of squared
// residuals (1 - L)^2.
double BilinearCost(const std::vector<Eigen::Vector2d>& points, const base::Pose2& pose,
                    const LikelihoodField& field, double& mean_likelihood) {
  const GridPose g = ToGridPose(field.grid(), pose);
  const double c = std::cos(g.yaw) / field.grid().resolution_m();
  const double s = std::sin(g.yaw) / field.grid().resolution_m();
  double cost = 0.0;
  double sum = 0.0;
  for (const Eigen::Vector2d& q : points) {
    double dx, dy;
    const double l =
        field.Interpolate(c * q.x() - s * q.y() + g.x, s * q.x() + c * q.y() + g.y, dx, dy);
    cost += (1.0 - l) * (1.0 - l);
    sum += l;
  }
  mean_likelihood = points.empty() ? 0.0 : sum / static_cast<double>(points.size());
  return cost;
}

}  // namespace

std::vector<Eigen::Vector2d> ScanPoints(const base::LaserScan& scan, const base::Pose2& sensor,
                                        const base::Pose2* sensor_end) {
  std::vector<Eigen::Vector2d> points;
  const int n = static_cast<int>(scan.ranges_m.size());
  points.reserve(n);
  const double yaw_change =
      sensor_end ? base::WrapAngle(sensor_end->yaw_rad - sensor.yaw_rad) : 0.0;
  for (int i = 0; i < n; ++i) {
    const float r = scan.ranges_m[i];
    if (!base::IsReturn(r, scan)) continue;
    const double a = scan.angle_min_rad + i * scan.angle_increment_rad;
    base::Pose2 beam = sensor;
    if (sensor_end != nullptr && n > 1) {
      // As ScanInserter: the pose interpolated at this beam's share of the revolution.
      const double f = static_cast<double>(i) / (n - 1);
      beam.x_m += f * (sensor_end->x_m - sensor.x_m);
      beam.y_m += f * (sensor_end->y_m - sensor.y_m);
      beam.yaw_rad = sensor.yaw_rad + f * yaw_change;
    }
    const double c = std::cos(beam.yaw_rad + a);
    const double s = std::sin(beam.yaw_rad + a);
    const Eigen::Vector2d world(beam.x_m + r * c, beam.y_m + r * s);
    points.push_back(sensor.ToLocal(world));
  }
  return points;
}

LikelihoodField::LikelihoodField(const OccupancyGrid& grid, int x0, int y0, int width, int height,
                                 double sigma_m)
    : grid_(&grid) {
  x0_ = std::clamp(x0, 0, grid.width());
  y0_ = std::clamp(y0, 0, grid.height());
  width_ = std::clamp(x0 + width, 0, grid.width()) - x0_;
  height_ = std::clamp(y0 + height, 0, grid.height()) - y0_;
  const std::size_t cells = static_cast<std::size_t>(width_) * height_;
  std::vector<std::uint8_t> marked(cells, 0);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const float l = grid.log_odds(grid.Index(x0_ + x, y0_ + y));
      if (l > 0.0f) {  // false for NaN: unobserved
        marked[static_cast<std::size_t>(y) * width_ + x] = 1;
        ++occupied_cells_;
      }
    }
  }
  values_.assign(cells, 0.0);
  if (occupied_cells_ == 0) return;
  const std::vector<double> distance = DistanceTransform(marked, width_, height_);
  const double scale = grid.resolution_m() / sigma_m;
  for (std::size_t i = 0; i < cells; ++i) {
    const double d = distance[i] * scale;
    values_[i] = std::exp(-0.5 * d * d);
  }
}

double LikelihoodField::Interpolate(double gx, double gy, double& d_gx, double& d_gy) const {
  const double u = gx - 0.5;
  const double v = gy - 0.5;
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  d_gx = d_gy = 0.0;
  // Beyond the grid's range of ints: nothing there.
  if (!(std::abs(fu) < 1e9 && std::abs(fv) < 1e9)) return 0.0;
  const int i = static_cast<int>(fu);
  const int j = static_cast<int>(fv);
  const double fx = u - fu;
  const double fy = v - fv;
  const double l00 = AtCell(i, j);
  const double l10 = AtCell(i + 1, j);
  const double l01 = AtCell(i, j + 1);
  const double l11 = AtCell(i + 1, j + 1);
  d_gx = (1.0 - fy) * (l10 - l00) + fy * (l11 - l01);
  d_gy = (1.0 - fx) * (l01 - l00) + fx * (l11 - l10);
  return (1.0 - fx) * (1.0 - fy) * l00 + fx * (1.0 - fy) * l10 + (1.0 - fx) * fy * l01 +
         fx * fy * l11;
}

ScanMatcher::ScanMatcher(const ScanMatcherOptions& options) : options_(options) {}

double ScanMatcher::AngularStep(double max_range_m, double resolution_m) {
  // Olson 2009 / Cartographer: the angle that moves a point at max_range_m by resolution_m.
  if (!(max_range_m > resolution_m)) return 0.5;
  return std::acos(1.0 - resolution_m * resolution_m / (2.0 * max_range_m * max_range_m));
}

LikelihoodField ScanMatcher::Field(const OccupancyGrid& grid, const base::Pose2& sensor,
                                   double range_max_m) const {
  double gx, gy;
  grid.ToGrid(sensor.x_m, sensor.y_m, gx, gy);
  const double reach_m = range_max_m + options_.linear_window_m + 3.0 * options_.sigma_m;
  const double half = std::min(std::ceil(reach_m / grid.resolution_m()) + 2.0, 1e7);
  const double x0 = std::clamp(std::floor(gx) - half, -1e8, 1e8);
  const double y0 = std::clamp(std::floor(gy) - half, -1e8, 1e8);
  const int size = static_cast<int>(2.0 * half + 1.0);
  return LikelihoodField(grid, static_cast<int>(x0), static_cast<int>(y0), size, size,
                         options_.sigma_m);
}

ScanMatcher::SearchWindow ScanMatcher::Window(const std::vector<Eigen::Vector2d>& points,
                                              double resolution) const {
  double max_range = 0.0;
  for (const Eigen::Vector2d& q : points) max_range = std::max(max_range, q.norm());
  const double step = AngularStep(max_range, resolution);
  return {step, static_cast<int>(std::ceil(options_.angular_window_rad / step)),
          static_cast<int>(std::floor(options_.linear_window_m / resolution + 1e-9))};
}

base::Pose2 ScanMatcher::CorrelativeSearch(const std::vector<Eigen::Vector2d>& points,
                                           const base::Pose2& predicted,
                                           const LikelihoodField& field, double& score) const {
  const OccupancyGrid& grid = field.grid();
  const double resolution = grid.resolution_m();
  const auto [step, angles, shifts] = Window(points, resolution);
  const GridPose g = ToGridPose(grid, predicted);
  const double n = static_cast<double>(points.size());
  std::vector<int> cx(points.size()), cy(points.size());
  double best_weighted = -1.0;
  score = 0.0;
  int best_a = 0, best_x = 0, best_y = 0;
  for (int a = -angles; a <= angles; ++a) {
    const double yaw = g.yaw + a * step;
    const double c = std::cos(yaw) / resolution;
    const double s = std::sin(yaw) / resolution;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Eigen::Vector2d& q = points[i];
      cx[i] = static_cast<int>(std::floor(c * q.x() - s * q.y() + g.x));
      cy[i] = static_cast<int>(std::floor(s * q.x() + c * q.y() + g.y));
    }
    const double rotation_cost = options_.rotation_weight * (a * step) * (a * step);
    for (int dy = -shifts; dy <= shifts; ++dy) {
      for (int dx = -shifts; dx <= shifts; ++dx) {
        double sum = 0.0;
        for (std::size_t i = 0; i < points.size(); ++i) sum += field.AtCell(cx[i] + dx, cy[i] + dy);
        const double mean = sum / n;
        const double t2 = (dx * dx + dy * dy) * resolution * resolution;
        const double weighted =
            mean * std::exp(-(options_.translation_weight * t2 + rotation_cost));
        if (weighted > best_weighted) {
          best_weighted = weighted;
          score = mean;
          best_a = a;
          best_x = dx;
          best_y = dy;
        }
      }
    }
  }
  // The shift is along the grid's axes: turned into the map frame.
  const double co = std::cos(grid.origin().yaw_rad);
  const double so = std::sin(grid.origin().yaw_rad);
  const double ox = best_x * resolution;
  const double oy = best_y * resolution;
  return {predicted.x_m + co * ox - so * oy, predicted.y_m + so * ox + co * oy,
          base::WrapAngle(predicted.yaw_rad + best_a * step)};
}

base::Pose2 ScanMatcher::CorrelativeSearchReference(const std::vector<Eigen::Vector2d>& points,
                                                    const base::Pose2& predicted,
                                                    const LikelihoodField& field,
                                                    double& score) const {
  const OccupancyGrid& grid = field.grid();
  const double resolution = grid.resolution_m();
  const auto [step, angles, shifts] = Window(points, resolution);
  const double co = std::cos(grid.origin().yaw_rad);
  const double so = std::sin(grid.origin().yaw_rad);
  double best_weighted = -1.0;
  base::Pose2 best = predicted;
  score = 0.0;
  for (int a = -angles; a <= angles; ++a) {
    for (int dy = -shifts; dy <= shifts; ++dy) {
      for (int dx = -shifts; dx <= shifts; ++dx) {
        const double ox = dx * resolution;
        const double oy = dy * resolution;
        const base::Pose2 candidate{predicted.x_m + co * ox - so * oy,
                                    predicted.y_m + so * ox + co * oy,
                                    predicted.yaw_rad + a * step};
        double sum = 0.0;
        for (const Eigen::Vector2d& q : points) {
          const Eigen::Vector2d p = candidate.Apply(q);
          double gx, gy;
          grid.ToGrid(p.x(), p.y(), gx, gy);
          sum += field.AtCell(static_cast<int>(std::floor(gx)), static_cast<int>(std::floor(gy)));
        }
        const double mean = sum / static_cast<double>(points.size());
        const double weighted =
            mean * std::exp(-(options_.translation_weight * (ox * ox + oy * oy) +
                              options_.rotation_weight * (a * step) * (a * step)));
        if (weighted > best_weighted) {
          best_weighted = weighted;
          score = mean;
          best = candidate;
          best.yaw_rad = base::WrapAngle(best.yaw_rad);
        }
      }
    }
  }
  return best;
}

ScanMatch ScanMatcher::Refine(const std::vector<Eigen::Vector2d>& points, const base::Pose2& start,
                              const LikelihoodField& field) const {
  const OccupancyGrid& grid = field.grid();
  const double resolution = grid.resolution_m();
  const double co = std::cos(grid.origin().yaw_rad);
  const double so = std::sin(grid.origin().yaw_rad);
  ScanMatch match;
  match.pose = start;
  double mean = 0.0;
  double cost = BilinearCost(points, start, field, mean);
  match.score = mean;
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    const base::Pose2& pose = match.pose;
    const GridPose g = ToGridPose(grid, pose);
    const double c = std::cos(g.yaw);
    const double s = std::sin(g.yaw);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (const Eigen::Vector2d& q : points) {
      const double gx = (c * q.x() - s * q.y()) / resolution + g.x;
      const double gy = (s * q.x() + c * q.y()) / resolution + g.y;
      double lx, ly;
      const double l = field.Interpolate(gx, gy, lx, ly);
      // d(grid point)/d(map x, map y) = R(origin)^T / resolution; d/d(yaw) = R'(yaw) q / res.
      const double dgx_dx = co / resolution, dgx_dy = so / resolution;
      const double dgy_dx = -so / resolution, dgy_dy = co / resolution;
      const double dgx_dyaw = (-s * q.x() - c * q.y()) / resolution;
      const double dgy_dyaw = (c * q.x() - s * q.y()) / resolution;
      // r = 1 - L: dr/dxi = -(dL/dg) (dg/dxi).
      const Eigen::Vector3d j(-(lx * dgx_dx + ly * dgy_dx), -(lx * dgx_dy + ly * dgy_dy),
                              -(lx * dgx_dyaw + ly * dgy_dyaw));
      const double r = 1.0 - l;
      h += j * j.transpose();
      b += j * r;
    }
    jtj = h;
    if (!(std::abs(h.determinant()) > 1e-12)) break;
    const Eigen::Vector3d delta = -h.ldlt().solve(b);
    if (!delta.allFinite()) break;
    const base::Pose2 next{pose.x_m + delta.x(), pose.y_m + delta.y(),
                           base::WrapAngle(pose.yaw_rad + delta.z())};
    double next_mean = 0.0;
    const double next_cost = BilinearCost(points, next, field, next_mean);
    if (!(next_cost < cost)) break;
    match.pose = next;
    match.score = next_mean;
    cost = next_cost;
    match.iterations = iteration + 1;
    if (delta.head<2>().norm() < 1e-4 * resolution && std::abs(delta.z()) < 1e-6) break;
  }
  const double dof = std::max(1.0, static_cast<double>(points.size()) - 3.0);
  if (std::abs(jtj.determinant()) > 1e-12) match.covariance = (cost / dof) * jtj.inverse();
  return match;
}

ScanMatch ScanMatcher::Match(const std::vector<Eigen::Vector2d>& points,
                             const base::Pose2& predicted, const LikelihoodField& field) const {
  ScanMatch match;
  match.pose = predicted;
  if (static_cast<int>(points.size()) < options_.min_points || field.occupied_cells() == 0) {
    return match;
  }
  double score = 0.0;
  const base::Pose2 best = CorrelativeSearch(points, predicted, field, score);
  match.correlative_score = score;
  if (!(score >= options_.min_score)) return match;
  ScanMatch refined = Refine(points, best, field);
  refined.correlative_score = score;
  refined.matched = true;
  return refined;
}

}  // namespace odolab::mapper
