// The `default` preset's two limits (README "Benchmarks"), each measured alone on the free-cell
// walks of the benchmark's scans: the exact walk's dependency chain (the walks stepped with
// nothing written: each border choice waits on the last) and the once-per-scan cell updates
// (the walks' cells listed beforehand, then the stamp test, log-odds add and clamp, with no
// walk). The inserter, which does both, can go no faster than the slower of the two.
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

// Steps every walk of one scan, 'at_once' (1 or 2) interleaved as the inserter does, writing
// nothing; returns the cells visited and adds their indices to 'sink' (so the steps are kept).
std::int64_t StepWalks(const std::vector<FreeWalk>& walks, int width, int at_once,
                       std::uint32_t& sink);

// One scan's visited cells in the inserter's order (pairs of walks interleaved).
std::vector<int> WalkCells(const std::vector<FreeWalk>& walks, int width);

// The once-per-scan miss on 'cells' (scan 'id' in 'stamp'): the inserter's own update
// (AddOncePerScan) without its walk. Returns the cells visited.
std::int64_t ApplyMisses(const std::vector<int>& cells, std::uint32_t id, float miss_log_odds,
                         std::vector<std::uint32_t>& stamp, mapper::OccupancyGrid& grid);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_BENCH_WALK_LIMITS_H_
