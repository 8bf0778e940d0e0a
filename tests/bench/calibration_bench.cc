// Calibration speed: 1000 trials of the lab's 10 m radius experiment on calibration_hall, on all
// cores (2 here), wall-clock time (the target: at most 30 s on 2 cores).
//   build/calibration_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <thread>

#include "tools/lab/calibration/experiments.h"
#include "tools/lab/resolve.h"

namespace {

using namespace odolab;

void BM_RadiusExperiment1000Trials(benchmark::State& state) {
  const sim::WorldSpec world = sim::LoadWorldSpec(tools::ResolveWorld("calibration_hall"));
  const sim::RobotSpec robot = sim::LoadRobotSpec(tools::ResolveRobot("waffle_pi"));
  tools::RadiusExperimentOptions options;
  options.variation.start_jitter_m = 0.1;
  const int trials = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(tools::RunRadiusExperiment(world, robot, options, trials, 1, 0));
  }
  state.counters["trials_per_s"] = benchmark::Counter(
      static_cast<double>(trials) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["threads"] = std::thread::hardware_concurrency();
}
BENCHMARK(BM_RadiusExperiment1000Trials)
    ->Arg(1000)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
