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
#include "mapper/scan_kernels.h"
#include "tools/bench/bench.h"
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

// The `default` preset's two limits, on the same scans' free-cell walks (PrepareScan's geometry:
// each return's walk but its end cell, each no-return's to 3.5 m), each measured alone:
//  - the walk's dependency chain: the exact walks stepped with nothing written (each border
//    choice waits on the last), one walk at a time and two interleaved as the inserter does;
//  - the cell updates: the walks' cells, listed beforehand, given the once-per-scan miss
//    (stamp test, log-odds add and clamp) with no walk.
// The whole inserter can run no faster than the slower of the two; README "Benchmarks".
struct FreeWalk {
  double x0, y0, x1, y1;
  int ix0, iy0, count;
};

const std::vector<std::vector<FreeWalk>>& FreeWalks(const mapper::OccupancyGrid& grid) {
  static const std::vector<std::vector<FreeWalk>> walks = [&] {
    const tools::ScanSet& scans = tools::TurtlebotScans();
    std::vector<std::vector<FreeWalk>> all;
    for (std::size_t k = 0; k < scans.scans.size(); ++k) {
      const base::LaserScan& scan = scans.scans[k];
      const base::Pose2& sensor = scans.sensors[k];
      std::vector<FreeWalk>& walks_of_scan = all.emplace_back();
      for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
        const float r = scan.ranges_m[i];
        const bool hit = base::IsReturn(r, scan);
        if (!hit && !base::IsNothingWithinRange(r, scan)) continue;
        const double length = hit ? r : scan.range_max_m;
        const double a = sensor.yaw_rad + scan.angle_min_rad + i * scan.angle_increment_rad;
        FreeWalk w;
        grid.ToGrid(sensor.x_m, sensor.y_m, w.x0, w.y0);
        grid.ToGrid(sensor.x_m + length * std::cos(a), sensor.y_m + length * std::sin(a), w.x1,
                    w.y1);
        w.ix0 = static_cast<int>(std::floor(w.x0));
        w.iy0 = static_cast<int>(std::floor(w.y0));
        const int ix1 = static_cast<int>(std::floor(w.x1));
        const int iy1 = static_cast<int>(std::floor(w.y1));
        w.count = std::abs(ix1 - w.ix0) + std::abs(iy1 - w.iy0) + (hit ? 0 : 1);
        if (w.count > 0) walks_of_scan.push_back(w);
      }
    }
    return all;
  }();
  return walks;
}

mapper::OccupancyGrid BenchGrid() {
  const mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Default();
  return mapper::OccupancyGrid(200, 200, 0.05, {-5.0, -5.0, 0.0}, options.min_log_odds,
                               options.max_log_odds);
}

void BM_DefaultLimitWalkChain(benchmark::State& state) {
  using mapper::scan_kernels::ExactWalk;
  const mapper::OccupancyGrid grid = BenchGrid();
  const auto& scans = FreeWalks(grid);
  const bool two = state.range(0) == 2;
  std::int64_t visits = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::vector<FreeWalk>& walks = scans[k++ % scans.size()];
    int sum = 0;
    std::size_t i = 0;
    for (; two && i + 1 < walks.size(); i += 2) {
      const FreeWalk& a = walks[i];
      const FreeWalk& b = walks[i + 1];
      ExactWalk wa(a.x0, a.y0, a.x1, a.y1, a.ix0, a.iy0, grid.width());
      ExactWalk wb(b.x0, b.y0, b.x1, b.y1, b.ix0, b.iy0, grid.width());
      const int both = std::min(a.count, b.count);
      int j = 0;
      for (; j < both; ++j) {
        sum += wa.index + wb.index;
        wa.Step();
        wb.Step();
      }
      for (int m = j; m < a.count; ++m, wa.Step()) sum += wa.index;
      for (int m = j; m < b.count; ++m, wb.Step()) sum += wb.index;
      visits += a.count + b.count;
    }
    for (; i < walks.size(); ++i) {
      const FreeWalk& a = walks[i];
      ExactWalk wa(a.x0, a.y0, a.x1, a.y1, a.ix0, a.iy0, grid.width());
      for (int m = 0; m < a.count; ++m, wa.Step()) sum += wa.index;
      visits += a.count;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["visits_per_s"] =
      benchmark::Counter(static_cast<double>(visits), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DefaultLimitWalkChain)->Arg(1)->Arg(2)->ArgName("walks_at_once");

void BM_DefaultLimitCellUpdates(benchmark::State& state) {
  using namespace mapper::scan_kernels;  // NOLINT(google-build-using-namespace)
  mapper::OccupancyGrid grid = BenchGrid();
  const auto& scans = FreeWalks(grid);
  // Every scan's visits, in the inserter's order (pairs of walks interleaved).
  std::vector<std::vector<int>> visits_of_scan;
  for (const std::vector<FreeWalk>& walks : scans) {
    std::vector<int>& cells = visits_of_scan.emplace_back();
    std::size_t i = 0;
    for (; i + 1 < walks.size(); i += 2) {
      const FreeWalk& a = walks[i];
      const FreeWalk& b = walks[i + 1];
      ExactWalk wa(a.x0, a.y0, a.x1, a.y1, a.ix0, a.iy0, grid.width());
      ExactWalk wb(b.x0, b.y0, b.x1, b.y1, b.ix0, b.iy0, grid.width());
      const int both = std::min(a.count, b.count);
      int j = 0;
      for (; j < both; ++j, wa.Step(), wb.Step()) cells.insert(cells.end(), {wa.index, wb.index});
      for (int m = j; m < a.count; ++m, wa.Step()) cells.push_back(wa.index);
      for (int m = j; m < b.count; ++m, wb.Step()) cells.push_back(wb.index);
    }
    for (; i < walks.size(); ++i) {
      const FreeWalk& a = walks[i];
      ExactWalk wa(a.x0, a.y0, a.x1, a.y1, a.ix0, a.iy0, grid.width());
      for (int m = 0; m < a.count; ++m, wa.Step()) cells.push_back(wa.index);
    }
  }
  std::vector<std::uint32_t> stamp(static_cast<std::size_t>(grid.width()) * grid.height(), 0);
  const mapper::ScanInserterOptions options = mapper::ScanInserterOptions::Default();
  const Lane miss = SetLane(options.miss_log_odds);
  const Lane lo = SetLane(grid.min_log_odds());
  const Lane hi = SetLane(grid.max_log_odds());
  float* log_odds = grid.log_odds_data();
  std::uint32_t id = 0;
  std::int64_t visits = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::vector<int>& cells = visits_of_scan[k++ % visits_of_scan.size()];
    ++id;
    for (const int index : cells) {
      const bool fresh = stamp[index] != id;
      stamp[index] = id;
      AddClamped(log_odds + index, KeepIf(fresh, miss), lo, hi);
    }
    visits += static_cast<std::int64_t>(cells.size());
  }
  benchmark::DoNotOptimize(log_odds[0]);
  state.counters["visits_per_s"] =
      benchmark::Counter(static_cast<double>(visits), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DefaultLimitCellUpdates);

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

}  // namespace
