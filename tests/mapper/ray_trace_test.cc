// Tests for mapper/ray_trace.h: literal tables, and the two walks against each other.
#include "mapper/ray_trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

namespace odolab::mapper {
namespace {

std::vector<Cell> Bresenham(Cell a, Cell b) {
  std::vector<Cell> out;
  BresenhamLine(a, b, out);
  return out;
}

std::vector<Cell> Trace(double x0, double y0, double x1, double y1) {
  std::vector<Cell> out;
  TraceRay(x0, y0, x1, y1, out);
  return out;
}

// skimage.draw.line(r0=0, c0=0, r1=2, c1=5) returns rr [0 0 1 1 2 2], cc [0 1 2 3 4 5]: with
// x = column, y = row, these cells (worked by hand from skimage's _draw.pyx).
TEST(RayTraceTest, BresenhamMatchesSkimageLine) {
  EXPECT_EQ(Bresenham({0, 0}, {5, 2}),
            (std::vector<Cell>{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}}));
  // Steep: line(0, 0, 3, 1) -> rr [0 1 2 3], cc [0 0 1 1].
  EXPECT_EQ(Bresenham({0, 0}, {1, 3}), (std::vector<Cell>{{0, 0}, {0, 1}, {1, 2}, {1, 3}}));
  // The docstring's example line(1, 1, 8, 8): the diagonal.
  const std::vector<Cell> diagonal = Bresenham({1, 1}, {8, 8});
  ASSERT_EQ(diagonal.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(diagonal[i], (Cell{1 + i, 1 + i}));
  // Backwards, and a single cell.
  EXPECT_EQ(Bresenham({3, 0}, {0, 0}), (std::vector<Cell>{{3, 0}, {2, 0}, {1, 0}, {0, 0}}));
  EXPECT_EQ(Bresenham({4, 4}, {4, 4}), (std::vector<Cell>{{4, 4}}));
}

TEST(RayTraceTest, ExactTraversalVisitsEveryCellTheSegmentCrosses) {
  // From (0.5, 0.2) to (3.5, 1.2): slope 1/3 crosses y = 1 at x = 2.9, inside column 2.
  EXPECT_EQ(Trace(0.5, 0.2, 3.5, 1.2), (std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {3, 1}}));
  // Negative directions.
  EXPECT_EQ(Trace(0.5, 0.5, -1.5, -0.2), (std::vector<Cell>{{0, 0}, {-1, 0}, {-1, -1}, {-2, -1}}));
  // Axis-parallel, and inside one cell.
  EXPECT_EQ(Trace(0.2, 0.5, 2.7, 0.5), (std::vector<Cell>{{0, 0}, {1, 0}, {2, 0}}));
  EXPECT_EQ(Trace(0.2, 0.2, 0.7, 0.9), (std::vector<Cell>{{0, 0}}));
}

// Between random points: both walks start and end in the same cells; the exact walk is
// 4-connected with |dx| + |dy| + 1 cells, each of which the segment really crosses; Bresenham is
// 8-connected with max(|dx|, |dy|) + 1 cells, each within a cell of the segment.
TEST(RayTraceTest, TheTwoWalksAgreeWhereTheyShould) {
  std::mt19937 random(7);  // test data only: the walks themselves are deterministic
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double x0 = coordinate(random), y0 = coordinate(random);
    const double x1 = coordinate(random), y1 = coordinate(random);
    const Cell start{static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))};
    const Cell end{static_cast<int>(std::floor(x1)), static_cast<int>(std::floor(y1))};
    const std::vector<Cell> exact = Trace(x0, y0, x1, y1);
    const std::vector<Cell> line = Bresenham(start, end);
    ASSERT_EQ(exact.front(), start);
    ASSERT_EQ(exact.back(), end);
    ASSERT_EQ(line.front(), start);
    ASSERT_EQ(line.back(), end);
    const int dx = std::abs(end.x - start.x), dy = std::abs(end.y - start.y);
    ASSERT_EQ(static_cast<int>(exact.size()), dx + dy + 1);
    ASSERT_EQ(static_cast<int>(line.size()), std::max(dx, dy) + 1);
    const double length = std::hypot(x1 - x0, y1 - y0);
    for (std::size_t i = 0; i < exact.size(); ++i) {
      if (i > 0) {
        ASSERT_EQ(std::abs(exact[i].x - exact[i - 1].x) + std::abs(exact[i].y - exact[i - 1].y), 1);
      }
      // The segment's distance to the cell centre is at most half a cell diagonal.
      const double cx = exact[i].x + 0.5 - x0, cy = exact[i].y + 0.5 - y0;
      const double across = std::abs(cx * (y1 - y0) - cy * (x1 - x0)) / length;
      ASSERT_LE(across, std::sqrt(0.5) + 1e-9);
    }
    for (std::size_t i = 1; i < line.size(); ++i) {
      ASSERT_LE(std::max(std::abs(line[i].x - line[i - 1].x), std::abs(line[i].y - line[i - 1].y)),
                1);
    }
  }
}

}  // namespace
}  // namespace odolab::mapper
