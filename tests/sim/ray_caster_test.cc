// Tests for sim/ray_caster.h: closed-form geometry, the brute-force reference, and Box2D.
#include "sim/ray_caster.h"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include "sim/box2d_world.h"
#include "sim/rng.h"
#include "sim/world_spec.h"
#include "tests/shipped_files.h"

namespace odolab::sim {
namespace {

// Box2D works in float: its hits agree with ours to float precision over a few metres.
constexpr double kBox2dToleranceM = 1e-4;

WorldGeometry Geometry(const std::string& yaml) {
  return BuildWorldGeometry(ParseWorldSpec(yaml, "inline.yaml", "."));
}

// A 4 m x 3 m room (inner faces at x = +-2, y = +-1.5), a pillar and a turned box.
constexpr char kRoom[] = R"(name: room
bounds: [-3, -3, 3, 3]
obstacles:
  - {type: wall, points: [[-2.05, -1.55], [2.05, -1.55], [2.05, 1.55], [-2.05, 1.55]], thickness: 0.1, closed: true}
  - {type: circle, center: [1.0, 0.5], radius: 0.25}
  - {type: box, center: [-1.0, -0.5], size: [0.4, 0.2], yaw: 0.7853981633974483}
)";

TEST(RayCasterTest, RangesToWallsMatchClosedForm) {
  const RayCaster caster(Geometry(kRoom));
  // From (0, 1) straight up to the wall face y = 1.5, and along +x at y = 1 to x = 2.
  EXPECT_NEAR(caster.Cast({0, 1}, {0, 1}, 3.5), 0.5, 1e-12);
  EXPECT_NEAR(caster.Cast({0, 1}, {1, 0}, 3.5), 2.0, 1e-12);
  // Diagonally from (0, 1.2) towards the upper-right: y = 1.5 is reached first at 0.3 * sqrt 2.
  EXPECT_NEAR(caster.Cast({0, 1.2}, Vec2(1, 1).normalized(), 3.5), 0.3 * std::sqrt(2.0), 1e-12);
}

TEST(RayCasterTest, RangeToCircleMatchesClosedForm) {
  const RayCaster caster(Geometry(kRoom));
  // From (0, 0.6) along +x: the circle (1, 0.5) r 0.25 is entered at x = 1 - sqrt(0.0625 - 0.01).
  EXPECT_NEAR(caster.Cast({0, 0.6}, {1, 0}, 3.5), 1.0 - std::sqrt(0.0525), 1e-12);
}

TEST(RayCasterTest, RangeToTurnedBoxMatchesClosedForm) {
  const RayCaster caster(Geometry(kRoom));
  // The box's corner along its local +x axis lies at centre + 0.2 (cos 45, sin 45); a ray along the
  // box's long diagonal direction from far away along that axis hits the short face at 0.2 out.
  const Vec2 axis(std::cos(M_PI / 4), std::sin(M_PI / 4));
  const Vec2 origin = Vec2(-1.0, -0.5) + 1.0 * axis;
  EXPECT_NEAR(caster.Cast(origin, -axis, 3.5), 0.8, 1e-12);
}

TEST(RayCasterTest, NothingWithinRangeIsInfinity) {
  const RayCaster caster(Geometry(kRoom));
  EXPECT_EQ(caster.Cast({0, 1}, {1, 0}, 1.9), kInfinity);
  EXPECT_NEAR(caster.Cast({0, 1}, {1, 0}, 2.0), 2.0, 1e-12);
  // An empty world, and a ray that starts outside the grid and points away.
  const RayCaster empty(Geometry("name: e\n"));
  EXPECT_EQ(empty.Cast({0, 0}, {1, 0}, 3.5), kInfinity);
  EXPECT_EQ(caster.Cast({10, 10}, {1, 0}, 3.5), kInfinity);
}

TEST(RayCasterTest, InsideSolidIsDetected) {
  const RayCaster caster(Geometry(kRoom));
  EXPECT_TRUE(caster.IsInsideSolid({1.0, 0.5}));    // pillar centre
  EXPECT_TRUE(caster.IsInsideSolid({2.03, 0.0}));   // in the wall
  EXPECT_TRUE(caster.IsInsideSolid({-1.0, -0.5}));  // box centre
  EXPECT_FALSE(caster.IsInsideSolid({0.0, 0.0}));
  EXPECT_FALSE(caster.IsInsideSolid({1.0, 0.76}));   // just outside the pillar
  EXPECT_FALSE(caster.IsInsideSolid({100.0, 0.0}));  // off the grid
}

// The fast traversal must return exactly what testing every primitive returns.
void ExpectMatchesBruteForce(const WorldGeometry& geometry, std::uint64_t seed, int rays) {
  const RayCaster caster(geometry);
  Rng rng(seed, "ray_caster_test");
  int hits = 0;
  for (int i = 0; i < rays; ++i) {
    const Vec2 origin(rng.Uniform(geometry.bounds.min.x(), geometry.bounds.max.x()),
                      rng.Uniform(geometry.bounds.min.y(), geometry.bounds.max.y()));
    const double angle = rng.Uniform(-M_PI, M_PI);
    const Vec2 dir(std::cos(angle), std::sin(angle));
    const double max_range = rng.Uniform(0.1, 8.0);
    const double fast = caster.Cast(origin, dir, max_range);
    const double reference = CastBruteForce(geometry, origin, dir, max_range);
    ASSERT_EQ(fast, reference) << "ray " << i << " from (" << origin.transpose() << ") at "
                               << angle;
    hits += std::isfinite(fast);
  }
  EXPECT_GT(hits, rays / 10) << "the sample should exercise hits";
}

TEST(RayCasterTest, MatchesBruteForceInTheShippedWorlds) {
  for (const char* name :
       {"turtlebot3_world", "turtlebot3_house", "office_corridors", "calibration_hall"}) {
    SCOPED_TRACE(name);
    ExpectMatchesBruteForce(BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld(name))),
                            11, 20000);
  }
}

TEST(RayCasterTest, MatchesBruteForceForEveryCellSize) {
  const WorldGeometry geometry =
      BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld("turtlebot3_world")));
  for (const double cell : {0.05, 0.13, 0.25, 1.0, 20.0}) {
    const RayCaster caster(geometry, cell);
    Rng rng(5, "cells");
    for (int i = 0; i < 3000; ++i) {
      const Vec2 origin(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
      const double angle = rng.Uniform(-M_PI, M_PI);
      const Vec2 dir(std::cos(angle), std::sin(angle));
      ASSERT_EQ(caster.Cast(origin, dir, 3.5), CastBruteForce(geometry, origin, dir, 3.5))
          << "cell " << cell << " ray " << i;
    }
  }
}

TEST(RayCasterTest, AxisAlignedRaysAlongCellBoundaries) {
  const WorldGeometry geometry = Geometry(kRoom);
  const RayCaster caster(geometry, 0.25);
  // Origins on grid lines (bounds start at -3, so multiples of 0.25 are boundaries).
  for (const Vec2& dir : {Vec2(1, 0), Vec2(-1, 0), Vec2(0, 1), Vec2(0, -1)}) {
    for (double y = -1.25; y <= 1.25; y += 0.25) {
      const Vec2 origin(0.0, y);
      EXPECT_EQ(caster.Cast(origin, dir, 3.5), CastBruteForce(geometry, origin, dir, 3.5))
          << origin.transpose() << " dir " << dir.transpose();
    }
  }
}

// The fan path must return exactly what one Cast per ray returns: full turns and partial fans,
// any first angle (wrapping past 2 pi), any range.
TEST(RayCasterTest, CastFanMatchesCastPerRay) {
  for (const char* name : {"turtlebot3_world", "turtlebot3_house", "office_corridors"}) {
    SCOPED_TRACE(name);
    const WorldGeometry geometry =
        BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld(name)));
    const RayCaster caster(geometry);
    RayCaster::FanScratch scratch;
    Rng rng(21, "fan");
    for (int trial = 0; trial < 400; ++trial) {
      const Vec2 origin(rng.Uniform(geometry.bounds.min.x(), geometry.bounds.max.x()),
                        rng.Uniform(geometry.bounds.min.y(), geometry.bounds.max.y()));
      const int beams = trial % 2 == 0 ? 360 : 1 + static_cast<int>(rng.Uniform(0, 200));
      const double increment = trial % 2 == 0 ? 2 * M_PI / 360 : rng.Uniform(0.001, 0.03);
      const double first = rng.Uniform(-10.0, 10.0);
      const double max_range = rng.Uniform(0.2, 6.0);
      std::vector<Vec2> dirs;
      for (int k = 0; k < beams; ++k) {
        dirs.emplace_back(std::cos(first + k * increment), std::sin(first + k * increment));
      }
      std::vector<double> fan(beams);
      caster.CastFan(origin, first, increment, dirs, max_range, fan, scratch);
      for (int k = 0; k < beams; ++k) {
        ASSERT_EQ(fan[k], caster.Cast(origin, dirs[k], max_range))
            << "trial " << trial << " beam " << k << " origin " << origin.transpose();
      }
    }
  }
}

TEST(RayCasterTest, CastFanFromOnASurfaceOrInsideACircle) {
  const WorldGeometry geometry = Geometry(kRoom);
  const RayCaster caster(geometry);
  RayCaster::FanScratch scratch;
  for (const Vec2& origin : {Vec2(1.0, 0.5), Vec2(1.0, 0.75), Vec2(0.0, 1.5), Vec2(2.0, 0.0)}) {
    std::vector<Vec2> dirs;
    for (int k = 0; k < 360; ++k)
      dirs.emplace_back(std::cos(k * M_PI / 180), std::sin(k * M_PI / 180));
    std::vector<double> fan(360);
    caster.CastFan(origin, 0.0, M_PI / 180, dirs, 3.5, fan, scratch);
    for (int k = 0; k < 360; ++k) {
      ASSERT_EQ(fan[k], caster.Cast(origin, dirs[k], 3.5)) << origin.transpose() << " beam " << k;
    }
  }
}

// Box2D is a second, independent implementation of the same ray casts.
TEST(RayCasterTest, AgreesWithBox2dRayCast) {
  for (const char* name : {"turtlebot3_world", "turtlebot3_house"}) {
    SCOPED_TRACE(name);
    const WorldGeometry geometry =
        BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld(name)));
    const RayCaster caster(geometry);
    const Box2dWorld box2d(geometry);
    Rng rng(9, "box2d");
    int compared = 0;
    for (int i = 0; i < 5000; ++i) {
      const Vec2 origin(rng.Uniform(geometry.bounds.min.x(), geometry.bounds.max.x()),
                        rng.Uniform(geometry.bounds.min.y(), geometry.bounds.max.y()));
      if (caster.IsInsideSolid(origin)) continue;  // Box2D's one-sided chains see nothing there
      const double angle = rng.Uniform(-M_PI, M_PI);
      const Vec2 dir(std::cos(angle), std::sin(angle));
      const double ours = caster.Cast(origin, dir, 3.5);
      const double theirs = box2d.RayCast(origin, dir, 3.5);
      // Grazing hits within float precision of range_max may fall either side of it.
      if (std::abs(std::min(ours, 3.5) - 3.5) < kBox2dToleranceM) continue;
      if (std::isinf(ours)) {
        EXPECT_TRUE(std::isinf(theirs)) << "ray " << i << " Box2D " << theirs;
      } else {
        EXPECT_NEAR(theirs, ours, kBox2dToleranceM) << "ray " << i;
      }
      ++compared;
    }
    EXPECT_GT(compared, 2000) << "the sample should exercise free space";
  }
}

// Random rays, most of them hard for the sector lists: origins on cell borders and corners, on and
// next to the primitives' endpoints and surfaces, inside solids; directions on the sectors'
// borders and along the axes; ranges up to the beam range.
struct HardRay {
  Vec2 origin;
  Vec2 dir;
  double range;
};
std::vector<HardRay> HardRays(const WorldGeometry& geometry, double beam_range, int count) {
  Rng rng(17, "sector_lists");
  std::vector<Vec2> anchors;
  for (const Polygon& polygon : geometry.polygons)
    anchors.insert(anchors.end(), polygon.begin(), polygon.end());
  for (const Disc& disc : geometry.discs) {
    anchors.push_back(disc.center + Vec2(disc.radius_m, 0.0));
    anchors.push_back(disc.center);
  }
  const RayCaster plain(geometry);
  std::vector<HardRay> rays;
  for (int i = 0; i < count; ++i) {
    Vec2 origin(rng.Uniform(geometry.bounds.min.x(), geometry.bounds.max.x()),
                rng.Uniform(geometry.bounds.min.y(), geometry.bounds.max.y()));
    switch (i % 5) {
      case 1:  // on a cell border or corner of the 0.25 m grid (whose origin is a bound or solid)
        origin = (origin / 0.125).array().round().matrix() * 0.125;
        break;
      case 2:  // on, or within a few ulps to a micrometre of, a vertex or a circle
        if (!anchors.empty()) {
          const Vec2& anchor =
              anchors[static_cast<std::size_t>(rng.Uniform(0, anchors.size())) % anchors.size()];
          origin = anchor + Vec2(rng.Uniform(-1, 1), rng.Uniform(-1, 1)) *
                                std::pow(10.0, -rng.Uniform(6, 15));
        }
        break;
      default:
        break;
    }
    double angle = rng.Uniform(-M_PI, M_PI);
    Vec2 dir(std::cos(angle), std::sin(angle));
    if (i % 7 == 3) {  // a sector border: the diamond angle a multiple of 1/8 in its quadrant
      const double p = std::floor(rng.Uniform(0, 8)) / 8.0;
      const int quadrant = static_cast<int>(rng.Uniform(0, 4)) % 4;
      const Vec2 base(1.0 - p, p);  // y / (x + y) = p
      const Vec2 turned = quadrant == 0   ? base
                          : quadrant == 1 ? Vec2(-base.y(), base.x())
                          : quadrant == 2 ? Vec2(-base.x(), -base.y())
                                          : Vec2(base.y(), -base.x());
      dir = turned.normalized();
    }
    if (i % 11 == 5) {
      const Vec2 axes[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
      dir = axes[i % 4];
    }
    const double range = i % 3 == 0 ? beam_range : rng.Uniform(0.05, beam_range);
    rays.push_back({origin, dir, range});
  }
  return rays;
}

// Calls body(geometry, caster, rays) for each shipped world: its caster with lists for 3.5 m
// beams, and 60000 hard rays.
template <typename Body>
void ForEachShippedWorld(const Body& body) {
  for (const char* name :
       {"turtlebot3_world", "turtlebot3_house", "office_corridors", "calibration_hall"}) {
    SCOPED_TRACE(name);
    const WorldGeometry geometry =
        BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld(name)));
    const RayCaster caster(geometry, RayCaster::kDefaultCellSizeM, 3.5);
    body(geometry, caster, HardRays(geometry, 3.5, 60000));
  }
}

// A cast answered from the sector lists returns what the traversal and every primitive's test
// return, bit for bit, and most casts are answered from them.
TEST(RayCasterTest, TheSectorListsAnswerAsTheTraversalDoes) {
  ForEachShippedWorld(
      [](const WorldGeometry& geometry, const RayCaster& caster, const std::vector<HardRay>& rays) {
        int hits = 0;
        for (std::size_t i = 0; i < rays.size(); ++i) {
          const HardRay& ray = rays[i];
          const double fast = caster.Cast(ray.origin, ray.dir, ray.range);
          ASSERT_EQ(fast, caster.CastByTraversal(ray.origin, ray.dir, ray.range))
              << "ray " << i << " from (" << ray.origin.transpose() << ") along ("
              << ray.dir.transpose() << ") range " << ray.range;
          ASSERT_EQ(fast, CastBruteForce(geometry, ray.origin, ray.dir, ray.range)) << "ray " << i;
          hits += std::isfinite(fast);
        }
        EXPECT_GT(hits, static_cast<int>(rays.size()) / 5);
        const RayCaster::SectorStats stats = caster.sector_stats();
        EXPECT_GT(stats.cells, 100);
        // Nearly every sector is answered from its list (a few in the house, none elsewhere, fall
        // back to the traversal).
        EXPECT_LT(stats.overflowing, stats.sectors / 20);
      });
}

// Two beams cast side by side give each beam's own cast, bit for bit: a LiDAR's successive beams
// (an origin moved by up to a millimetre, the direction turned by a degree: one cell and one
// sector, mostly), the same beam twice, and two unrelated rays (the fallback).
TEST(RayCasterTest, ThePairedCastIsEachBeamsOwnBitForBit) {
  ForEachShippedWorld([](const WorldGeometry&, const RayCaster& caster,
                         const std::vector<HardRay>& rays) {
    Rng rng(31, "paired_casts");
    int hits = 0;
    for (std::size_t i = 0; i + 1 < rays.size(); ++i) {
      const HardRay& ray = rays[i];
      const double turn = i % 3 == 0 ? 0.0 : rng.Uniform(-1.0, 1.0) * M_PI / 180.0;
      const Vec2 moved =
          i % 3 == 0 ? ray.origin
                     : ray.origin + Vec2(rng.Uniform(-1e-3, 1e-3), rng.Uniform(-1e-3, 1e-3));
      const Vec2 turned(std::cos(turn) * ray.dir.x() - std::sin(turn) * ray.dir.y(),
                        std::sin(turn) * ray.dir.x() + std::cos(turn) * ray.dir.y());
      const bool unrelated = i % 11 == 5;
      const std::array<Vec2, 2> origins = {ray.origin, unrelated ? rays[i + 1].origin : moved};
      const std::array<Vec2, 2> dirs = {ray.dir, unrelated ? rays[i + 1].dir : turned};
      const double range = i % 13 == 7 ? 5.0 : 3.5;  // past the lists' range too
      std::array<double, 2> paired;
      caster.CastPairUnlessInside(origins, dirs, range, paired);
      for (int lane = 0; lane < 2; ++lane) {
        const double alone = caster.CastUnlessInside(origins[lane], dirs[lane], range);
        ASSERT_EQ(std::bit_cast<std::uint64_t>(paired[lane]), std::bit_cast<std::uint64_t>(alone))
            << "pair " << i << " lane " << lane << ": " << paired[lane] << " vs " << alone;
        hits += std::isfinite(alone) && alone > 0.0;
      }
    }
    EXPECT_GT(hits, static_cast<int>(rays.size()) / 5);
  });
}

// A world of more primitives than kFewPrimitives: its cells' lists are built from the grid cells
// within reach, not from every primitive.
TEST(RayCasterTest, TheSectorListsOfAManyPrimitiveWorld) {
  std::string yaml = "name: forest\nbounds: [-8, -8, 8, 8]\nobstacles:\n";
  Rng rng(29, "forest");
  for (int i = 0; i < 700; ++i) {
    const double x = rng.Uniform(-7.5, 7.5);
    const double y = rng.Uniform(-7.5, 7.5);
    if (i % 2 == 0) {
      yaml += "  - {type: circle, center: [" + std::to_string(x) + ", " + std::to_string(y) +
              "], radius: " + std::to_string(rng.Uniform(0.02, 0.2)) + "}\n";
    } else {
      yaml += "  - {type: box, center: [" + std::to_string(x) + ", " + std::to_string(y) +
              "], size: [0.2, 0.1], yaw: " + std::to_string(rng.Uniform(-3, 3)) + "}\n";
    }
  }
  const WorldGeometry geometry = Geometry(yaml);
  const RayCaster caster(geometry, RayCaster::kDefaultCellSizeM, 3.5);
  ASSERT_GT(caster.segment_count() + caster.circle_count(), RayCaster::kFewPrimitives);
  const std::vector<HardRay> rays = HardRays(geometry, 3.5, 30000);
  int hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const double fast = caster.Cast(rays[i].origin, rays[i].dir, rays[i].range);
    ASSERT_EQ(fast, caster.CastByTraversal(rays[i].origin, rays[i].dir, rays[i].range))
        << "ray " << i;
    hits += std::isfinite(fast);
  }
  EXPECT_GT(hits, static_cast<int>(rays.size()) / 5);
  const RayCaster::SectorStats stats = caster.sector_stats();
  EXPECT_LT(stats.overflowing, stats.sectors / 2);
}

TEST(RayCasterTest, TheSectorListsAnswerFromOnAndInsideSurfaces) {
  const WorldGeometry geometry = Geometry(kRoom);
  const RayCaster caster(geometry, 0.25, 3.5);
  for (const Vec2& origin : {Vec2(1.0, 0.5), Vec2(1.0, 0.75), Vec2(0.0, 1.5), Vec2(2.0, 0.0),
                             Vec2(2.05, 1.55), Vec2(-1.0, -0.5), Vec2(1.1, 0.55)}) {
    for (int k = 0; k < 720; ++k) {
      const Vec2 dir(std::cos(k * M_PI / 360), std::sin(k * M_PI / 360));
      ASSERT_EQ(caster.Cast(origin, dir, 3.5), caster.CastByTraversal(origin, dir, 3.5))
          << origin.transpose() << " at " << k;
    }
  }
  // Past the beam range, and off the grid, the traversal answers.
  EXPECT_EQ(caster.Cast({0, 1}, {1, 0}, 5.0), caster.CastByTraversal({0, 1}, {1, 0}, 5.0));
  EXPECT_EQ(caster.Cast({10, 10}, {1, 0}, 3.5), kInfinity);
}

// The diamond angle's sectors: equal quarter turns, counter-clockwise from +x, each sector a
// contiguous run of directions.
TEST(RayCasterTest, SectorsRunCounterClockwiseInEqualQuarters) {
  constexpr int kQuarter = RayCaster::kSectors / 4;
  EXPECT_EQ(RayCaster::SectorOf(1.0, 0.0), 0);
  EXPECT_EQ(RayCaster::SectorOf(0.0, 1.0), kQuarter);
  EXPECT_EQ(RayCaster::SectorOf(-1.0, 0.0), 2 * kQuarter);
  EXPECT_EQ(RayCaster::SectorOf(0.0, -1.0), 3 * kQuarter);
  EXPECT_EQ(RayCaster::SectorOf(1.0, -1e-300), RayCaster::kSectors - 1);
  EXPECT_EQ(RayCaster::SectorOf(std::nan(""), 1.0), -1);
  int last = 0;
  int changes = 0;
  for (int k = 0; k < 100000; ++k) {
    const double angle = 2 * M_PI * k / 100000;
    const int sector = RayCaster::SectorOf(std::cos(angle), std::sin(angle));
    ASSERT_GE(sector, last) << "at " << angle;
    changes += sector != last;
    last = sector;
  }
  EXPECT_EQ(changes, RayCaster::kSectors - 1);
}

// Threads building the same cells' lists at once all get the same answers (a cell's lists are
// published once; the loser of a race frees its copy).
TEST(RayCasterTest, TheSectorListsAreBuiltSafelyFromManyThreads) {
  const WorldGeometry geometry =
      BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld("turtlebot3_house")));
  const RayCaster caster(geometry, RayCaster::kDefaultCellSizeM, 3.5);
  const std::vector<HardRay> rays = HardRays(geometry, 3.5, 20000);
  std::vector<std::vector<double>> out(4, std::vector<double>(rays.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t i = 0; i < rays.size(); ++i) {
        out[t][i] = caster.Cast(rays[i].origin, rays[i].dir, rays[i].range);
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const double want = caster.CastByTraversal(rays[i].origin, rays[i].dir, rays[i].range);
    for (int t = 0; t < 4; ++t) ASSERT_EQ(out[t][i], want) << "thread " << t << " ray " << i;
  }
}

// IsInsideSolid answers a cell that no boundary touches from its region's one test: the same as
// testing the cell's solids, and as the world geometry's own test of every solid.
TEST(RayCasterTest, InsideSolidByRegionIsTheTestOfEverySolid) {
  for (const char* name :
       {"turtlebot3_world", "turtlebot3_house", "office_corridors", "calibration_hall"}) {
    SCOPED_TRACE(name);
    const WorldGeometry geometry =
        BuildWorldGeometry(LoadWorldSpec(odolab::testing::ShippedWorld(name)));
    const RayCaster caster(geometry);
    Rng rng(23, "inside");
    int inside = 0;
    for (int i = 0; i < 50000; ++i) {
      Vec2 p(rng.Uniform(geometry.bounds.min.x() - 1, geometry.bounds.max.x() + 1),
             rng.Uniform(geometry.bounds.min.y() - 1, geometry.bounds.max.y() + 1));
      if (i % 4 == 1) p = (p / 0.125).array().round().matrix() * 0.125;
      const bool fast = caster.IsInsideSolid(p);
      ASSERT_EQ(fast, caster.IsInsideSolidByTest(p)) << p.transpose();
      ASSERT_EQ(fast, IsInsideSolid(geometry, p)) << p.transpose();
      inside += fast;
    }
    EXPECT_GT(inside, 100);
  }
}

}  // namespace
}  // namespace odolab::sim

namespace odolab::sim {
namespace {

// A world 2 km across gets larger cells (at most 2^20 of them), and still the exact distance.
TEST(RayCasterTest, AWorldTwoKilometresAcrossCastsExactly) {
  const WorldGeometry geometry = BuildWorldGeometry(
      ParseWorldSpec("name: wide\nobstacles:\n  - {type: circle, center: [999, 999], radius: 1}\n"
                     "  - {type: circle, center: [-999, -999], radius: 1}\n",
                     "inline.yaml", "."));
  const RayCaster caster(geometry);
  const Vec2 dir = Vec2(1.0, 1.0).normalized();
  EXPECT_NEAR(caster.Cast({0.0, 0.0}, dir, 2000.0), 999.0 * std::sqrt(2.0) - 1.0, 1e-9);
  EXPECT_NEAR(caster.Cast({0.0, 0.0}, -dir, 2000.0), 999.0 * std::sqrt(2.0) - 1.0, 1e-9);
  EXPECT_TRUE(std::isinf(caster.Cast({0.0, 0.0}, {1.0, 0.0}, 2000.0)));
}

}  // namespace
}  // namespace odolab::sim
