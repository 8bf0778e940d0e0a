// Mapper speed: inserting TurtleBot3 scans (360 beams up to 3.5 m) into a 5 cm grid, one thread:
// our two presets' ray walks, and OctoMap's insertPointCloud on the same scans when the build
// found liboctomap-dev (an optional dependency: `bash tools/setup.sh bench` installs it).
//   build/mapper_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "tools/bench/bench.h"
#include "tools/bench/match_scans.h"
#include "tools/bench/walk_limits.h"
#include "tools/lab/mapping_run.h"

namespace {

using namespace odolab;

void BM_InsertScan(benchmark::State& state, const char* preset) {
  const tools::ScanSet& scans = tools::TurtlebotScans();
  const mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Preset(preset);
  mapper::OccupancyGrid grid(200, 200, 0.05, {-5.0, -5.0, 0.0}, options.min_log_odds,
                             options.max_log_odds);
  mapper::ScanInserter inserter(options);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % scans.scans.size();
    inserter.Insert(scans.scans[i], scans.sensors[i], grid);
  }
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(inserter.cell_updates()), benchmark::Counter::kIsRate);
  state.counters["visits_per_s"] =
      benchmark::Counter(static_cast<double>(inserter.cell_visits()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_InsertScan, default_exact_once_per_scan, "default");
BENCHMARK_CAPTURE(BM_InsertScan, lab_bresenham, "lab");

// The `default` preset's two limits, each alone on the same scans' walks (tools/bench/
// walk_limits.h): the walk's dependency chain, one walk at a time and two interleaved as the
// inserter does, and the cell updates with no walk. README "Benchmarks".
mapper::OccupancyGrid BenchGrid() {
  const mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Default();
  return mapper::OccupancyGrid(200, 200, 0.05, {-5.0, -5.0, 0.0}, options.min_log_odds,
                               options.max_log_odds);
}

void BM_DefaultLimitWalkChain(benchmark::State& state) {
  const mapper::OccupancyGrid grid = BenchGrid();
  const auto walks = tools::FreeWalks(tools::TurtlebotScans(), grid);
  const int at_once = static_cast<int>(state.range(0));
  std::int64_t visits = 0;
  std::uint32_t sink = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    visits += tools::StepWalks(walks[k++ % walks.size()], grid.width(), at_once, sink);
  }
  benchmark::DoNotOptimize(sink);
  state.counters["visits_per_s"] =
      benchmark::Counter(static_cast<double>(visits), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DefaultLimitWalkChain)->Arg(1)->Arg(2)->ArgName("walks_at_once");

void BM_DefaultLimitCellUpdates(benchmark::State& state) {
  mapper::OccupancyGrid grid = BenchGrid();
  std::vector<std::vector<int>> cells;
  for (const auto& walks : tools::FreeWalks(tools::TurtlebotScans(), grid)) {
    cells.push_back(tools::WalkCells(walks, grid.width()));
  }
  std::vector<std::uint32_t> stamp(static_cast<std::size_t>(grid.width()) * grid.height(), 0);
  const float miss = mapper::ScanInserterOptions::Default().miss_log_odds;
  std::int64_t visits = 0;
  std::uint32_t id = 0;
  for (auto _ : state) {
    visits += tools::ApplyMisses(cells[id % cells.size()], id + 1, miss, stamp, grid);
    ++id;
  }
  benchmark::DoNotOptimize(grid.log_odds(0));
  state.counters["visits_per_s"] =
      benchmark::Counter(static_cast<double>(visits), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DefaultLimitCellUpdates);

// The scan matcher's workload (tools/bench/match_scans.h): 'fast' is ScanMatcher::Match,
// 'reference' the same with the plain correlative search. Counters: scans/s, and the share
// matched back to within 1 cm and 5 mrad.
void BM_ScanMatch(benchmark::State& state, bool fast) {
  tools::MatchTurtlebotScans(fast, 0, 1);  // the map, built once, outside the timing
  std::int64_t k = 0, recovered = 0;
  for (auto _ : state) recovered += tools::MatchTurtlebotScans(fast, k++, 1);
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["recovered"] =
      static_cast<double>(recovered) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(BM_ScanMatch, fast, true);
BENCHMARK_CAPTURE(BM_ScanMatch, reference, false);

// OctoMap's own insertion (hash-set deduplication, occupied preferred) of the same scans as
// planar point clouds, at the same 5 cm and 3.5 m range; no-returns cleared to 3.5 m as ours.
// One iteration inserts all 256 scans into a fresh tree.
void BM_OctomapInsertPointCloud(benchmark::State& state) {
  if (!tools::HaveOctomap()) {
    state.SkipWithError("built without liboctomap-dev");
    return;
  }
  std::int64_t scans = 0;
  for (auto _ : state) scans += tools::InsertScansWithOctomap();
  state.counters["scans_per_s"] =
      benchmark::Counter(static_cast<double>(scans), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OctomapInsertPointCloud);

// A simulated hour of `odolab map` on turtlebot3_world's lanes (the soak test's run): the
// resident memory after 10 and after 60 simulated minutes, and what the run records meanwhile
// by design (the true and odometry trajectories, 30 Hz each), so that growth beyond it shows.
void BM_MappingMemoryOverAnHour(benchmark::State& state) {
  tools::MappingRunOptions options;
  options.path = tools::LanesPath(200);
  options.steer_by = tools::PoseSource::kTruth;
  double at_10_min = 0.0, at_60_min = 0.0;
  for (auto _ : state) {
    options.on_scan = [&](const tools::MappingProgress& progress) {
      if (at_10_min == 0.0 && progress.stamp_s >= 600.0) at_10_min = tools::ResidentKb();
    };
    const tools::MappingRunResult run = tools::RunMapping(options);
    at_60_min = tools::ResidentKb();
    benchmark::DoNotOptimize(run.scans);
  }
  // Samples recorded after minute 10: (truth + odometry) x 30 Hz x 3000 s.
  const double recorded_kb = 2.0 * 30.0 * 3000.0 * sizeof(mapper::StampedPose) / 1024.0;
  state.counters["rss_at_10_min_kb"] = at_10_min;
  state.counters["rss_growth_10_to_60_min_kb"] = at_60_min - at_10_min;
  state.counters["trajectories_recorded_kb"] = recorded_kb;
}
BENCHMARK(BM_MappingMemoryOverAnHour)->Unit(benchmark::kSecond)->Iterations(1);

// A sparse run on a square grid at 5 cm, 2 km on a side (1.6 G cells: 12.9 GB as plain arrays
// of log-odds and stamps) or 500 m: the robot drives a square loop of 0.8 of the side, centred
// (so that no two stretches of it share the rows' pages), a scan every 0.5 m, down a corridor
// whose walls stand 2 m either side, scanned by the default preset's 360 beams to 3.5 m.
// Counters: the process's resident growth over the run, the pages the grid and the inserter's
// stamps hold when done (mincore), the bytes (log-odds and stamp) of the cells the run observed,
// and the plain arrays' size. Args: the side (m), and whether every page is touched up front
// (the plain arrays the grid was before: the 2 km one only with ODOLAB_BENCH_BIG=1, as it needs
// 13 GB).
void BM_SparseRunGridBytes(benchmark::State& state) {
  const double side = static_cast<double>(state.range(0));
  const mapper::Storage storage =
      state.range(1) == 0 ? mapper::Storage::kOnFirstTouch : mapper::Storage::kDense;
  const mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Default();
  constexpr double kCell = 0.05, kHalfWidth = 2.0, kStep = 0.5;
  const int cells = static_cast<int>(side / kCell);
  const double loop = 0.8 * side, margin = 0.1 * side;
  double grid_mb = 0.0, rss_growth_mb = 0.0, observed = 0.0;
  for (auto _ : state) {
    const double before_kb = tools::ResidentKb();
    mapper::OccupancyGrid grid(cells, cells, kCell, {-margin, -margin, 0.0}, options.min_log_odds,
                               options.max_log_odds, storage);
    mapper::ScanInserter inserter(options);
    base::LaserScan scan;
    scan.angle_increment_rad = 2 * M_PI / 360;
    scan.range_min_m = 0.12;
    scan.range_max_m = 3.5;
    scan.ranges_m.resize(360);
    for (int b = 0; b < 360; ++b) {  // the corridor's walls, seen from its centre line
      const double s = std::abs(std::sin(b * scan.angle_increment_rad));
      const double r = s > 0.0 ? kHalfWidth / s : INFINITY;
      scan.ranges_m[b] = r <= scan.range_max_m ? static_cast<float>(r) : INFINITY;
    }
    const double corners[5][2] = {{0, 0}, {loop, 0}, {loop, loop}, {0, loop}, {0, 0}};
    for (int k = 0; k < 4; ++k) {
      const double yaw =
          std::atan2(corners[k + 1][1] - corners[k][1], corners[k + 1][0] - corners[k][0]);
      for (double d = 0.0; d < loop; d += kStep) {
        const base::Pose2 sensor{corners[k][0] + d * std::cos(yaw),
                                 corners[k][1] + d * std::sin(yaw), yaw};
        inserter.Insert(scan, sensor, grid);
      }
    }
    rss_growth_mb = (tools::ResidentKb() - before_kb) / 1e3;
    grid_mb = static_cast<double>(grid.ResidentBytes() + inserter.ResidentBytes()) / 1e6;
    // The observed cells lie within the LiDAR's 3.5 m (and a cell) of the perimeter: counted in
    // its four bands only (reading the rest would map the zero page under all of it).
    observed = 0.0;
    const int band = static_cast<int>((scan.range_max_m + 0.2) / kCell);
    const int near = static_cast<int>(margin / kCell), far = near + static_cast<int>(loop / kCell);
    for (int iy = near - band; iy < far + band; ++iy) {
      const bool edge_row = iy < near + band || iy >= far - band;
      for (int ix = near - band; ix < far + band; ++ix) {
        if (!edge_row && ix >= near + band && ix < far - band) ix = far - band;
        observed += grid.observed(grid.Index(ix, iy));
      }
    }
    benchmark::DoNotOptimize(grid.log_odds(0));
  }
  state.counters["rss_growth_mb"] = rss_growth_mb;
  state.counters["grid_and_stamps_mb"] = grid_mb;
  state.counters["observed_cells_mb"] = 8.0 * observed / 1e6;  // their log-odds and stamps
  state.counters["plain_arrays_mb"] = 8.0 * cells * static_cast<double>(cells) / 1e6;
}
BENCHMARK(BM_SparseRunGridBytes)
    ->Args({2000, 0})
    ->Args({500, 0})
    ->Args({500, 1})
    ->ArgNames({"side_m", "dense"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
const bool kBigDense = [] {
  if (std::getenv("ODOLAB_BENCH_BIG") != nullptr) {
    benchmark::RegisterBenchmark("BM_SparseRunGridBytes", BM_SparseRunGridBytes)
        ->Args({2000, 1})
        ->ArgNames({"side_m", "dense"})
        ->Unit(benchmark::kSecond)
        ->Iterations(1);
  }
  return true;
}();

}  // namespace
