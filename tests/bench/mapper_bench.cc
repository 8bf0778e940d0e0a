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
#include "tools/bench/sparse_run.h"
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

// The `default` preset's two passes, each alone on the same scans' walks (tools/bench/
// walk_limits.h): the walks marking their cells, four at a time, and the raster pass updating the
// marked cells. README "Benchmarks".
mapper::OccupancyGrid BenchGrid() {
  const mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Default();
  return mapper::OccupancyGrid(200, 200, 0.05, {-5.0, -5.0, 0.0}, options.min_log_odds,
                               options.max_log_odds);
}

void BM_DefaultLimitMarkingWalks(benchmark::State& state) {
  const mapper::OccupancyGrid grid = BenchGrid();
  const auto walks = tools::FreeWalks(tools::TurtlebotScans(), grid);
  std::vector<std::uint8_t> marks(static_cast<std::size_t>(grid.width()) * grid.height() + 1, 0);
  std::int64_t visits = 0;
  std::size_t k = 0;
  for (auto _ : state) visits += tools::MarkWalks(walks[k++ % walks.size()], grid.width(), marks);
  benchmark::DoNotOptimize(marks.data());
  state.counters["visits_per_s"] =
      benchmark::Counter(static_cast<double>(visits), benchmark::Counter::kIsRate);
  // The room a fewer-visits insertion would have: the share of the visits where adjacent beams
  // provably cover every cell (tools/bench/walk_limits.h).
  tools::CoverableVisits coverable;
  for (const auto& scan : walks) {
    const tools::CoverableVisits c = tools::CountCoverableVisits(scan);
    coverable.visits += c.visits;
    coverable.coverable += c.coverable;
  }
  state.counters["coverable_share"] =
      static_cast<double>(coverable.coverable) / static_cast<double>(coverable.visits);
}
BENCHMARK(BM_DefaultLimitMarkingWalks);

void BM_DefaultLimitRasterPass(benchmark::State& state) {
  mapper::OccupancyGrid grid = BenchGrid();
  std::vector<tools::ScanMarks> scans;
  for (const auto& walks : tools::FreeWalks(tools::TurtlebotScans(), grid)) {
    scans.push_back(tools::MarksOf(walks, grid.width()));
  }
  const float miss = mapper::ScanInserterOptions::Default().miss_log_odds;
  std::vector<std::uint8_t> scratch;
  std::int64_t updates = 0;
  std::size_t k = 0;
  for (auto _ : state) updates += tools::ApplyMarks(scans[k++ % scans.size()], miss, scratch, grid);
  benchmark::DoNotOptimize(grid.log_odds(0));
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(updates), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DefaultLimitRasterPass);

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

// The sparse run of tools/bench/sparse_run.h (the grid's memory growing with what was seen), on
// a grid 2 km on a side (1.6 G cells: 12.8 GB as plain arrays of log-odds and stamps) or 500 m.
// Args: the side (m), and whether every page is touched up front (the plain arrays the grid was
// before: the 2 km one only with ODOLAB_BENCH_BIG=1, as it needs 13 GB).
void BM_SparseRunGridBytes(benchmark::State& state) {
  const mapper::Storage storage =
      state.range(1) == 0 ? mapper::Storage::kOnFirstTouch : mapper::Storage::kDense;
  tools::SparseRunBytes bytes;
  for (auto _ : state) bytes = tools::RunSparseGrid(static_cast<double>(state.range(0)), storage);
  state.counters["rss_growth_mb"] = bytes.rss_growth / 1e6;
  state.counters["grid_and_stamps_mb"] = bytes.resident / 1e6;
  state.counters["observed_cells_mb"] = bytes.observed / 1e6;
  state.counters["plain_arrays_mb"] = bytes.plain_arrays / 1e6;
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
