// Tests for mapper/grid_plan.h: the grid a replay would allocate, sized in closed form first.
#include "mapper/grid_plan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "mapper/occupancy_grid.h"

namespace odolab::mapper {
namespace {

TEST(GridPlanTest, TheGridCoversTheSpanAndItsMarginInWholeCells) {
  // 10 m x 4 m plus 1 m each side, in 5 cm cells: 240 x 120 cells.
  const GridPlan plan = PlanGrid(-2.0, 3.0, 8.0, 7.0, 0.05, 1.0);
  EXPECT_TRUE(plan.fits);
  EXPECT_EQ(plan.width_cells, 240);
  EXPECT_EQ(plan.height_cells, 120);
  EXPECT_DOUBLE_EQ(plan.origin.x_m, -3.0);
  EXPECT_DOUBLE_EQ(plan.origin.y_m, 2.0);
  EXPECT_DOUBLE_EQ(plan.bytes, 240.0 * 120.0 * kReplayBytesPerCell);
  // A partial cell is a whole one.
  EXPECT_EQ(PlanGrid(0, 0, 0.01, 0.01, 0.05, 0.0).width_cells, 1);
}

TEST(GridPlanTest, CellEdgesFallOnWholeMultiplesOfTheResolution) {
  // From -3.954 m less a 1 m margin the grid starts at the edge below -4.954 m, -5.00 m, and
  // still covers 2.013 m + 1 m: 3.013 - (-5.00) = 8.013 m, 161 cells of 5 cm.
  const GridPlan plan = PlanGrid(-3.954, -0.26, 2.013, 0.26, 0.05, 1.0);
  EXPECT_NEAR(plan.origin.x_m, -5.00, 1e-12);
  EXPECT_NEAR(plan.origin.y_m, -1.30, 1e-12);
  EXPECT_EQ(plan.width_cells, 161);
  EXPECT_EQ(plan.height_cells, 52);  // -1.30 .. 1.30 (0.26 + 1 m = 1.26 m, to the edge above)
  EXPECT_LE(plan.origin.x_m, -4.954);
  EXPECT_GE(plan.origin.x_m + plan.width_cells * 0.05, 3.013);
}

TEST(GridPlanTest, APlanPastTheMemoryLimitOrAnIntDoesNotFit) {
  // 1.4 km at 5 cm: 28,040 cells a side, 10.3 GiB.
  const GridPlan far = PlanGrid(0, 0, 1400, 1400, 0.05, 1.0);
  EXPECT_FALSE(far.fits);
  EXPECT_NEAR(far.bytes / (1ull << 30), 28040.0 * 28040.0 * kReplayBytesPerCell / (1ull << 30),
              1e-9);
  // Just within the limit: a square whose bytes are at most kMaxGridBytes.
  const double side_cells = std::floor(std::sqrt(kMaxGridBytes / kReplayBytesPerCell));
  EXPECT_TRUE(PlanGrid(0, 0, side_cells * 0.05, side_cells * 0.05, 0.05, 0.0).fits);
  // Past what an int counts, or not finite at all.
  EXPECT_FALSE(PlanGrid(0, 0, 1e20, 0, 0.05, 1.0).fits);
  EXPECT_FALSE(PlanGrid(-1e308, 0, 1e308, 0, 0.05, 1.0).fits);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(PlanGrid(nan, 0, 1, 1, 0.05, 1.0).fits);
  EXPECT_FALSE(PlanGrid(0, 0, 1, 1, 0.0, 1.0).fits);
  EXPECT_FALSE(PlanGrid(5, 5, 1, 1, 0.05, 0.0).fits) << "an empty span";
  // Within the bytes a caller allows, but not the int the grid's tiles are counted in: a strip
  // of 1e8 x 1 cells is 1e8 cells, its row of 32 x 32 tiles 3.2e9; and the grid itself refuses it.
  const GridPlan strip = PlanGrid(0, 0, 1e7, 0.05, 0.1, 0.0, 1e12);
  EXPECT_EQ(strip.width_cells, 1e8);
  EXPECT_LE(strip.height_cells, 2);
  EXPECT_FALSE(strip.fits);
  EXPECT_NE(strip.Describe(0.1).find("tiles would hold 3.2e+09 cells, more than an int counts"),
            std::string::npos)
      << strip.Describe(0.1);
  EXPECT_THROW(OccupancyGrid(100000000, 1, 0.1, {}, -2.0f, 2.0f), std::length_error);
  EXPECT_TRUE(PlanGrid(0, 0, 1e5, 0.05, 0.1, 0.0, 1e12).fits) << "1e6 x 1 cells: 32e6 tiled";
  // A limit of the caller's (the replay fuzzer's 64 MiB): 2,000 x 2,000 cells fit, 3,000 do not.
  const double limit = 64.0 * (1 << 20);
  EXPECT_TRUE(PlanGrid(0, 0, 200, 200, 0.1, 0.0, limit).fits);
  EXPECT_FALSE(PlanGrid(0, 0, 300, 300, 0.1, 0.0, limit).fits);
  EXPECT_DOUBLE_EQ(PlanGrid(0, 0, 300, 300, 0.1, 0.0, limit).limit_bytes, limit);
}

}  // namespace
}  // namespace odolab::mapper
