// Tests for sim/ground_truth_raster.h.
#include "sim/ground_truth_raster.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/ray_caster.h"
#include "sim/world_spec.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

constexpr double kResolution = 0.05;

TEST(GroundTruthRasterTest, GridAlignedRoomHasExactCellCounts) {
  // Inner faces at x = +-2, y = +-1.5 fall on cell borders: 80 x 60 free cells minus a 0.5 m box
  // (10 x 10 cells) sitting on cell borders too.
  const WorldSpec world = ParseWorldSpec(R"(name: room
spawn: [0.5, 0.5, 0]
bounds: [-2.5, -2.0, 2.5, 2.0]
obstacles:
  - {type: box, center: [0, 1.75], size: [4.0, 0.5]}
  - {type: box, center: [0, -1.75], size: [4.0, 0.5]}
  - {type: box, center: [-2.25, 0], size: [0.5, 4.0]}
  - {type: box, center: [2.25, 0], size: [0.5, 4.0]}
  - {type: box, center: [-1.25, -0.75], size: [0.5, 0.5]}
)",
                                         "room.yaml", ".");
  const GroundTruthRaster raster =
      RasterizeWorld(BuildWorldGeometry(world), kResolution, {0.5, 0.5});
  ASSERT_EQ(raster.width, 100);
  ASSERT_EQ(raster.height, 80);
  int free = 0, occupied = 0, outside = 0;
  for (const TruthCell cell : raster.cells) {
    free += cell == TruthCell::kFree;
    occupied += cell == TruthCell::kOccupied;
    outside += cell == TruthCell::kOutside;
  }
  EXPECT_EQ(free, 80 * 60 - 10 * 10);
  // The four wall boxes cover a 5 m x 4 m frame 0.5 m wide (corners overlap) plus the small box.
  EXPECT_EQ(occupied, 100 * 80 - 80 * 60 + 10 * 10);
  EXPECT_EQ(outside, 0);
}

TEST(GroundTruthRasterTest, CellsBehindWallsAreOutside) {
  const WorldSpec world = ParseWorldSpec(R"(name: ring
spawn: [0, 0, 0]
bounds: [-3, -3, 3, 3]
obstacles:
  - {type: wall, points: [[-1, -1], [1, -1], [1, 1], [-1, 1]], thickness: 0.1, closed: true}
)",
                                         "ring.yaml", ".");
  const GroundTruthRaster raster = RasterizeWorld(BuildWorldGeometry(world), kResolution, {0, 0});
  const auto cell_at = [&](double x, double y) {
    return raster.at(static_cast<int>((x + 3) / kResolution),
                     static_cast<int>((y + 3) / kResolution));
  };
  EXPECT_EQ(cell_at(0, 0), TruthCell::kFree);
  EXPECT_EQ(cell_at(1.0, 0.2), TruthCell::kOccupied);
  EXPECT_EQ(cell_at(2.0, 2.0), TruthCell::kOutside);
}

// Returns the part of the convex polygon 'subject' inside the convex counter-clockwise polygon
// 'clip' (Sutherland-Hodgman), an independent way to get the areas solids take out of the arena.
Polygon ClipConvex(Polygon subject, const Polygon& clip) {
  for (std::size_t i = 0; i < clip.size() && !subject.empty(); ++i) {
    const Vec2 a = clip[i];
    const Vec2 b = clip[(i + 1) % clip.size()];
    const auto inside = [&](const Vec2& p) { return Cross(b - a, p - a) >= 0.0; };
    Polygon out;
    for (std::size_t j = 0; j < subject.size(); ++j) {
      const Vec2 p = subject[j];
      const Vec2 q = subject[(j + 1) % subject.size()];
      if (inside(p)) out.push_back(p);
      if (inside(p) != inside(q)) {
        const double t = Cross(b - a, a - p) / Cross(b - a, q - p);
        out.push_back(p + t * (q - p));
      }
    }
    subject = out;
  }
  return subject;
}

// On the shipped turtlebot3_world: every cell whose centre lies in a solid is occupied, every
// occupied cell has a solid within half a cell diagonal of its centre, and the free area equals the
// arena hexagon's closed-form area minus what the solids take out of it, up to the boundary cells.
TEST(GroundTruthRasterTest, Turtlebot3WorldAgreesWithItsGeometry) {
  const WorldSpec world = LoadWorldSpec(odolab::testing::ShippedWorld("turtlebot3_world"));
  const WorldGeometry geometry = BuildWorldGeometry(world);
  const RayCaster caster(geometry);
  const GroundTruthRaster raster =
      RasterizeWorld(geometry, kResolution, {world.spawn.x_m, world.spawn.y_m});
  const double half_diagonal = kResolution * std::sqrt(0.5);
  const auto distance_to_solids = [&](const Vec2& p) {
    double best = kInfinity;
    for (const Polygon& polygon : geometry.polygons) {
      for (std::size_t i = 0; i < polygon.size(); ++i) {
        best = std::min(best, std::sqrt(PointSegmentDistanceSquared(
                                  p, polygon[i], polygon[(i + 1) % polygon.size()])));
      }
    }
    for (const Disc& disc : geometry.discs) {
      best = std::min(best, std::abs((p - disc.center).norm() - disc.radius_m));
    }
    return best;
  };
  int free = 0;
  for (int iy = 0; iy < raster.height; ++iy) {
    for (int ix = 0; ix < raster.width; ++ix) {
      const Vec2 c = raster.CellCenter(ix, iy);
      const TruthCell cell = raster.at(ix, iy);
      if (caster.IsInsideSolid(c)) {
        ASSERT_EQ(cell, TruthCell::kOccupied) << c.transpose();
      } else if (cell == TruthCell::kOccupied) {
        ASSERT_LE(distance_to_solids(c), half_diagonal) << c.transpose();
      }
      free += cell == TruthCell::kFree;
    }
  }

  // The arena: the wall's inner hexagon (circumradius 2.9329, vertices on the x axis).
  const double R = 2.9329;
  Polygon arena;
  for (int k = 0; k < 6; ++k)
    arena.emplace_back(R * std::cos(k * M_PI / 3), R * std::sin(k * M_PI / 3));
  double taken = 9 * M_PI * 0.15 * 0.15;  // the pillars lie wholly inside
  for (const Polygon& solid : geometry.polygons) {
    taken += std::abs(SignedArea(ClipConvex(solid, arena)));  // head and limbs; walls give ~0
  }
  const double expected_free = std::abs(SignedArea(arena)) - taken;
  EXPECT_NEAR(std::abs(SignedArea(arena)), 1.5 * std::sqrt(3.0) * R * R, 1e-9);
  // The boundary band: the arena's and the solids' perimeters, one cell wide.
  const double perimeter = 6 * R + 9 * 2 * M_PI * 0.15 + 4.0;
  const double free_area = free * kResolution * kResolution;
  EXPECT_NEAR(free_area, expected_free, perimeter * kResolution);
  EXPECT_GT(expected_free, 18.0);
}

}  // namespace
}  // namespace odolab::sim
