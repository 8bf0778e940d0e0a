// Tests for mapper/ray_trace.h: literal tables, and the two walks against each other.
#include "mapper/ray_trace.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <vector>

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

// The claim behind the README's "coverable" share of the `default` preset's visits (and
// tools/bench/walk_limits.h): near a sensor, adjacent beams cover every cell. A cell whose centre
// lies in the wedge between two adjacent beams (gap g < pi) within 1 / (2 sin(g / 2)) of the
// sensor has the angularly nearer beam pass within half a cell of its centre (the nearer is at
// most g / 2 off), so through the cell, if that beam's free part reaches past it. Held against
// the exact walk on fans of beams with random gaps, lengths and origins, cell by cell.
TEST(RayTraceTest, AdjacentBeamsCoverEveryCellNearTheirOrigin) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr double kHalfDiagonal = 0.70710678118654752, kMargin = 0.01;
  std::int64_t checked = 0;
  for (int fan = 0; fan < 60; ++fan) {
    const double ox = 500.0 + unit(rng), oy = 500.0 + unit(rng);
    struct Beam {
      double angle, free_length;
    };
    std::vector<Beam> beams;
    std::vector<std::uint8_t> visited(1024 * 1024, 0);  // cells (0..1023)^2; the fans stay inside
    const auto at = [&](int ix, int iy) -> std::uint8_t& { return visited[iy * 1024 + ix]; };
    std::vector<Cell> cells;
    const double step = (fan % 4 == 0 ? 0.5 : 1.0) * M_PI / 180.0;
    for (double a = unit(rng) * step; a < 2 * M_PI; a += step) {
      if (unit(rng) < 0.05) continue;  // a beam that gave no reading: a wider gap
      const bool hit = unit(rng) < 0.9;
      const double length = 3.0 + 67.0 * unit(rng);  // cells
      cells.clear();
      TraceRay(ox, oy, ox + length * std::cos(a), oy + length * std::sin(a), cells);
      if (hit) cells.pop_back();  // the end cell is the obstacle, not free
      for (const Cell& c : cells) at(c.x, c.y) = 1;
      beams.push_back({a, length - (hit ? 2.0 * kHalfDiagonal : 0.0)});
    }
    const int n = static_cast<int>(beams.size());
    for (int b = 0; b < n; ++b) {
      const Beam& from = beams[b];
      const Beam& to = beams[(b + 1) % n];
      const double gap = std::remainder(to.angle - from.angle, 2 * M_PI);
      const double g = gap < 0.0 ? gap + 2 * M_PI : gap;
      ASSERT_LT(g, M_PI);
      const double radius =
          std::min((1.0 - kMargin) / (2.0 * std::sin(0.5 * g)),
                   std::min(from.free_length, to.free_length) - kHalfDiagonal - kMargin);
      if (radius <= 0.0) continue;
      // The wedge's box: the sensor and the arc's ends and middle, grown by the arc's bulge.
      double x_lo = ox, x_hi = ox, y_lo = oy, y_hi = oy;
      for (const double a : {from.angle, from.angle + 0.5 * g, from.angle + g}) {
        x_lo = std::min(x_lo, ox + radius * std::cos(a));
        x_hi = std::max(x_hi, ox + radius * std::cos(a));
        y_lo = std::min(y_lo, oy + radius * std::sin(a));
        y_hi = std::max(y_hi, oy + radius * std::sin(a));
      }
      const double grow = radius * (1.0 - std::cos(0.5 * g)) + 1.0;
      for (int iy = static_cast<int>(y_lo - grow); iy <= static_cast<int>(y_hi + grow); ++iy) {
        for (int ix = static_cast<int>(x_lo - grow); ix <= static_cast<int>(x_hi + grow); ++ix) {
          const double cx = ix + 0.5 - ox, cy = iy + 0.5 - oy;
          if (std::hypot(cx, cy) > radius) continue;
          double off = std::remainder(std::atan2(cy, cx) - from.angle, 2 * M_PI);
          if (off < 0.0) off += 2 * M_PI;
          if (off > g) continue;  // not in this wedge
          ++checked;
          ASSERT_TRUE(at(ix, iy)) << "fan " << fan << " wedge " << b << " cell " << ix << "," << iy
                                  << " at " << std::hypot(cx, cy) << " of radius " << radius;
        }
      }
    }
  }
  EXPECT_GT(checked, 100000);
}

}  // namespace
}  // namespace odolab::mapper
