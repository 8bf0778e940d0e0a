// The `default` preset's limits (README "Benchmarks"), each of its two passes measured alone on
// the free-cell walks of the benchmark's scans (ScanInserter inserts a scan in two: its walks
// mark their cells in a byte map, then the marked cells are updated once each, row by row):
//   the marking walks: the exact walks, four at a time, each cell's mark a plain store, so the
//     pass is bound by the walks' dependency chains (each border choice waits on the last) and
//     the steps' instruction throughput;
//   the raster pass: the scan's byte map read over its bounding box and the marked cells' log-
//     odds updated (add and clamp), with the marks copied in beforehand, as the pass clears them.
// The inserter, which does both and prepares the beams, takes at least their two times.
#ifndef ODOLAB_TOOLS_BENCH_WALK_LIMITS_H_
#define ODOLAB_TOOLS_BENCH_WALK_LIMITS_H_

#include <cstdint>
#include <vector>

#include "mapper/occupancy_grid.h"
#include "tools/bench/bench.h"

namespace odolab::tools {

// One beam's free-cell walk in grid units: a return's walk but its end cell (the obstacle), a
// no-return's to range_max, placed as ScanInserter::PrepareScan places them but for rounding
// (the beam's direction is one cos/sin here, a rotation of the cached beam directions there).
struct FreeWalk {
  double x0, y0, x1, y1;
  int ix0, iy0, count;
};

// Each scan's free walks in 'grid' (which holds them all).
std::vector<std::vector<FreeWalk>> FreeWalks(const ScanSet& scans,
                                             const mapper::OccupancyGrid& grid);

// The first pass alone: marks every cell of one scan's walks in 'marks' (one byte per cell of a
// grid 'width' wide, and a spare byte at its end), four walks at a time as the inserter does.
// Returns the cells visited.
std::int64_t MarkWalks(const std::vector<FreeWalk>& walks, int width,
                       std::vector<std::uint8_t>& marks);

// One scan's byte map, as the first pass leaves it: its bounding box in the grid, and a mark of
// 1 for each cell its walks visit.
struct ScanMarks {
  int min_x = 0, min_y = 0, width = 0, height = 0;
  std::vector<std::uint8_t> marks;  // width x height, row by row
};
ScanMarks MarksOf(const std::vector<FreeWalk>& walks, int grid_width);

// The second pass alone: copies 'scan' into 'scratch' and applies the miss to its marked cells
// of 'grid' (the inserter's raster pass). Returns the cells updated.
std::int64_t ApplyMarks(const ScanMarks& scan, float miss_log_odds,
                        std::vector<std::uint8_t>& scratch, mapper::OccupancyGrid& grid);

// The room a fewer-visits insertion would have (README "Benchmarks"): of one scan's walks'
// visits, those whose cells a fill could take over because adjacent beams provably cover every
// cell there. A cell whose centre lies in the wedge between two adjacent beams (gap g < pi),
// within 1 / (2 sin(g / 2)) cells of the sensor, has the nearer of the two pass within half a
// cell of its centre, so through it, if that beam's free part reaches past it: each wedge is
// covered out to the smaller of that and its two beams' free lengths (a return's less a cell's
// diagonal) less half a diagonal (the region RayTraceTest.AdjacentBeamsCoverEveryCellNearTheir-
// Origin holds against the exact walk). Counted exactly, cell by cell of the reference walks.
struct CoverableVisits {
  std::int64_t visits = 0;     // all the walks' visits
  std::int64_t coverable = 0;  // those whose cell's centre lies in its wedge's covered radius
};
CoverableVisits CountCoverableVisits(const std::vector<FreeWalk>& walks);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_BENCH_WALK_LIMITS_H_
