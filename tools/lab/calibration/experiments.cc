#include "tools/lab/calibration/experiments.h"

#include <cmath>
#include <numbers>

#include "mapper/odometry.h"
#include "sim/rng.h"
#include "sim/simulator.h"
#include "tools/lab/calibration/trials.h"
#include "tools/lab/control/rotate_in_place.h"
#include "tools/lab/run_loop.h"

namespace odolab::tools {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// A trial that has not finished in this much simulated time is stuck (against a wall).
constexpr double kTrialLimitS = 600.0;

// The trial's start: the world's spawn moved by the seeded jitter.
base::Pose2 StartPose(const sim::WorldSpec& world, const TrialVariation& variation, sim::Rng& rng) {
  base::Pose2 start = world.spawn;
  start.x_m += rng.Uniform(-variation.start_jitter_m, variation.start_jitter_m);
  start.y_m += rng.Uniform(-variation.start_jitter_m, variation.start_jitter_m);
  start.yaw_rad = base::WrapAngle(
      start.yaw_rad + rng.Uniform(-variation.start_yaw_jitter_rad, variation.start_yaw_jitter_rad));
  return start;
}

sim::SimOptions CalibrationSim(double dt_s) {
  sim::SimOptions options;
  options.dt_s = dt_s;
  options.lidar_enabled = false;  // the experiments need only the encoders and a tape
  options.imu_enabled = false;
  return options;
}

double TicksToRadians(std::int64_t ticks, int ticks_per_rev) {
  return kTwoPi * static_cast<double>(ticks) / ticks_per_rev;
}

// What every trial starts from: its own seed and random stream, the start jittered by it, a
// Simulator on the shared model and the robot's odometry from there.
struct TrialStart {
  TrialStart(const std::shared_ptr<const sim::Model>& model, const TrialVariation& variation,
             double dt_s, mapper::Integration integration, std::uint64_t run_seed, int index)
      : seed(TrialSeed(run_seed, index)),
        rng(seed, "trial"),
        start(StartPose(model->world, variation, rng)),
        sim(model, CalibrationSim(dt_s), seed, start),
        odometry(NominalOdometry(model->robot, integration), start) {}

  const std::uint64_t seed;
  sim::Rng rng;
  const base::Pose2 start;
  sim::Simulator sim;
  mapper::Odometry odometry;
};

}  // namespace

std::string FailedTrials::Describe(int trials) const {
  if (indices.empty()) return "";
  const std::string first_text =
      "trial " + std::to_string(indices.front()) + ": " + DescribeIncidents(first);
  if (count() == trials) {
    return "no valid trial (all " + std::to_string(trials) + " failed); " + first_text;
  }
  return std::to_string(count()) + " of " + std::to_string(trials) +
         " trials failed and are left out of the estimate; " + first_text;
}

RadiusTrial RunRadiusTrial(const std::shared_ptr<const sim::Model>& model,
                           const RadiusExperimentOptions& options, std::uint64_t seed, int index,
                           const CancelToken* cancel) {
  const sim::RobotSpec& robot = model->robot;
  TrialStart t(model, options.variation, options.dt_s, options.integration, seed, index);
  RadiusTrial trial;
  trial.index = index;
  trial.seed = t.seed;
  DriveStraight drive(
      {options.distance_m, options.speed_mps, options.acceleration_mps2, options.stop_by});
  const RunResult run = RunController(t.sim, drive, t.odometry, {}, kTrialLimitS, cancel);

  trial.true_displacement_m =
      std::hypot(run.end_truth.x_m - run.start_truth.x_m, run.end_truth.y_m - run.start_truth.y_m);
  trial.tape_m = trial.true_displacement_m + options.tape_noise_m * t.rng.Normal();
  trial.left_ticks = run.left_ticks;
  trial.right_ticks = run.right_ticks;
  trial.wheel_angle_sum_rad =
      TicksToRadians(run.left_ticks + run.right_ticks, robot.encoder.ticks_per_rev);
  trial.true_heading_change_rad = base::WrapAngle(run.end_truth.yaw_rad - run.start_truth.yaw_rad);
  trial.incidents = run.incidents;
  // The lab's formula: x = r/2 sum(dphi_r + dphi_l).
  trial.radius_m = 2.0 * trial.tape_m / trial.wheel_angle_sum_rad;
  return trial;
}

RadiusResult RunRadiusExperiment(const sim::WorldSpec& world, const sim::RobotSpec& robot,
                                 const RadiusExperimentOptions& options, int trials,
                                 std::uint64_t seed, int jobs, const CancelToken* cancel) {
  RadiusResult result;
  const std::shared_ptr<const sim::Model> model = sim::CompileModel(world, robot);
  result.trials = RunTrials<RadiusTrial>(
      trials, jobs, [&](int i) { return RunRadiusTrial(model, options, seed, i, cancel); }, cancel);
  result.failed = CollectFailures(result.trials);
  std::vector<double> estimates;
  for (const RadiusTrial& t : result.trials) {
    if (t.valid()) estimates.push_back(t.radius_m);
  }
  result.estimate = Summarize(estimates);
  result.truth_mean_radius_m = 0.5 * (robot.wheel_radius_left + robot.wheel_radius_right);
  result.bias_m = result.estimate.mean - result.truth_mean_radius_m;
  result.relative_bias = result.bias_m / result.truth_mean_radius_m;
  result.expected_ticks_per_wheel =
      robot.encoder.ticks_per_rev * options.distance_m / (kTwoPi * robot.nominal.wheel_radius);
  return result;
}

SeparationTrial RunSeparationTrial(const std::shared_ptr<const sim::Model>& model,
                                   const SeparationExperimentOptions& options, std::uint64_t seed,
                                   int index, const CancelToken* cancel) {
  const sim::RobotSpec& robot = model->robot;
  TrialStart t(model, options.variation, options.dt_s, options.integration, seed, index);
  SeparationTrial trial;
  trial.index = index;
  trial.seed = t.seed;
  // The pointer's alignment error: the stop is aimed this far past the N turns the formula
  // assumes.
  trial.pointer_error_rad = options.pointer_noise_rad * t.rng.Normal();
  RotateInPlace rotate({options.turns + trial.pointer_error_rad / kTwoPi, options.yaw_rate_radps,
                        options.angular_acceleration_radps2, options.stop_by,
                        options.tolerance_rad});
  // The true turn is accumulated from the truth samples (the heading wraps).
  double turned = 0.0;
  double last_yaw = t.start.yaw_rad;
  RunSinks sinks;
  sinks.On<sim::TruthSample>([&](const sim::TruthSample& sample) {
    turned += base::WrapAngle(sample.pose.yaw_rad - last_yaw);
    last_yaw = sample.pose.yaw_rad;
  });
  const RunResult run = RunController(t.sim, rotate, t.odometry, sinks, kTrialLimitS, cancel);
  turned += base::WrapAngle(run.end_truth.yaw_rad - last_yaw);
  trial.true_turns = turned / kTwoPi;
  trial.incidents = run.incidents;
  trial.left_ticks = run.left_ticks;
  trial.right_ticks = run.right_ticks;
  const double r = options.radius_m.value_or(robot.nominal.wheel_radius);
  const double difference =
      TicksToRadians(run.right_ticks - run.left_ticks, robot.encoder.ticks_per_rev);
  // The lab's formula: theta = r/(2b) sum(dphi_r - dphi_l) with theta = N 2 pi, so b is the
  // half-track; the wheel separation is twice it.
  trial.half_track_m = r / 2.0 * difference / (options.turns * kTwoPi);
  trial.separation_m = 2.0 * trial.half_track_m;
  return trial;
}

SeparationResult RunSeparationExperiment(const sim::WorldSpec& world, const sim::RobotSpec& robot,
                                         const SeparationExperimentOptions& options, int trials,
                                         std::uint64_t seed, int jobs, const CancelToken* cancel) {
  SeparationResult result;
  const std::shared_ptr<const sim::Model> model = sim::CompileModel(world, robot);
  result.trials = RunTrials<SeparationTrial>(
      trials, jobs, [&](int i) { return RunSeparationTrial(model, options, seed, i, cancel); },
      cancel);
  result.failed = CollectFailures(result.trials);
  std::vector<double> separations, halves;
  for (const SeparationTrial& t : result.trials) {
    if (!t.valid()) continue;
    separations.push_back(t.separation_m);
    halves.push_back(t.half_track_m);
  }
  result.estimate = Summarize(separations);
  result.half_track = Summarize(halves);
  result.radius_used_m = options.radius_m.value_or(robot.nominal.wheel_radius);
  result.truth_separation_m = robot.wheel_separation;
  result.bias_m = result.estimate.mean - result.truth_separation_m;
  result.relative_bias = result.bias_m / result.truth_separation_m;
  // Each wheel rolls N pi s: 4096 N pi s / (2 pi r) = 2048 N s / r (20480 s / r for N = 10).
  result.expected_ticks_per_wheel = robot.encoder.ticks_per_rev / 2.0 * options.turns *
                                    robot.nominal.wheel_separation / robot.nominal.wheel_radius;
  return result;
}

}  // namespace odolab::tools
