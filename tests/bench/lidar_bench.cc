// LiDAR speed: one 360-beam LDS-01 scan, our RayCaster against Box2D's b2World::RayCast on the
// same geometry, in turtlebot3_world and turtlebot3_house. One thread.
//   build/lidar_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sim/box2d_world.h"
#include "sim/lidar.h"
#include "sim/ray_caster.h"
#include "sim/robot_spec.h"
#include "sim/world_geometry.h"
#include "sim/world_spec.h"
#include "tools/bench/bench.h"
#include "tools/lab/resolve.h"

namespace {

using odolab::sim::Vec2;

// Scan origins spread over a world's free space, fixed by seed, so both casters see the same rays.
struct Workload {
  odolab::sim::WorldGeometry geometry;
  std::vector<Vec2> origins;
};

Workload MakeWorkload(const std::string& world_name) {
  Workload w;
  w.geometry = odolab::sim::BuildWorldGeometry(
      odolab::sim::LoadWorldSpec(odolab::tools::ResolveWorld(world_name)));
  w.origins = odolab::tools::ScanOrigins(w.geometry);
  return w;
}

constexpr int kBeams = 360;
constexpr double kRangeMax = 3.5;

template <typename CastFn>
void RunScans(benchmark::State& state, const Workload& w, CastFn cast) {
  std::vector<Vec2> dirs;
  for (int i = 0; i < kBeams; ++i)
    dirs.emplace_back(std::cos(i * M_PI / 180), std::sin(i * M_PI / 180));
  std::size_t k = 0;
  for (auto _ : state) {
    const Vec2& origin = w.origins[k++ % w.origins.size()];
    double sum = 0.0;
    for (const Vec2& d : dirs) {
      const double r = cast(origin, d);
      sum += std::isfinite(r) ? r : 0.0;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kBeams, benchmark::Counter::kIsRate);
}

void BM_ScanRayCaster(benchmark::State& state, const char* world) {
  const Workload w = MakeWorkload(world);
  const odolab::sim::RayCaster caster(w.geometry);
  RunScans(state, w, [&](const Vec2& o, const Vec2& d) { return caster.Cast(o, d, kRangeMax); });
}

// Ray by ray as the simulator casts its beams: from the per-cell sector lists (built before the
// timing starts; their cost is BM_SectorListsBuild's).
void BM_ScanRayCasterSectors(benchmark::State& state, const char* world) {
  const Workload w = MakeWorkload(world);
  const odolab::sim::RayCaster caster(w.geometry, odolab::sim::RayCaster::kDefaultCellSizeM,
                                      kRangeMax);
  for (const Vec2& o : w.origins) benchmark::DoNotOptimize(caster.Cast(o, {1.0, 0.0}, kRangeMax));
  RunScans(state, w, [&](const Vec2& o, const Vec2& d) { return caster.Cast(o, d, kRangeMax); });
}

// The sector lists of every origin's cell, built from scratch: the cost per cell first started
// from, and what the lists hold.
void BM_SectorListsBuild(benchmark::State& state, const char* world) {
  const Workload w = MakeWorkload(world);
  std::int64_t cells = 0;
  odolab::sim::RayCaster::SectorStats stats;
  for (auto _ : state) {
    const odolab::sim::RayCaster caster(w.geometry, odolab::sim::RayCaster::kDefaultCellSizeM,
                                        kRangeMax);
    for (const Vec2& o : w.origins) benchmark::DoNotOptimize(caster.Cast(o, {1.0, 0.0}, kRangeMax));
    stats = caster.sector_stats();
    cells += stats.cells;
  }
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsRate);
  // What the lists hold: candidates per sector answered from them, and the share of sectors
  // left to the traversal.
  state.counters["candidates_per_sector"] = static_cast<double>(stats.candidates) /
                                            static_cast<double>(stats.sectors - stats.overflowing);
  state.counters["overflowing_share"] =
      static_cast<double>(stats.overflowing) / static_cast<double>(stats.sectors);
}

void BM_ScanBox2d(benchmark::State& state, const char* world) {
  const Workload w = MakeWorkload(world);
  const odolab::sim::Box2dWorld box2d(w.geometry);
  RunScans(state, w, [&](const Vec2& o, const Vec2& d) { return box2d.RayCast(o, d, kRangeMax); });
}

// The same 360 rays as one fan from the shared origin (RayCaster::CastFan), as a scan casts them.
void BM_ScanRayCasterFan(benchmark::State& state, const char* world) {
  const Workload w = MakeWorkload(world);
  const odolab::sim::RayCaster caster(w.geometry);
  std::vector<Vec2> dirs;
  for (int i = 0; i < kBeams; ++i)
    dirs.emplace_back(std::cos(i * M_PI / 180), std::sin(i * M_PI / 180));
  std::vector<double> ranges(kBeams);
  odolab::sim::RayCaster::FanScratch scratch;
  std::size_t k = 0;
  for (auto _ : state) {
    caster.CastFan(w.origins[k++ % w.origins.size()], 0.0, M_PI / 180, dirs, kRangeMax, ranges,
                   scratch);
    benchmark::DoNotOptimize(ranges.data());
  }
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kBeams, benchmark::Counter::kIsRate);
}

// The whole LDS-01 model: ray casts plus the inside test, noise and conventions.
void BM_ScanLidarModel(benchmark::State& state, const char* world) {
  const Workload w = MakeWorkload(world);
  const odolab::sim::RayCaster caster(w.geometry);
  const odolab::sim::Lidar lidar(odolab::sim::LidarSpec{}, caster);
  odolab::sim::Rng rng(1, "lidar");
  std::size_t k = 0;
  for (auto _ : state) {
    const Vec2& o = w.origins[k++ % w.origins.size()];
    benchmark::DoNotOptimize(lidar.Scan({o.x() + 0.064, o.y(), 0.0}, 0.0, rng));
  }
  state.counters["rays_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kBeams, benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_ScanRayCaster, turtlebot3_world, "turtlebot3_world");
BENCHMARK_CAPTURE(BM_ScanRayCasterFan, turtlebot3_world, "turtlebot3_world");
BENCHMARK_CAPTURE(BM_ScanRayCasterSectors, turtlebot3_world, "turtlebot3_world");
BENCHMARK_CAPTURE(BM_SectorListsBuild, turtlebot3_world, "turtlebot3_world");
BENCHMARK_CAPTURE(BM_ScanBox2d, turtlebot3_world, "turtlebot3_world");
BENCHMARK_CAPTURE(BM_ScanLidarModel, turtlebot3_world, "turtlebot3_world");
BENCHMARK_CAPTURE(BM_ScanRayCaster, turtlebot3_house, "turtlebot3_house");
BENCHMARK_CAPTURE(BM_ScanRayCasterFan, turtlebot3_house, "turtlebot3_house");
BENCHMARK_CAPTURE(BM_ScanRayCasterSectors, turtlebot3_house, "turtlebot3_house");
BENCHMARK_CAPTURE(BM_SectorListsBuild, turtlebot3_house, "turtlebot3_house");
BENCHMARK_CAPTURE(BM_ScanBox2d, turtlebot3_house, "turtlebot3_house");
BENCHMARK_CAPTURE(BM_ScanLidarModel, turtlebot3_house, "turtlebot3_house");

}  // namespace
