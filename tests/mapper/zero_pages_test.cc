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
  // Each scan spans at most 141 rows of 7 m: a page or two of each row, per array.
  EXPECT_GT(sparse.ResidentBytes(), 0u);
  EXPECT_LE(sparse.ResidentBytes(), 2 * 2 * 160 * kPage);
  EXPECT_LE(inserter.ResidentBytes(), 2 * 2 * 160 * kPage);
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
  zero.Update(5, 0.5f);
  zero.Update(5, -0.5f);
  EXPECT_TRUE(zero.observed(5));
  EXPECT_EQ(zero.log_odds(5), 0.0f);
  EXPECT_EQ(zero.Probability(5), 0.5);
  EXPECT_FALSE(zero.observed(6));
  EXPECT_TRUE(std::isnan(zero.log_odds(6)));
  EXPECT_EQ(zero.ToValues().data[5], 50);
  EXPECT_EQ(zero.ToValues().data[6], base::OccupancyValues::kUnknown);
}

}  // namespace
}  // namespace odolab::mapper
