// Tests for sim/map_image.h.
#include "sim/map_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim/rng.h"

namespace odolab::sim {
namespace {

using base::OccupancyValues;

// Builds a map from rows written top row first, as the image looks: '#' occupied.
OccupancyValues MapFromRows(const std::vector<std::string>& rows) {
  OccupancyValues map;
  map.height = static_cast<int>(rows.size());
  map.width = static_cast<int>(rows[0].size());
  map.resolution_m = 0.1;
  map.origin = {1.0, 2.0, 0.0};
  map.data.assign(map.width * map.height, OccupancyValues::kFree);
  for (int r = 0; r < map.height; ++r) {
    for (int c = 0; c < map.width; ++c) {
      if (rows[r][c] == '#')
        map.data[(map.height - 1 - r) * map.width + c] = OccupancyValues::kOccupied;
    }
  }
  return map;
}

// Returns the cells covered by the rectangles, checking that none is covered twice.
std::set<std::pair<int, int>> CoveredCells(const std::vector<Aabb>& rects,
                                           const OccupancyValues& map) {
  std::set<std::pair<int, int>> cells;
  for (const Aabb& r : rects) {
    const int x0 = static_cast<int>(std::lround((r.min.x() - map.origin.x_m) / map.resolution_m));
    const int x1 = static_cast<int>(std::lround((r.max.x() - map.origin.x_m) / map.resolution_m));
    const int y0 = static_cast<int>(std::lround((r.min.y() - map.origin.y_m) / map.resolution_m));
    const int y1 = static_cast<int>(std::lround((r.max.y() - map.origin.y_m) / map.resolution_m));
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) EXPECT_TRUE(cells.insert({x, y}).second) << "overlap";
    }
  }
  return cells;
}

std::set<std::pair<int, int>> OccupiedCells(const OccupancyValues& map) {
  std::set<std::pair<int, int>> cells;
  for (int y = 0; y < map.height; ++y) {
    for (int x = 0; x < map.width; ++x) {
      if (map.at(x, y) == OccupancyValues::kOccupied) cells.insert({x, y});
    }
  }
  return cells;
}

TEST(MapImageTest, MergesAWallIntoOneRectangle) {
  const OccupancyValues map = MapFromRows({
      "..........",
      ".########.",
      ".########.",
      "..........",
  });
  const std::vector<Aabb> rects = MergeOccupiedCells(map);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_NEAR(rects[0].min.x(), 1.1, 1e-12);
  EXPECT_NEAR(rects[0].max.x(), 1.9, 1e-12);
  EXPECT_NEAR(rects[0].min.y(), 2.1, 1e-12);
  EXPECT_NEAR(rects[0].max.y(), 2.3, 1e-12);
}

TEST(MapImageTest, AnLShapeBecomesTwoRectangles) {
  const OccupancyValues map = MapFromRows({
      "#...",
      "#...",
      "####",
  });
  const std::vector<Aabb> rects = MergeOccupiedCells(map);
  EXPECT_EQ(rects.size(), 2u);
  EXPECT_EQ(CoveredCells(rects, map), OccupiedCells(map));
}

TEST(MapImageTest, RandomMapsAreTiledExactlyByFewerRectangles) {
  Rng rng(3, "map_image_test");
  for (int trial = 0; trial < 20; ++trial) {
    OccupancyValues map;
    map.width = 40;
    map.height = 30;
    map.resolution_m = 0.05;
    map.data.assign(map.width * map.height, OccupancyValues::kFree);
    // Random blocks, like furniture and walls, plus speckle.
    for (int b = 0; b < 8; ++b) {
      const int x0 = static_cast<int>(rng.Uniform(0, 35));
      const int y0 = static_cast<int>(rng.Uniform(0, 25));
      const int w = 1 + static_cast<int>(rng.Uniform(0, 5));
      const int h = 1 + static_cast<int>(rng.Uniform(0, 5));
      for (int y = y0; y < y0 + h; ++y) {
        for (int x = x0; x < x0 + w; ++x) map.data[y * map.width + x] = OccupancyValues::kOccupied;
      }
    }
    for (int s = 0; s < 20; ++s) {
      map.data[static_cast<int>(rng.Uniform(0, map.width * map.height))] =
          OccupancyValues::kOccupied;
    }
    const auto occupied = OccupiedCells(map);
    const std::vector<Aabb> rects = MergeOccupiedCells(map);
    EXPECT_EQ(CoveredCells(rects, map), occupied);
    EXPECT_LT(rects.size() * 2, occupied.size()) << "merging should at least halve the bodies";
  }
}

}  // namespace
}  // namespace odolab::sim
