// Mapper speed: inserting TurtleBot3 scans (360 beams up to 3.5 m) into a 5 cm grid, one thread:
// our two presets' ray walks, and OctoMap's insertPointCloud on the same scans when the build
// found liboctomap-dev (an optional dependency: `bash tools/setup.sh bench` installs it).
//   build/mapper_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "mapper/occupancy_grid.h"
#include "mapper/scan_inserter.h"
#include "tools/bench.h"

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
}
BENCHMARK_CAPTURE(BM_InsertScan, default_exact_once_per_scan, "default");
BENCHMARK_CAPTURE(BM_InsertScan, lab_bresenham, "lab");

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

}  // namespace
