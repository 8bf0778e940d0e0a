// The scan inserter's kernels (mapper/scan_kernels.h): each route the CPU may take gives what the
// plain one gives, bit for bit, and the marks are the reference walk's cells.
#include "mapper/scan_kernels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "mapper/occupancy_grid.h"
#include "mapper/ray_trace.h"

namespace odolab::mapper::scan_kernels {
namespace {

constexpr int kSide = 512;  // the byte map's side; walks stay inside it

// Random walks from anywhere in the map's middle, in every direction, up to 150 cells long; a
// share of them axis-parallel, starting on a cell border or through cell corners (the cases a
// division by zero, a zero distance to the border or a tie decides).
std::vector<WalkStart> RandomStarts(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<WalkStart> starts;
  for (int i = 0; i < n; ++i) {
    WalkStart s;
    s.x0 = 180.0 + 150.0 * unit(rng);
    s.y0 = 180.0 + 150.0 * unit(rng);
    const double angle = 2.0 * M_PI * unit(rng);
    const double length = 150.0 * unit(rng);
    s.x1 = s.x0 + length * std::cos(angle);
    s.y1 = s.y0 + length * std::sin(angle);
    switch (i % 8) {
      case 0:
        s.x1 = s.x0;
        break;  // along y
      case 1:
        s.y1 = s.y0;
        break;  // along x
      case 2:
        s.x0 = std::floor(s.x0);
        break;  // on a border
      case 3:
        s.x1 = s.x0, s.y1 = s.y0;
        break;  // no length
      case 4:   // a diagonal through cell corners: every border choice a tie
        s.x0 = std::floor(s.x0) + 0.5;
        s.y0 = std::floor(s.y0) + 0.5;
        s.x1 = s.x0 + 37.0;
        s.y1 = s.y0 - 37.0;
        break;
      default:
        break;
    }
    s.ix0 = static_cast<int>(std::floor(s.x0));
    s.iy0 = static_cast<int>(std::floor(s.y0));
    s.index = static_cast<std::int64_t>(s.iy0) * kSide + s.ix0;
    starts.push_back(s);
  }
  return starts;
}

int CellCount(const WalkStart& s) {
  return std::abs(static_cast<int>(std::floor(s.x1)) - s.ix0) +
         std::abs(static_cast<int>(std::floor(s.y1)) - s.iy0) + 1;
}

std::vector<std::uint8_t> Marks(const std::vector<WalkStart>& starts, bool eight) {
  std::vector<ExactWalk> walks(starts.size());
  StartExactWalksOneByOne(starts.data(), static_cast<int>(starts.size()), kSide, walks.data());
  std::vector<std::uint8_t> marks(kSide * kSide + 1, 0);
  std::size_t next = 0;
  const auto take = [&](ExactWalk& walk, int& count) {
    if (next == walks.size()) return false;
    walk = walks[next];
    count = CellCount(starts[next++]);
    return true;
  };
#if ODOLAB_SCAN_INSERTER_AVX2
  if (eight) {
    MarkExactWalks8Avx2(marks.data(), kSide * kSide, 1, take);
  } else {
    MarkExactWalks4(marks.data(), kSide * kSide, 1, take);
  }
#else
  (void)eight;
  MarkExactWalks4(marks.data(), kSide * kSide, 1, take);
#endif
  marks.back() = 0;
  return marks;
}

template <typename T>
bool SameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

TEST(ScanKernelsTest, EveryRouteStartsTheWalksWithTheConstructorsBits) {
  std::mt19937_64 rng(17);
  for (const int n : {0, 1, 3, 4, 5, 8, 361, 1000}) {
    const std::vector<WalkStart> starts = RandomStarts(rng, n);
    std::vector<ExactWalk> plain(n), routed(n);
    StartExactWalksOneByOne(starts.data(), n, kSide, plain.data());
    StartExactWalks(starts.data(), n, kSide, routed.data());
    for (int i = 0; i < n; ++i) {
      const ExactWalk reference(starts[i].x0, starts[i].y0, starts[i].x1, starts[i].y1,
                                starts[i].ix0, starts[i].iy0, kSide);
      EXPECT_EQ(plain[i].index, reference.index) << i;  // the start's index is its cell's
#if ODOLAB_SCAN_INSERTER_SSE2
      ASSERT_TRUE(SameBits(plain[i].t_max, reference.t_max)) << i;
      ASSERT_TRUE(SameBits(routed[i].t_max, plain[i].t_max)) << "walk " << i << " of " << n;
      ASSERT_TRUE(SameBits(routed[i].t_delta, plain[i].t_delta)) << "walk " << i << " of " << n;
#else
      ASSERT_TRUE(SameBits(routed[i].t_max_x, plain[i].t_max_x)) << i;
      ASSERT_TRUE(SameBits(routed[i].t_max_y, plain[i].t_max_y)) << i;
#endif
      ASSERT_EQ(routed[i].index, plain[i].index) << i;
      ASSERT_EQ(routed[i].step_x, plain[i].step_x) << i;
      ASSERT_EQ(routed[i].step_y, plain[i].step_y) << i;
    }
  }
}

TEST(ScanKernelsTest, EveryRouteMarksTheReferenceWalksCells) {
#if ODOLAB_SCAN_INSERTER_AVX2
  const bool eight = HaveAvx2();
#else
  const bool eight = false;
#endif
  std::mt19937_64 rng(18);
  std::int64_t marked = 0;
  for (const int n : {1, 2, 7, 8, 9, 17, 360, 2000}) {
    const std::vector<WalkStart> starts = RandomStarts(rng, n);
    // The truth: TraceRay's cells, walk by walk.
    std::vector<std::uint8_t> truth(kSide * kSide + 1, 0);
    std::vector<Cell> cells;
    for (const WalkStart& s : starts) {
      cells.clear();
      TraceRay(s.x0, s.y0, s.x1, s.y1, cells);
      for (const Cell& c : cells) truth[static_cast<std::size_t>(c.y) * kSide + c.x] = 1;
    }
    ASSERT_EQ(Marks(starts, false), truth) << n << " walks, four at a time";
    if (eight) {
      ASSERT_EQ(Marks(starts, true), truth) << n << " walks, eight at a time";
    }
    for (const std::uint8_t m : truth) marked += m;
  }
  EXPECT_GT(marked, 50000);
  if (!eight) GTEST_SKIP() << "the four-walk route only: no AVX2 in this build or CPU";
}

// The beams' ends by every route (anywhere on a grid turned and shifted, so that some ends lie
// at negative grid coordinates, where the floor is the truncation less one): the same bits.
TEST(ScanKernelsTest, EveryRoutePlacesTheBeamEndsOneByOneDoes) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const int n : {0, 1, 3, 4, 5, 8, 359, 360}) {
    const BeamEnds e{std::cos(1.1),
                     std::sin(1.1),
                     -2.0 + 4.0 * unit(rng),
                     -2.0 + 4.0 * unit(rng),
                     std::cos(0.3),
                     std::sin(0.3),
                     -1.0,
                     0.5,
                     0.05};
    std::vector<double> lc(n), ls(n), length(n);
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * M_PI * k / std::max(n, 1);
      lc[k] = std::cos(a);
      ls[k] = std::sin(a);
      length[k] = 4.0 * unit(rng);
    }
    std::vector<double> gx(n), gy(n), hx(n), hy(n);
    std::vector<int> ix(n), iy(n), jx(n), jy(n);
    PlaceBeamEndsOneByOne(e, lc.data(), ls.data(), length.data(), n, gx.data(), gy.data(),
                          ix.data(), iy.data());
    PlaceBeamEnds(e, lc.data(), ls.data(), length.data(), n, hx.data(), hy.data(), jx.data(),
                  jy.data());
    int negative = 0;
    for (int k = 0; k < n; ++k) {
      ASSERT_TRUE(SameBits(gx[k], hx[k]) && SameBits(gy[k], hy[k])) << k << " of " << n;
      ASSERT_EQ(ix[k], jx[k]) << k << " of " << n;
      ASSERT_EQ(iy[k], jy[k]) << k << " of " << n;
      ASSERT_EQ(ix[k], static_cast<int>(std::floor(gx[k])));
      ASSERT_EQ(iy[k], static_cast<int>(std::floor(gy[k])));
      negative += gx[k] < 0.0 || gy[k] < 0.0;
    }
    if (n >= 359) {
      EXPECT_GT(negative, 10);
    }
  }
}

// The raster pass's routes on random byte maps over random grids (boxes at every alignment, widths
// that are no multiple of 8, cells near both clamps and at zero): the same bits in every cell, the
// same count, the marks cleared.
TEST(ScanKernelsTest, EveryRouteAppliesTheMarksAsFourAtATime) {
#if ODOLAB_SCAN_INSERTER_AVX2
  if (!HaveAvx2()) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937_64 rng(19);
  std::uniform_int_distribution<int> mark(0, 5);  // half the cells unmarked
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const float lo = -2.0f, hi = 3.5f;
  const Lane delta[3] = {SetLane(0.0f), SetLane(-0.4054651f), SetLane(0.8472979f)};
  std::int64_t updated = 0;
  for (int trial = 0; trial < 40; ++trial) {
    OccupancyGrid four(150, 120, 0.05, {0.0, 0.0, 0.0}, lo, hi);
    const int min_x = trial % 17, min_y = trial % 5;
    const int box_w = 1 + static_cast<int>(unit(rng) * 130), box_h = 1 + trial % 100;
    for (int y = 0; y < four.height(); ++y) {
      for (int x = 0; x < four.width(); ++x) {
        const double u = unit(rng);
        const float l = u < 0.2 ? 0.0f : u < 0.3 ? -0.0f : u < 0.4 ? lo : u < 0.5 ? hi : 0.4054651f;
        four.log_odds_data()[four.Index(x, y)] = l;
      }
    }
    OccupancyGrid eight = four;
    std::vector<std::uint8_t> marks_four(static_cast<std::size_t>(box_w) * box_h);
    for (std::uint8_t& m : marks_four) m = static_cast<std::uint8_t>(std::max(0, mark(rng) - 3));
    std::vector<std::uint8_t> marks_eight = marks_four;
    const std::int64_t n4 =
        ApplyMarkedBox4(four, marks_four.data(), min_x, min_y, box_w, box_h, delta);
    const std::int64_t n8 =
        ApplyMarkedBox8Avx2(eight, marks_eight.data(), min_x, min_y, box_w, box_h, delta);
    ASSERT_EQ(n8, n4) << "trial " << trial;
    ASSERT_EQ(std::memcmp(four.log_odds_data(), eight.log_odds_data(),
                          four.index_count() * sizeof(float)),
              0)
        << "trial " << trial;
    ASSERT_EQ(marks_eight, std::vector<std::uint8_t>(marks_eight.size(), 0)) << trial;
    ASSERT_EQ(marks_four, marks_eight) << trial;
    updated += n4;
  }
  EXPECT_GT(updated, 10000);
#else
  GTEST_SKIP() << "this build has no AVX2 route";
#endif
}

}  // namespace
}  // namespace odolab::mapper::scan_kernels
