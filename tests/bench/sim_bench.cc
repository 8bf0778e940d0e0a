// Simulator speed: the real-time factor (simulated seconds per wall-clock second) of the Waffle
// Pi with its LiDAR in turtlebot3_world, one thread, driving the lanes between the pillars by
// odometry; and the memory it holds over a simulated hour.
//   build/sim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "mapper/odometry.h"
#include "sim/simulator.h"
#include "tools/bench/bench.h"
#include "tools/lab/resolve.h"
#include "tools/lab/run_loop.h"

namespace {

using namespace odolab;

// The mapping runs' sensors (LiDAR and gyro on), the same without the gyro (its cost), and the
// calibration runs' (both off).
void BM_RealTimeFactor(benchmark::State& state, bool lidar, bool imu) {
  const sim::WorldSpec world = sim::LoadWorldSpec(tools::ResolveWorld("turtlebot3_world"));
  const sim::RobotSpec robot = sim::LoadRobotSpec(tools::ResolveRobot("waffle_pi"));
  sim::SimOptions options;
  options.lidar_enabled = lidar;
  options.imu_enabled = imu;
  constexpr double kSimulatedS = 60.0;
  for (auto _ : state) {
    sim::Simulator sim(world, robot, options, 1);
    mapper::Odometry odometry(tools::NominalOdometry(robot, mapper::Integration::kMidpoint),
                              sim.pose());
    std::unique_ptr<tools::Controller> loop = tools::LanesLoop(20);
    std::int64_t scans = 0;
    tools::RunSinks sinks;
    sinks.On<sim::LidarRevolution>([&](const sim::LidarRevolution&) { ++scans; });
    const tools::RunResult result = tools::RunController(sim, *loop, odometry, sinks, kSimulatedS);
    benchmark::DoNotOptimize(result);
    benchmark::DoNotOptimize(scans);
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      kSimulatedS * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_RealTimeFactor, turtlebot3_world_with_lidar, true, true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RealTimeFactor, turtlebot3_world_with_lidar_no_imu, true, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RealTimeFactor, turtlebot3_world_no_lidar, false, false)
    ->Unit(benchmark::kMillisecond);

// One simulated hour; the resident memory after 10 and after 60 simulated minutes.
void BM_MemoryOverAnHour(benchmark::State& state) {
  const sim::WorldSpec world = sim::LoadWorldSpec(tools::ResolveWorld("turtlebot3_world"));
  const sim::RobotSpec robot = sim::LoadRobotSpec(tools::ResolveRobot("waffle_pi"));
  double at_10_min = 0.0;
  double at_60_min = 0.0;
  for (auto _ : state) {
    sim::Simulator sim(world, robot, {}, 1);
    mapper::Odometry odometry(tools::NominalOdometry(robot, mapper::Integration::kMidpoint),
                              sim.pose());
    std::unique_ptr<tools::Controller> loop = tools::LanesLoop(1000);
    tools::RunController(sim, *loop, odometry, {}, 600.0);
    at_10_min = tools::ResidentKb();
    tools::RunController(sim, *loop, odometry, {}, 3000.0);
    at_60_min = tools::ResidentKb();
  }
  state.counters["rss_at_10_min_kb"] = at_10_min;
  state.counters["rss_growth_10_to_60_min_kb"] = at_60_min - at_10_min;
}
BENCHMARK(BM_MemoryOverAnHour)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
