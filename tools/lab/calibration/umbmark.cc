#include "tools/lab/calibration/umbmark.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mapper/odometry.h"
#include "sim/simulator.h"
#include "tools/lab/calibration/trials.h"
#include "tools/lab/control/sequence.h"
#include "tools/lab/run_loop.h"

namespace odolab::tools {
namespace {

constexpr double kRunLimitS = 1200.0;

struct ReturnError {
  double x = 0.0, y = 0.0;
  RunIncidents incidents;
};

// One square: the return error, true minus odometry, in the frame of the start heading.
ReturnError RunSquare(const std::shared_ptr<const sim::Model>& model, const UmbmarkOptions& options,
                      Direction direction, std::uint64_t seed, const CancelToken* cancel) {
  const sim::RobotSpec& robot = model->robot;
  sim::SimOptions sim_options;
  sim_options.dt_s = options.dt_s;
  sim_options.lidar_enabled = false;
  sim_options.imu_enabled = false;
  sim::Simulator sim(model, sim_options, seed);
  const base::Pose2 start = sim.pose();
  mapper::Odometry odometry(NominalOdometry(robot, options.integration), start);
  const std::unique_ptr<Controller> square = MakeSquarePath(
      {options.side_m, direction, options.speed_mps, options.yaw_rate_radps, StopBy::kOdometry});
  const RunResult run = RunController(sim, *square, odometry, {}, kRunLimitS, cancel);
  // The return error, true minus odometry, in the frame of the start heading.
  const base::Pose2 heading{run.end_odometry.x_m, run.end_odometry.y_m, start.yaw_rad};
  const sim::Vec2 error = heading.ToLocal(run.end_truth.translation());
  return {error.x(), error.y(), run.incidents};
}

// The seeds of a round's runs and of the validation runs never meet.
constexpr int kValidationRound = 1000;

// Runs 'n' clockwise and 'n' counter-clockwise squares with 'robot''s parameters (seeds of round
// 'round') and applies the closed forms (calibration.md 1.3).
UmbmarkRound RunRound(const sim::WorldSpec& world, const sim::RobotSpec& robot,
                      const UmbmarkOptions& options, std::uint64_t seed, int round, int jobs,
                      const CancelToken* cancel) {
  const double L = options.side_m;
  const int n = options.runs_per_direction;
  const std::shared_ptr<const sim::Model> model = sim::CompileModel(world, robot);
  const std::vector<ReturnError> errors = RunTrials<ReturnError>(
      2 * n, jobs,
      [&](int i) {
        return RunSquare(model, options,
                         i < n ? Direction::kClockwise : Direction::kCounterClockwise,
                         TrialSeed(seed, round * 1000 + i), cancel);
      },
      cancel);
  UmbmarkRound r;
  r.used = robot.nominal;
  for (const ReturnError& e : errors) {
    if (!e.incidents.clean() && r.failed_runs++ == 0) r.first_failure = e.incidents;
  }
  for (int i = 0; i < n; ++i) {
    r.x_cw += errors[i].x / n;
    r.y_cw += errors[i].y / n;
    r.x_ccw += errors[n + i].x / n;
    r.y_ccw += errors[n + i].y / n;
  }
  r.e_max_syst_m = std::max(std::hypot(r.x_cw, r.y_cw), std::hypot(r.x_ccw, r.y_ccw));
  double scatter_cw = 0.0, scatter_ccw = 0.0;
  for (int i = 0; i < n; ++i) {
    scatter_cw += (std::pow(errors[i].x - r.x_cw, 2) + std::pow(errors[i].y - r.y_cw, 2)) / n;
    scatter_ccw +=
        (std::pow(errors[n + i].x - r.x_ccw, 2) + std::pow(errors[n + i].y - r.y_ccw, 2)) / n;
  }
  r.e_nonsys_m = std::sqrt(std::max(scatter_cw, scatter_ccw));
  // The closed forms, the x- and y-based estimates averaged.
  const double alpha_x = (r.x_cw + r.x_ccw) / (-4.0 * L);
  const double beta_x = (r.x_cw - r.x_ccw) / (-4.0 * L);
  const double alpha_y = (r.y_cw - r.y_ccw) / (-4.0 * L);
  const double beta_y = (r.y_cw + r.y_ccw) / (-4.0 * L);
  r.alpha_rad = 0.5 * (alpha_x + alpha_y);
  r.beta_rad = 0.5 * (beta_x + beta_y);
  const double b = robot.nominal.wheel_separation;
  if (r.beta_rad != 0.0) {
    const double radius = (L / 2.0) / std::sin(r.beta_rad / 2.0);
    r.e_d = (radius + b / 2.0) / (radius - b / 2.0);
  }
  r.e_b = (std::numbers::pi / 2.0) / (std::numbers::pi / 2.0 - r.alpha_rad);
  return r;
}

}  // namespace

UmbmarkResult RunUmbmark(const sim::WorldSpec& world, const sim::RobotSpec& robot,
                         const UmbmarkOptions& options, std::uint64_t seed, int jobs,
                         const CancelToken* cancel) {
  UmbmarkResult result;
  sim::RobotSpec current = robot;
  // Each fitted round is followed by its correction (none with 0 iterations: the one round then
  // only measures).
  const int fitted = std::max(1, options.iterations);
  for (int round = 0; round < fitted; ++round) {
    const UmbmarkRound r = RunRound(world, current, options, seed, round, jobs, cancel);
    result.rounds.push_back(r);
    if (round >= options.iterations) break;
    // Correct: the wheelbase by E_b; the diameters by c_L = 2 / (E_d + 1), c_R = 2 / (1/E_d + 1),
    // which keep their mean.
    current.nominal.wheel_separation *= r.e_b;
    current.nominal.wheel_radius_left *= 2.0 / (r.e_d + 1.0);
    current.nominal.wheel_radius_right *= 2.0 / (1.0 / r.e_d + 1.0);
    result.e_d *= r.e_d;
    result.e_b *= r.e_b;
  }
  result.corrected = current.nominal;
  result.e_max_syst_before_m = result.rounds.front().e_max_syst_m;
  result.validation = RunRound(world, current, options, seed, kValidationRound, jobs, cancel);
  result.e_max_syst_after_m = result.validation.e_max_syst_m;
  result.e_max_syst_floor_m =
      result.validation.e_nonsys_m / std::sqrt(static_cast<double>(options.runs_per_direction));
  result.e_nonsys_m = result.validation.e_nonsys_m;
  result.improvement_factor = result.validation.e_max_syst_m > 0.0
                                  ? result.e_max_syst_before_m / result.validation.e_max_syst_m
                                  : INFINITY;
  const sim::DriveModel drive = sim::MakeDriveModel(robot);
  result.e_d_true = drive.wheel_radius_m[sim::kRight] / drive.wheel_radius_m[sim::kLeft];
  result.e_b_true = robot.wheel_separation / robot.nominal.wheel_separation;
  return result;
}

}  // namespace odolab::tools
