// Tests for mapper/zero_pages.h and the grid's memory: an array reads as zero and costs memory
// only for the pages written; a copy and Zero keep that; a grid of 2 km x 2 km at 5 cm holds a
// few scans in a few megabytes, with the maps of a dense grid, cell for cell.
#include "mapper/zero_pages.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"

namespace odolab::mapper {
namespace {

constexpr std::size_t kPage = 4096;

TEST(ZeroPagesTest, MemoryOnlyForThePagesWritten) {
  // 1 GiB of address space.
  ZeroPages<float> a(std::size_t{1} << 28);
  EXPECT_EQ(a.ResidentBytes(), 0u);
  // One float every MiB: 1024 pages.
  for (std::size_t i = 0; i < a.size(); i += std::size_t{1} << 18) a[i] = 1.5f;
  EXPECT_EQ(a.ResidentBytes(), 1024 * kPage);
  EXPECT_EQ(a[12345], 0.0f);         // the rest of a written page
  EXPECT_EQ(a[a.size() - 1], 0.0f);  // a page never written (now mapped to the zero page)
  EXPECT_FALSE(std::signbit(a[a.size() - 1]));  // +0.0: all bits zero
  // A copy holds the same values and touches only the pages that hold something.
  const ZeroPages<float> b = a;
  EXPECT_EQ(b.ResidentBytes(), 1024 * kPage);
  EXPECT_EQ(b[std::size_t{1} << 18], 1.5f);
  EXPECT_EQ(b[(std::size_t{1} << 18) + 1], 0.0f);
  // Zero gives the memory back, and the values read zero again.
  a.Zero();
  EXPECT_EQ(a.ResidentBytes(), 0u);
  EXPECT_EQ(a[0], 0.0f);
  EXPECT_EQ(b[0], 1.5f);  // the copy is its own
  // Moved, the mapping changes hands.
  ZeroPages<float> c = std::move(a);
  EXPECT_EQ(c.size(), std::size_t{1} << 28);
  EXPECT_EQ(a.size(), 0u);  // NOLINT(bugprone-use-after-move): a moved-from array is empty
}

TEST(ZeroPagesTest, DenseStorageTouchesEveryPageAtOnce) {
  const ZeroPages<std::uint32_t> dense(1000 * kPage / 4, Storage::kDense);
  EXPECT_EQ(dense.ResidentBytes(), 1000 * kPage);
  EXPECT_EQ(dense[999], 0u);
}

TEST(ZeroPagesTest, AnAddressSpaceTooLargeIsBadAlloc) {
  EXPECT_THROW(ZeroPages<double>(std::size_t{1} << 60), std::bad_alloc);
}

base::LaserScan Ring() {
  base::LaserScan scan;
  scan.angle_increment_rad = 2 * M_PI / 360;
  scan.range_min_m = 0.12;
  scan.range_max_m = 3.5;
  for (int b = 0; b < 360; ++b)
    scan.ranges_m.push_back(b % 7 == 0 ? INFINITY : 2.0f + b % 5 * 0.3f);
  return scan;
}

// A 2 km x 2 km grid at 5 cm (1.6 G cells: 6.4 GB as a plain array) mapping three scans near two
// of its corners: its memory is a few pages per row the scans crossed, and its cells are a
// dense grid's, one for one.
TEST(ZeroPagesTest, AGridCostsThePagesItsScansTouched) {
  const ScanInserterOptions options = ScanInserterOptions::Default();
  const int n = 40000;
  OccupancyGrid sparse(n, n, 0.05, {0.0, 0.0, 0.0}, options.min_log_odds, options.max_log_odds);
  EXPECT_EQ(sparse.ResidentBytes(), 0u);
  ScanInserter inserter(options);
  const base::Pose2 poses[] = {{10.0, 10.0, 0.3}, {11.0, 10.5, 1.0}, {1990.0, 1990.0, -2.0}};
  for (const base::Pose2& p : poses) inserter.Insert(Ring(), p, sparse);
  // Each scan spans at most 141 cells of 7 m each way: at most 6 x 6 tiles of 32 x 32 cells,
  // a page each. The stamps are not written (each scan lies inside the grid).
  EXPECT_GT(sparse.ResidentBytes(), 0u);
  EXPECT_LE(sparse.ResidentBytes(), 3 * 6 * 6 * kPage);
  EXPECT_EQ(inserter.ResidentBytes(), 0u);
  // The same scans into a dense grid of the first corner (the cells the same, the first at
  // the same place) give the same cells.
  OccupancyGrid dense(1000, 1000, 0.05, {0.0, 0.0, 0.0}, options.min_log_odds, options.max_log_odds,
                      Storage::kDense);
  ScanInserter dense_inserter(options);
  for (int k = 0; k < 2; ++k) dense_inserter.Insert(Ring(), poses[k], dense);
  int observed = 0;
  for (int iy = 0; iy < 1000; ++iy) {
    for (int ix = 0; ix < 1000; ++ix) {
      const int d = dense.Index(ix, iy), s = sparse.Index(ix, iy);
      ASSERT_EQ(dense.observed(d), sparse.observed(s)) << ix << "," << iy;
      if (!dense.observed(d)) continue;
      ASSERT_EQ(dense.log_odds(d), sparse.log_odds(s)) << ix << "," << iy;
      ++observed;
    }
  }
  EXPECT_GT(observed, 5000);
  // A known log-odds of zero is a known cell (stored as -0.0), not an unobserved one.
  OccupancyGrid zero(4, 4, 0.05, {}, -2.0f, 2.0f);
  const int known = zero.Index(1, 1), unknown = zero.Index(2, 1);
  zero.Update(known, 0.5f);
  zero.Update(known, -0.5f);
  EXPECT_TRUE(zero.observed(known));
  EXPECT_EQ(zero.log_odds(known), 0.0f);
  EXPECT_EQ(zero.Probability(known), 0.5);
  EXPECT_FALSE(zero.observed(unknown));
  EXPECT_TRUE(std::isnan(zero.log_odds(unknown)));
  EXPECT_EQ(zero.ToValues().data[5], 50);  // row-major: (1, 1)
  EXPECT_EQ(zero.ToValues().data[6], base::OccupancyValues::kUnknown);
}

// A corridor costs what it saw, whichever way it runs: the same scans driven 50 m along x and
// 50 m along y (a fresh grid each) hold the same pages, and those hold at most twice the bytes
// of the cells observed (a page of rows of the grid would cost a page of each row a corridor
// along y crosses: 13.5x its cells).
TEST(ZeroPagesTest, ACorridorCostsWhatItSawWhicheverWayItRuns) {
  const ScanInserterOptions options = ScanInserterOptions::Default();
  base::LaserScan scan = Ring();
  for (int b = 0; b < 360; ++b) {  // the walls of a 4 m corridor along the robot's heading
    const double s = std::abs(std::sin(b * scan.angle_increment_rad));
    const double r = s > 0.0 ? 2.0 / s : INFINITY;
    scan.ranges_m[b] = r <= scan.range_max_m ? static_cast<float>(r) : INFINITY;
  }
  std::size_t resident[2];
  for (int along_y = 0; along_y < 2; ++along_y) {
    OccupancyGrid grid(2000, 2000, 0.05, {0.0, 0.0, 0.0}, options.min_log_odds,
                       options.max_log_odds);
    ScanInserter inserter(options);
    for (double d = 0.0; d <= 50.0; d += 0.5) {
      const base::Pose2 pose =
          along_y ? base::Pose2{25.3, 20.0 + d, M_PI / 2} : base::Pose2{20.0 + d, 25.3, 0.0};
      inserter.Insert(scan, pose, grid);
    }
    // Before counting: a page only read is mapped too (to the kernel's zero page).
    resident[along_y] = grid.ResidentBytes();
    int observed = 0;
    for (int iy = 0; iy < 2000; ++iy) {
      for (int ix = 0; ix < 2000; ++ix) observed += grid.observed(grid.Index(ix, iy));
    }
    const double bytes = sizeof(float) * static_cast<double>(observed);
    EXPECT_GT(observed, 50 * 20 * 80) << along_y;  // 50 m of a 4 m corridor, at least
    EXPECT_GE(static_cast<double>(resident[along_y]), bytes) << along_y;
    EXPECT_LE(static_cast<double>(resident[along_y]), 2.0 * bytes) << along_y;
  }
  // The corridor's band of tiles either way: 25.3 m is 506 cells, 10 cells off a tile's edge,
  // so the 4 m (80 cell) band of each way starts and ends at the same offsets in its tiles.
  EXPECT_EQ(resident[0], resident[1]);
}

}  // namespace
}  // namespace odolab::mapper
