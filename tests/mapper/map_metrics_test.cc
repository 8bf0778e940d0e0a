// Tests for mapper/map_metrics.h and mapper/distance_transform.h.
#include "mapper/map_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mapper/distance_transform.h"

namespace odolab::mapper {
namespace {

// A 20 x 10 truth: free, with a wall 2 cells thick along x = 10, 11 (columns), outside beyond.
base::OccupancyValues Truth() {
  base::OccupancyValues t;
  t.width = 20;
  t.height = 10;
  t.resolution_m = 0.05;
  t.data.assign(200, base::OccupancyValues::kFree);
  for (int y = 0; y < 10; ++y) {
    for (int x = 10; x < 20; ++x) {
      t.data[y * 20 + x] =
          x < 12 ? base::OccupancyValues::kOccupied : base::OccupancyValues::kUnknown;
    }
  }
  return t;
}

// What an ideal mapper would see: free up to the wall's face (column 10 occupied), unknown behind.
base::OccupancyValues Ideal(int wall_column = 10) {
  base::OccupancyValues e = Truth();
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 20; ++x) {
      e.data[y * 20 + x] = x < wall_column ? 0 : (x == wall_column ? 100 : -1);
    }
  }
  return e;
}

TEST(MapMetricsTest, AnIdealMapScoresPerfectly) {
  const MapMetrics m = CompareMaps(Ideal(), Truth());
  EXPECT_EQ(m.truth_surface_cells, 10);  // only column 10 touches free space
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
  EXPECT_DOUBLE_EQ(m.occupied.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.occupied.recall, 1.0);
  EXPECT_DOUBLE_EQ(m.occupied.f1, 1.0);
  EXPECT_DOUBLE_EQ(m.occupied.iou, 1.0);
  EXPECT_DOUBLE_EQ(m.free_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(m.chamfer_m, 0.0);
}

TEST(MapMetricsTest, AWallOneCellOffIsWrongExactlyAndRightWithinOneCell) {
  const MapMetrics m = CompareMaps(Ideal(9), Truth());  // the wall drawn a cell too near
  EXPECT_DOUBLE_EQ(m.occupied.precision, 0.0);
  EXPECT_DOUBLE_EQ(m.occupied.recall, 0.0);
  EXPECT_DOUBLE_EQ(m.occupied_tol1.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.occupied_tol1.recall, 1.0);
  EXPECT_NEAR(m.chamfer_m, 0.05, 1e-12);  // one cell
  // Of the 10 free columns and the surface column, the estimate knows the free ones (column 9
  // as occupied) but not the surface (column 10, unknown to it).
  EXPECT_NEAR(m.coverage, 100.0 / 110.0, 1e-12);
}

TEST(MapMetricsTest, HalfAMapCoversHalf) {
  base::OccupancyValues e = Ideal();
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 20; ++x) e.data[y * 20 + x] = -1;
  }
  const MapMetrics m = CompareMaps(e, Truth());
  EXPECT_DOUBLE_EQ(m.coverage, 0.5);
  EXPECT_DOUBLE_EQ(m.occupied.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.occupied.recall, 0.5);
  EXPECT_NEAR(m.occupied.f1, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.occupied.iou, 0.5, 1e-12);
}

TEST(MapMetricsTest, FalseFreeCellsLowerTheFreeAccuracy) {
  base::OccupancyValues e = Ideal();
  for (int y = 0; y < 10; ++y) e.data[y * 20 + 10] = 0;  // the wall's face called free
  const MapMetrics m = CompareMaps(e, Truth());
  EXPECT_NEAR(m.free_accuracy, 100.0 / 110.0, 1e-12);
  EXPECT_EQ(m.estimate_occupied_cells, 0);
}

TEST(MapMetricsTest, ObstacleCellsInsideAWallAreRightEvenWhereUnobservable) {
  // The wall's face (column 10) is observable, its inside (11) is not, nor what lies beyond.
  std::vector<std::uint8_t> observable(200, 0);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x <= 10; ++x) observable[y * 20 + x] = 1;
  }
  base::OccupancyValues e = Ideal();
  for (int y = 0; y < 10; ++y) e.data[y * 20 + 11] = 100;  // drawn two cells thick, into the wall
  MapMetrics m = CompareMaps(e, Truth(), &observable);
  EXPECT_DOUBLE_EQ(m.occupied.precision, 1.0);
  EXPECT_DOUBLE_EQ(m.occupied.recall, 1.0);
  EXPECT_EQ(m.truth_surface_cells, 10);
  // Past the wall (column 12, outside the world) an obstacle cell is wrong.
  for (int y = 0; y < 10; ++y) e.data[y * 20 + 12] = 100;
  m = CompareMaps(e, Truth(), &observable);
  EXPECT_NEAR(m.occupied.precision, 20.0 / 30.0, 1e-12);
  // Unobservable free space still does not count towards coverage: the ideal map, with the
  // free half y >= 5 masked out, covers all that remains.
  for (int y = 5; y < 10; ++y) {
    for (int x = 0; x < 20; ++x) observable[y * 20 + x] = 0;
  }
  EXPECT_DOUBLE_EQ(CompareMaps(Ideal(), Truth(), &observable).coverage, 1.0);
}

TEST(MapMetricsTest, GridsMustMatch) {
  base::OccupancyValues e = Ideal();
  e.resolution_m = 0.1;
  EXPECT_THROW(CompareMaps(e, Truth()), std::invalid_argument);
}

// The exact transform against the brute-force nearest marked cell.
TEST(DistanceTransformTest, MatchesBruteForce) {
  std::mt19937 random(3);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 7 + trial, h = 5 + trial / 2;
    std::vector<std::uint8_t> marked(w * h);
    for (auto& m : marked) m = random() % 9 == 0;
    const std::vector<double> d = DistanceTransform(marked, w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double best = INFINITY;
        for (int v = 0; v < h; ++v) {
          for (int u = 0; u < w; ++u) {
            if (marked[v * w + u]) best = std::min(best, std::hypot(u - x, v - y));
          }
        }
        ASSERT_NEAR(d[y * w + x], best, 1e-9) << trial << " " << x << "," << y;
      }
    }
  }
}

TEST(TrajectoryErrorTest, AConstantOffsetIsTheRmseAndTheFinalError) {
  std::vector<StampedPose> truth, estimate;
  for (int k = 0; k <= 10; ++k) {
    truth.push_back({k * 1.0, {k * 0.1, 0.0, 0.0}});
    estimate.push_back({k * 1.0 + 0.5, {k * 0.1 + 0.05, 0.3, 0.0}});  // between truth samples
  }
  const TrajectoryError e = CompareTrajectories(estimate, truth);
  EXPECT_EQ(e.samples, 10);  // the last estimate (10.5 s) is past the truth
  EXPECT_NEAR(e.ate_rmse_m, 0.3, 1e-12);
  EXPECT_NEAR(e.final_position_error_m, 0.3, 1e-12);
}

}  // namespace
}  // namespace odolab::mapper
