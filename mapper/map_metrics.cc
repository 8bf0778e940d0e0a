#include "mapper/map_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mapper/distance_transform.h"

namespace odolab::mapper {
namespace {

bool Occupied(std::int8_t v) { return base::IsOccupied(v); }
bool Free(std::int8_t v) { return base::IsFree(v); }

OccupiedScores Scores(double precision, double recall) {
  OccupiedScores s;
  s.precision = precision;
  s.recall = recall;
  s.f1 = precision + recall > 0.0 ? 2.0 * precision * recall / (precision + recall) : 0.0;
  const double denominator = precision + recall - precision * recall;
  s.iou = denominator > 0.0 ? precision * recall / denominator : 0.0;
  return s;
}

double Ratio(std::int64_t a, std::int64_t b) { return b > 0 ? static_cast<double>(a) / b : 0.0; }

}  // namespace

MapMetrics CompareMaps(const base::OccupancyValues& estimate,
                       const base::OccupancyValues& full_truth,
                       const std::vector<std::uint8_t>* observable) {
  if (estimate.width != full_truth.width || estimate.height != full_truth.height ||
      estimate.resolution_m != full_truth.resolution_m || !(estimate.origin == full_truth.origin)) {
    throw std::invalid_argument("the estimate and the truth must share one grid");
  }
  base::OccupancyValues restricted;
  if (observable != nullptr) {
    if (observable->size() != full_truth.data.size()) {
      throw std::invalid_argument("the observable mask must cover the grid");
    }
    restricted = full_truth;
    for (std::size_t i = 0; i < restricted.data.size(); ++i) {
      if (!(*observable)[i]) restricted.data[i] = base::OccupancyValues::kUnknown;
    }
  }
  const base::OccupancyValues& truth = observable != nullptr ? restricted : full_truth;
  const int w = truth.width;
  const int h = truth.height;
  const auto index = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  const auto any_near = [&](int x, int y, const auto& test) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx >= 0 && ny >= 0 && nx < w && ny < h && test(nx, ny)) return true;
      }
    }
    return false;
  };
  // Precision asks whether a cell the estimate calls occupied is occupied, seen or not: an
  // obstacle cell drawn inside a wall is right. Recall and coverage ask what could be seen.
  const auto truth_occupied = [&](int x, int y) { return Occupied(full_truth.at(x, y)); };
  const auto truth_free = [&](int x, int y) { return Free(truth.at(x, y)); };
  const auto estimate_occupied = [&](int x, int y) { return Occupied(estimate.at(x, y)); };

  std::vector<std::uint8_t> surface(static_cast<std::size_t>(w) * h, 0);
  std::vector<std::uint8_t> estimated(surface.size(), 0);
  MapMetrics m;
  std::int64_t observable_cells = 0, covered = 0;
  std::int64_t precise = 0, precise_tol1 = 0, recalled = 0, recalled_tol1 = 0;
  std::int64_t called_free = 0, called_free_right = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::int8_t t = truth.at(x, y);
      const std::int8_t e = estimate.at(x, y);
      const bool is_surface = Occupied(t) && any_near(x, y, truth_free);
      surface[index(x, y)] = is_surface;
      estimated[index(x, y)] = Occupied(e);
      if (Free(t) || is_surface) {
        ++observable_cells;
        covered += Occupied(e) || Free(e);
      }
      if (Occupied(e)) {
        ++m.estimate_occupied_cells;
        precise += truth_occupied(x, y);
        precise_tol1 += any_near(x, y, truth_occupied);
      }
      if (is_surface) {
        ++m.truth_surface_cells;
        recalled += Occupied(e);
        recalled_tol1 += any_near(x, y, estimate_occupied);
      }
      if (Free(e) && (Free(t) || Occupied(t))) {
        ++called_free;
        called_free_right += Free(t);
      }
    }
  }
  m.coverage = Ratio(covered, observable_cells);
  m.occupied =
      Scores(Ratio(precise, m.estimate_occupied_cells), Ratio(recalled, m.truth_surface_cells));
  m.occupied_tol1 = Scores(Ratio(precise_tol1, m.estimate_occupied_cells),
                           Ratio(recalled_tol1, m.truth_surface_cells));
  m.free_accuracy = Ratio(called_free_right, called_free);

  // Chamfer distance between the estimate's occupied cells and the truth's surface.
  if (m.estimate_occupied_cells > 0 && m.truth_surface_cells > 0) {
    const std::vector<double> to_surface = DistanceTransform(surface, w, h);
    const std::vector<double> to_estimate = DistanceTransform(estimated, w, h);
    double forward = 0.0, backward = 0.0;
    for (std::size_t i = 0; i < surface.size(); ++i) {
      if (estimated[i]) forward += to_surface[i];
      if (surface[i]) backward += to_estimate[i];
    }
    m.chamfer_m = 0.5 * (forward / m.estimate_occupied_cells + backward / m.truth_surface_cells) *
                  truth.resolution_m;
  }
  return m;
}

TrajectoryError CompareTrajectories(const std::vector<StampedPose>& estimate,
                                    const std::vector<StampedPose>& truth) {
  TrajectoryError error;
  if (truth.empty()) return error;
  double sum_squared = 0.0;
  std::size_t j = 0;
  for (const StampedPose& e : estimate) {
    if (e.stamp_s < truth.front().stamp_s || e.stamp_s > truth.back().stamp_s) continue;
    while (j + 1 < truth.size() && truth[j + 1].stamp_s < e.stamp_s) ++j;
    const StampedPose& a = truth[j];
    const StampedPose& b = truth[std::min(j + 1, truth.size() - 1)];
    const double span = b.stamp_s - a.stamp_s;
    const double f = span > 0.0 ? std::clamp((e.stamp_s - a.stamp_s) / span, 0.0, 1.0) : 0.0;
    // Exact at both samples (a + 1 * (b - a) can miss b by a rounding).
    const auto lerp = [f](double from, double to) {
      return f == 1.0 ? to : from + f * (to - from);
    };
    const double x = lerp(a.pose.x_m, b.pose.x_m);
    const double y = lerp(a.pose.y_m, b.pose.y_m);
    const double d = std::hypot(e.pose.x_m - x, e.pose.y_m - y);
    sum_squared += d * d;
    error.final_position_error_m = d;
    ++error.samples;
  }
  if (error.samples > 0) error.ate_rmse_m = std::sqrt(sum_squared / error.samples);
  return error;
}

}  // namespace odolab::mapper
