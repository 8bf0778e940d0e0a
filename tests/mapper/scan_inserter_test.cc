// Tests for mapper/scan_inserter.h and mapper/occupancy_grid.h.
#include "mapper/scan_inserter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "mapper/log_odds.h"

namespace odolab::mapper {
namespace {

// One beam along +x of 'range', from a sensor at the centre of cell (2, 5) of a 20 x 11 grid of
// 0.1 m cells.
base::LaserScan OneBeam(float range) {
  base::LaserScan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = 0.01;
  scan.range_min_m = 0.12;
  scan.range_max_m = 3.5;
  scan.ranges_m = {range};
  return scan;
}
OccupancyGrid Grid(const ScanInserterOptions& o) {
  return OccupancyGrid(20, 11, 0.1, {0.0, 0.0, 0.0}, o.min_log_odds, o.max_log_odds);
}
const base::Pose2 kSensor{0.25, 0.55, 0.0};

TEST(ScanInserterTest, DefaultPresetFreesTheRayAndMarksTheEndCell) {
  const ScanInserterOptions options = ScanInserterOptions::Default();
  OccupancyGrid grid = Grid(options);
  ScanInserter inserter(options);
  inserter.Insert(OneBeam(1.0), kSensor, grid);  // ends at x = 1.25: cell 12
  for (int ix = 2; ix < 12; ++ix) {
    EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(ix, 5)), LogOdds(0.4)) << ix;
  }
  EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(12, 5)), LogOdds(0.7));
  EXPECT_FALSE(grid.observed(grid.Index(13, 5)));
  EXPECT_FALSE(grid.observed(grid.Index(5, 6)));
  EXPECT_EQ(grid.ToValues().at(13, 5), base::OccupancyValues::kUnknown);
  EXPECT_EQ(grid.ToValues().at(12, 5), 70);
  EXPECT_EQ(grid.ToValues().at(5, 5), 40);
}

// Visits and updates: the beam along +x walks cells 2..12 (11 visits, 11 updates); a second,
// same beam visits them again but updates none (once per scan) and, inserted in a scan of its
// own, updates all 11 again.
TEST(ScanInserterTest, VisitsCountEveryWalkedCellAndUpdatesOnlyTheFreshOnes) {
  const ScanInserterOptions options = ScanInserterOptions::Default();
  OccupancyGrid grid = Grid(options);
  ScanInserter inserter(options);
  base::LaserScan twice = OneBeam(1.0f);
  twice.ranges_m = {1.0f, 1.0f};
  twice.angle_increment_rad = 0.0;
  inserter.Insert(twice, kSensor, grid);
  EXPECT_EQ(inserter.cell_visits(), 22);
  EXPECT_EQ(inserter.cell_updates(), 11);
  inserter.Insert(OneBeam(1.0f), kSensor, grid);
  EXPECT_EQ(inserter.cell_visits(), 33);
  EXPECT_EQ(inserter.cell_updates(), 22);
}

TEST(ScanInserterTest, AReadingAtTheMaximumRangeIsAHitAndBeyondItANoReturn) {
  // The LiDAR clamps noisy readings to range_max: such a reading saw a target, as the pictures
  // draw it (base::IsReturn is the one test).
  const ScanInserterOptions options = ScanInserterOptions::Default();
  base::LaserScan at_max = OneBeam(3.5f);
  at_max.range_max_m = 1.0;
  OccupancyGrid grid = Grid(options);
  ScanInserter inserter(options);
  inserter.Insert(OneBeam(1.0f), kSensor, grid);
  OccupancyGrid clamped = Grid(options);
  at_max.ranges_m = {1.0f};
  inserter.Insert(at_max, kSensor, clamped);
  EXPECT_FLOAT_EQ(clamped.log_odds(clamped.Index(12, 5)), LogOdds(0.7));
  EXPECT_EQ(clamped.ToValues().data, grid.ToValues().data);
  // Just beyond it: nothing within range, so the default preset clears up to range_max.
  OccupancyGrid beyond = Grid(options);
  at_max.ranges_m = {std::nextafter(1.0f, 2.0f)};
  inserter.Insert(at_max, kSensor, beyond);
  EXPECT_FLOAT_EQ(beyond.log_odds(beyond.Index(11, 5)), LogOdds(0.4));
  EXPECT_LT(beyond.log_odds(beyond.Index(12, 5)), 0.0f);
}

TEST(ScanInserterTest, RepeatedHitsClampAtTheMaximum) {
  const ScanInserterOptions options = ScanInserterOptions::Default();
  OccupancyGrid grid = Grid(options);
  ScanInserter inserter(options);
  for (int i = 0; i < 10; ++i) inserter.Insert(OneBeam(1.0), kSensor, grid);
  // 5 hits reach the 0.97 clamp (OctoMap), 10 misses the 0.12 clamp.
  EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(12, 5)), options.max_log_odds);
  EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(5, 5)), options.min_log_odds);
  EXPECT_NEAR(grid.Probability(grid.Index(12, 5)), 0.97, 1e-6);
  // The cell can change its mind: 9 misses bring it back below 0.5.
  for (int i = 0; i < 9; ++i) inserter.Insert(OneBeam(2.0), kSensor, grid);
  EXPECT_LT(grid.Probability(grid.Index(12, 5)), 0.5);
}

TEST(ScanInserterTest, EachCellOnceAPerScanOccupiedWinning) {
  const ScanInserterOptions options = ScanInserterOptions::Default();
  OccupancyGrid grid = Grid(options);
  ScanInserter inserter(options);
  // Two beams along +x in one scan: one ends at cell 8, the other passes through it to 12.
  base::LaserScan scan = OneBeam(0.6);
  scan.angle_increment_rad = 0.0;  // both beams along +x
  scan.ranges_m = {0.6f, 1.0f};
  inserter.Insert(scan, kSensor, grid);
  EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(8, 5)), LogOdds(0.7));  // not freed by the longer beam
  EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(4, 5)), LogOdds(0.4));  // freed once, not twice
}

TEST(ScanInserterTest, InvalidReadingsAreSkippedAndNoReturnsClear) {
  const ScanInserterOptions options = ScanInserterOptions::Default();
  OccupancyGrid grid = Grid(options);
  ScanInserter inserter(options);
  for (const float bad : {std::nanf(""), 0.0f, 0.1f, 0.12f}) {
    inserter.Insert(OneBeam(bad), kSensor, grid);
    EXPECT_EQ(inserter.cell_updates(), 0) << bad;
  }
  // +inf: free up to range_max (3.5 m, past the grid's edge), no obstacle.
  inserter.Insert(OneBeam(INFINITY), kSensor, grid);
  for (int ix = 2; ix < 20; ++ix) EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(ix, 5)), LogOdds(0.4));
  // With clearing off, nothing.
  ScanInserterOptions quiet = options;
  quiet.clear_no_return = false;
  OccupancyGrid other = Grid(quiet);
  ScanInserter(quiet).Insert(OneBeam(INFINITY), kSensor, other);
  EXPECT_FALSE(other.observed(other.Index(5, 5)));
}

TEST(ScanInserterTest, LabPresetMarksTheLastThreeCellsAndAppliesEveryBeam) {
  const ScanInserterOptions options = ScanInserterOptions::Lab();
  OccupancyGrid grid = Grid(options);
  ScanInserter inserter(options);
  base::LaserScan scan = OneBeam(1.0);
  scan.angle_increment_rad = 0.0;
  scan.ranges_m = {1.0f, 1.0f};  // the same beam twice: both count (no per-scan dedupe)
  inserter.Insert(scan, kSensor, grid);
  // Bresenham from cell 2 to cell 12 inclusive: 2..9 free (-1 each beam), 10..12 occupied (+1).
  for (int ix = 2; ix <= 9; ++ix) EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(ix, 5)), -2.0f) << ix;
  for (int ix = 10; ix <= 12; ++ix) EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(ix, 5)), 2.0f) << ix;
  // No-returns are skipped in the lab's mapper.
  inserter.Insert(OneBeam(INFINITY), {0.25, 0.25, 0.0}, grid);
  EXPECT_FALSE(grid.observed(grid.Index(5, 2)));
}

TEST(ScanInserterTest, PastHitPutsTheObstacleCellsAtAndBehindTheEndCell) {
  ScanInserterOptions options = ScanInserterOptions::Lab();
  options.obstacle_side = ObstacleSide::kPastHit;
  OccupancyGrid grid = Grid(options);
  ScanInserter(options).Insert(OneBeam(1.0), kSensor, grid);
  // The end cell is 12, as above; the obstacle is 12..14 (behind the hit), the free run 2..11.
  for (int ix = 2; ix <= 11; ++ix) EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(ix, 5)), -1.0f) << ix;
  for (int ix = 12; ix <= 14; ++ix) EXPECT_FLOAT_EQ(grid.log_odds(grid.Index(ix, 5)), 1.0f) << ix;
  EXPECT_FALSE(grid.observed(grid.Index(15, 5)));
  // A diagonal beam (45 degrees, end cell (5, 8) from (2, 5)): lengthened by two cells along
  // its major axis, so its obstacle is the end cell and the two diagonal cells behind it.
  OccupancyGrid diagonal = Grid(options);
  base::LaserScan scan = OneBeam(static_cast<float>(0.3 * std::sqrt(2.0)));
  scan.angle_min_rad = M_PI / 4;
  ScanInserter(options).Insert(scan, kSensor, diagonal);
  for (int i = 0; i <= 2; ++i) {
    EXPECT_FLOAT_EQ(diagonal.log_odds(diagonal.Index(2 + i, 5 + i)), -1.0f) << i;
  }
  for (int i = 3; i <= 5; ++i) {
    EXPECT_FLOAT_EQ(diagonal.log_odds(diagonal.Index(2 + i, 5 + i)), 1.0f) << i;
  }
  EXPECT_FALSE(diagonal.observed(diagonal.Index(8, 10)));
}

TEST(ScanInserterTest, RotatedGridFollowsTheStartHeading) {
  // The lab's grid: origin 2 m behind and 2 m right of a start pose facing +y.
  const base::Pose2 start{1.0, 1.0, M_PI / 2};
  const base::Pose2 origin = start.Compose({-2.0, -2.0, 0.0});
  OccupancyGrid grid(400, 400, 0.01, origin, -100, 100);
  double gx, gy;
  grid.ToGrid(start.x_m, start.y_m, gx, gy);
  EXPECT_NEAR(gx, 200.0, 1e-9);
  EXPECT_NEAR(gy, 200.0, 1e-9);
  // A point 1 m ahead of the start (world +y) lies 100 cells along the grid's x axis.
  grid.ToGrid(1.0, 2.0, gx, gy);
  EXPECT_NEAR(gx, 300.0, 1e-9);
  EXPECT_NEAR(gy, 200.0, 1e-9);
}

TEST(ScanInserterTest, DeskewPlacesEachBeamAtItsOwnPose) {
  const ScanInserterOptions options = ScanInserterOptions::Default();
  OccupancyGrid plain = Grid(options), deskewed = Grid(options);
  base::LaserScan scan = OneBeam(0.5);
  scan.angle_increment_rad = 0.0;
  scan.ranges_m = {0.5f, 0.5f, 0.5f};
  const base::Pose2 end{kSensor.x_m + 0.4, kSensor.y_m, 0.0};
  ScanInserter(options).Insert(scan, kSensor, plain);
  ScanInserter(options).Insert(scan, kSensor, deskewed, &end);
  // Without de-skew all three beams end in cell 7; with it they end in cells 7, 9 and 11.
  EXPECT_GT(plain.log_odds(plain.Index(7, 5)), 0.0f);
  EXPECT_FALSE(plain.observed(plain.Index(11, 5)));
  for (const int ix : {7, 9, 11}) EXPECT_GT(deskewed.log_odds(deskewed.Index(ix, 5)), 0.0f) << ix;
}

}  // namespace
}  // namespace odolab::mapper

namespace odolab::mapper {
namespace {

// The fast path against the plain one: the same grid, bit for bit, over many real-looking
// scans (random ranges, no-returns, invalid readings, beams leaving the grid), for both presets
// and for the other combinations of their switches.
// A seeded uniform [0, 1) (an LCG's top 53 bits), and from it a full-turn scan of 'beams' readings
// in [0.1, 3.7) m with 5 % no-returns (+inf) and 3 % no-readings (0.0), beam 0 at 'angle_min'.
struct Uniform {
  std::uint64_t state;
  double operator()() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  }
};
base::LaserScan RandomScan(Uniform& uniform, int beams, double angle_min) {
  base::LaserScan scan;
  scan.angle_min_rad = angle_min;
  scan.angle_increment_rad = 2 * M_PI / beams;
  scan.range_min_m = 0.12;
  scan.range_max_m = 3.5;
  for (int b = 0; b < beams; ++b) {
    const double u = uniform();
    scan.ranges_m.push_back(
        u < 0.05 ? INFINITY : (u < 0.08 ? 0.0f : static_cast<float>(0.1 + 3.6 * uniform())));
  }
  return scan;
}

TEST(ScanInserterTest, FastPathEqualsTheReference) {
  std::vector<ScanInserterOptions> variants = {ScanInserterOptions::Default(),
                                               ScanInserterOptions::Lab()};
  ScanInserterOptions mixed = ScanInserterOptions::Default();
  mixed.obstacle_cells = 3;
  variants.push_back(mixed);
  ScanInserterOptions bresenham_once = ScanInserterOptions::Lab();
  bresenham_once.once_per_scan = true;
  bresenham_once.clear_no_return = true;
  variants.push_back(bresenham_once);
  ScanInserterOptions lab_past_hit = ScanInserterOptions::Lab();
  lab_past_hit.obstacle_side = ObstacleSide::kPastHit;
  variants.push_back(lab_past_hit);
  ScanInserterOptions exact_past_hit = mixed;
  exact_past_hit.obstacle_side = ObstacleSide::kPastHit;
  variants.push_back(exact_past_hit);
  // The small grid: most scans have beams that leave it (each beam walked with bounds checks
  // where it does). The large one holds every scan: an exact-walk scan once per scan then goes
  // in two passes through a byte map.
  struct GridShape {
    int width, height;
    base::Pose2 origin;
  };
  for (const GridShape& shape :
       {GridShape{120, 90, {-3.0, -2.0, 0.3}}, GridShape{600, 600, {-15.0, -15.0, 0.3}}}) {
    const bool holds_all = shape.width == 600;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const ScanInserterOptions& options = variants[v];
      OccupancyGrid fast(shape.width, shape.height, 0.05, shape.origin, options.min_log_odds,
                         options.max_log_odds);
      OccupancyGrid plain = fast;
      ScanInserter fast_inserter(options), plain_inserter(options);
      Uniform uniform{12345};
      for (int s = 0; s < 60; ++s) {
        const base::LaserScan scan = RandomScan(uniform, 360, 0.0);
        const base::Pose2 sensor{-3.5 + 7.0 * uniform(), -2.5 + 5.0 * uniform(),
                                 2 * M_PI * uniform()};
        const base::Pose2 end{sensor.x_m + 0.05, sensor.y_m - 0.02, sensor.yaw_rad + 0.1};
        const base::Pose2* deskew = s % 3 == 0 ? &end : nullptr;
        fast_inserter.Insert(scan, sensor, fast, deskew);
        plain_inserter.InsertReference(scan, sensor, plain, deskew);
      }
      const std::string where =
          "variant " + std::to_string(v) + (holds_all ? " (large grid)" : " (small grid)");
      EXPECT_EQ(fast_inserter.cell_updates(), plain_inserter.cell_updates()) << where;
      const bool by_marks = options.once_per_scan && options.ray_walk == RayWalk::kExact;
      EXPECT_EQ(fast_inserter.scans_by_marks(), holds_all && by_marks ? 60 : 0) << where;
      // Both paths did real work: 60 scans of 360 beams touch many cells, and some of them
      // end up each way (occupied and free), so equal grids are not two empty ones.
      EXPECT_GT(plain_inserter.cell_updates(), 100000) << where;
      int observed = 0, occupied = 0, free = 0;
      const int cells = shape.width * shape.height;
      for (int c = 0; c < cells; ++c) {
        const int i = plain.Index(c % shape.width, c / shape.width);
        ASSERT_EQ(fast.observed(i), plain.observed(i)) << where << " cell " << i;
        if (plain.observed(i)) {
          ASSERT_EQ(fast.log_odds(i), plain.log_odds(i)) << where << " cell " << i;
          ASSERT_EQ(std::signbit(fast.log_odds_data()[i]), std::signbit(plain.log_odds_data()[i]))
              << where << " cell " << i;
          ++observed;
          occupied += plain.log_odds(i) > 0.0f;
          free += plain.log_odds(i) < 0.0f;
        }
      }
      EXPECT_GT(observed, holds_all ? 20000 : cells / 2) << where;
      EXPECT_GT(occupied, 0) << where;
      EXPECT_GT(free, 1000) << where;
    }
  }
}

// Without de-skew, PrepareScan places a scan's beams together (scan_kernels::PlaceBeamEnds, four
// at a time where the CPU can); a de-skew between two equal poses takes its beam-by-beam loop,
// which places each beam by the same arithmetic: the two maps are the same bits.
TEST(ScanInserterTest, BeamsPlacedTogetherLandWhereTheBeamByBeamLoopPutsThem) {
  for (const ScanInserterOptions& options :
       {ScanInserterOptions::Default(), ScanInserterOptions::Lab()}) {
    OccupancyGrid together(600, 600, 0.05, {-15.0, -15.0, 0.3}, options.min_log_odds,
                           options.max_log_odds);
    OccupancyGrid one_by_one = together;
    ScanInserter a(options), b(options);
    Uniform uniform{777};
    for (int s = 0; s < 40; ++s) {
      const base::LaserScan scan = RandomScan(uniform, 359, -M_PI);
      const base::Pose2 sensor{-8.0 + 16.0 * uniform(), -8.0 + 16.0 * uniform(),
                               2 * M_PI * uniform()};
      a.Insert(scan, sensor, together);
      b.Insert(scan, sensor, one_by_one, &sensor);
    }
    ASSERT_EQ(a.cell_updates(), b.cell_updates());
    EXPECT_GT(a.cell_updates(), 50000);
    ASSERT_EQ(std::memcmp(together.log_odds_data(), one_by_one.log_odds_data(),
                          together.index_count() * sizeof(float)),
              0);
  }
}

// The maps of a fixed set of scans, pinned: the SSE2 build and the portable one
// (-DODOLAB_PORTABLE=ON, CI builds and tests both) must reach these exact bytes.
TEST(ScanInserterTest, MapsArePinnedInEveryBuild) {
  const struct {
    ScanInserterOptions options;
    std::uint64_t pinned;
  } presets[] = {{ScanInserterOptions::Default(), 0x8cb638834e45a06eULL},
                 {ScanInserterOptions::Lab(), 0x9bf31243efe14ad3ULL}};
  for (const auto& [options, pinned] : presets) {
    OccupancyGrid grid(160, 120, 0.05, {-4.0, -3.0, 0.0}, options.min_log_odds,
                       options.max_log_odds);
    ScanInserter inserter(options);
    std::uint64_t state = 777;
    const auto uniform = [&] {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<double>(state >> 11) * 0x1.0p-53;
    };
    for (int s = 0; s < 40; ++s) {
      base::LaserScan scan = OneBeam(1.0f);
      scan.angle_increment_rad = 2 * M_PI / 360;
      scan.ranges_m.clear();
      for (int b = 0; b < 360; ++b) {
        const double u = uniform();
        scan.ranges_m.push_back(u < 0.1 ? INFINITY : static_cast<float>(0.2 + 3.4 * uniform()));
      }
      const base::Pose2 sensor{-3.0 + 6.0 * uniform(), -2.0 + 4.0 * uniform(),
                               2 * M_PI * uniform()};
      const base::Pose2 end{sensor.x_m + 0.03, sensor.y_m + 0.01, sensor.yaw_rad - 0.05};
      inserter.Insert(scan, sensor, grid, s % 2 == 0 ? &end : nullptr);
    }
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (int i = 0; i < 160 * 120; ++i) {
      // The log-odds as their value (NaN unobserved; a zero as +0.0, whatever the storage's
      // sign), row-major: the pins date from before the grid stored a known zero as -0.0, and
      // from before its tiles.
      const float stored = grid.log_odds(grid.Index(i % 160, i / 160));
      const float l = stored == 0.0f ? 0.0f : stored;
      unsigned char bytes[sizeof l];
      std::memcpy(bytes, &l, sizeof l);
      for (const unsigned char c : bytes) hash = (hash ^ c) * 0x100000001b3ULL;
    }
    EXPECT_EQ(hash, pinned) << "actual: 0x" << std::hex << hash;
  }
}

}  // namespace
}  // namespace odolab::mapper
