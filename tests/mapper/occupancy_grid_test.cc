// Tests for the occupancy grid's layout (mapper/occupancy_grid.h): its cells are square tiles of
// 32 x 32, each a 4 KiB page. Held to the geometry of the layout, not to its formula: every cell
// has its own place inside the array, the cells that share a page are one aligned 32 x 32
// square, a tile's row is contiguous, the looked-up parts are Index's; and the values a user
// reads (ToValues, one cell at a time) are row-major whatever the storage.
#include "mapper/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace odolab::mapper {
namespace {

constexpr std::size_t kPage = 4096;
constexpr int kCellsPerPage = kPage / sizeof(float);

TEST(OccupancyGridTest, EachCellHasItsOwnPlaceAndEachPageIsOneSquareTile) {
  for (const auto& [w, h] : {std::pair{1, 1}, {31, 33}, {32, 32}, {100, 7}, {65, 130}}) {
    const OccupancyGrid grid(w, h, 0.05, {}, -2.0f, 2.0f);
    ASSERT_GE(grid.index_count(), static_cast<std::size_t>(w) * h);
    // Whole tiles and no more: the padding is less than a tile in each direction.
    EXPECT_EQ(grid.index_count() % kCellsPerPage, 0u);
    EXPECT_LT(grid.index_count(), static_cast<std::size_t>(w + 32) * (h + 32));
    std::vector<int> owner(grid.index_count(), -1);
    std::map<std::size_t, std::set<std::pair<int, int>>> page_tiles;  // page -> (ix/32, iy/32)
    std::map<std::size_t, int> page_cells;
    for (int iy = 0; iy < h; ++iy) {
      for (int ix = 0; ix < w; ++ix) {
        const int i = grid.Index(ix, iy);
        ASSERT_GE(i, 0);
        ASSERT_LT(static_cast<std::size_t>(i), grid.index_count());
        ASSERT_EQ(owner[i], -1) << "cells share a place: " << ix << "," << iy;
        owner[i] = iy * w + ix;
        ASSERT_EQ(grid.column_parts()[ix] + grid.row_parts()[iy], i) << ix << "," << iy;
        const std::size_t page = static_cast<std::size_t>(i) / kCellsPerPage;
        page_tiles[page].insert({ix / 32, iy / 32});
        ++page_cells[page];
        // A tile's row is contiguous: the next cell along x in the same tile is the next float.
        if (ix + 1 < w && (ix + 1) % 32 != 0) {
          ASSERT_EQ(grid.Index(ix + 1, iy), i + 1);
        }
      }
    }
    for (const auto& [page, tiles] : page_tiles) {
      EXPECT_EQ(tiles.size(), 1u) << "page " << page << " holds cells of two tiles";
    }
    // A tile wholly inside the grid fills its page.
    for (const auto& [page, cells] : page_cells) {
      const auto [tx, ty] = *page_tiles[page].begin();
      if ((tx + 1) * 32 <= w && (ty + 1) * 32 <= h) {
        EXPECT_EQ(cells, kCellsPerPage) << page;
      }
    }
  }
}

float Delta(int ix, int iy) { return 0.01f * static_cast<float>(ix + iy) - 0.5f; }

TEST(OccupancyGridTest, ValuesAreRowMajorWhateverTheStorage) {
  for (const Storage storage : {Storage::kOnFirstTouch, Storage::kDense}) {
    OccupancyGrid grid(70, 40, 0.05, {}, -5.0f, 5.0f, storage);
    for (int iy = 0; iy < 40; iy += 3) {
      for (int ix = 0; ix < 70; ix += 5) grid.Update(grid.Index(ix, iy), Delta(ix, iy));
    }
    const base::OccupancyValues values = grid.ToValues();
    ASSERT_EQ(values.data.size(), 70u * 40u);
    for (int iy = 0; iy < 40; ++iy) {
      for (int ix = 0; ix < 70; ++ix) {
        const bool set = iy % 3 == 0 && ix % 5 == 0;
        const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(Delta(ix, iy))));
        EXPECT_EQ(values.at(ix, iy), set ? std::lround(100.0 * p) : base::OccupancyValues::kUnknown)
            << ix << "," << iy;
      }
    }
  }
}

TEST(OccupancyGridTest, AGridPastWhatAnIntCountsIsRefused) {
  EXPECT_THROW(OccupancyGrid(50000, 50000, 0.05, {}, -2.0f, 2.0f), std::length_error);
}

}  // namespace
}  // namespace odolab::mapper
