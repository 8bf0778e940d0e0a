#include "tools/ros/live_robot.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "mapper/base/input_error.h"
#include "mapper/odometry.h"
#include "sim/lidar_sensor.h"
#include "sim/simulator.h"
#include "sim/truth_sensor.h"
#include "tools/lab/drive_record.h"
#include "tools/lab/run_loop.h"

namespace odolab::tools {

std::string DescribeLiveRun(const LiveRobotSummary& s) {
  char line[256];
  std::snprintf(line, sizeof line,
                "ran %.2f simulated s: %lld /sensor_state (%lld dropped), %lld /scan; received "
                "%lld cmd_vel, %lld reset",
                s.duration_s, static_cast<long long>(s.sensor_states),
                static_cast<long long>(s.dropped), static_cast<long long>(s.scans),
                static_cast<long long>(s.commands), static_cast<long long>(s.resets));
  return line;
}

LiveRobotSummary RunLiveRobot(const LiveRobotOptions& options, ros1::MessageSink& sink,
                              ros1::LiveInputs& inputs, const CancelToken* cancel,
                              std::ostream& log) {
  if (!(options.rate >= 0.0 && std::isfinite(options.rate))) {
    throw base::InputError("--rate", 0, "", "must be finite and >= 0 (0: as fast as possible)");
  }
  if (!(options.max_duration_s >= 0.0 && std::isfinite(options.max_duration_s))) {
    throw base::InputError("--max-duration", 0, "", "must be >= 0 and finite");
  }
  const RunSetup setup =
      LoadRunSetup(options.world, options.robot, options.overrides, options.seed);
  sim::SimOptions sim_options;
  sim_options.dt_s = options.dt_s;
  RequirePhysicsStep(setup.robot, sim_options, "--dt");
  sim::Simulator sim(setup.world, setup.robot, sim_options, setup.seed);
  // The firmware's odometry, in odom: from the origin, as after the lab's reset.
  mapper::Odometry odometry(NominalOdometry(setup.robot, mapper::Integration::kMidpoint));
  FirmwareTiming timing = options.timing;
  timing.seed = setup.seed;
  FirmwareTopics firmware(sink, setup.robot, timing);
  const base::OccupancyValues truth = TruthGrid(setup.world);
  PublishLatched(sink, setup.robot, truth, sim.time_s());

  LiveRobotSummary summary;
  base::Twist command;
  bool reset_pending = false;
  bool have_truth = false;
  sim::TruthSample last_truth;
  const double clock_period = 1.0 / options.clock_rate_hz;
  std::int64_t clock_ticks = 0;
  const auto wall_start = std::chrono::steady_clock::now();
  const auto finish = [&] {
    summary.duration_s = sim.time_s();
    summary.sensor_states = firmware.published();
    summary.dropped = firmware.dropped();
    summary.contact_steps = sim.contact_steps();
    log << DescribeLiveRun(summary) << "\n";
    if (const auto& contact = sim.first_contact()) {
      char line[160];
      std::snprintf(line, sizeof line,
                    "warning: the robot touched a solid at (%.3f, %.3f) m at t = %.2f s (%lld "
                    "steps in contact)\n",
                    contact->point.x(), contact->point.y(), contact->t_s,
                    static_cast<long long>(summary.contact_steps));
      log << line;
    }
  };
  while (inputs.ok()) {
    if (IsCancelled(cancel)) {
      finish();
      char where[64];
      std::snprintf(where, sizeof where, "at simulated t = %.2f s", sim.time_s());
      throw Cancelled(where);
    }
    if (options.max_duration_s > 0.0 && sim.time_s() >= options.max_duration_s - 1e-9) break;
    const ros1::NodeInputs in = inputs.Poll();
    if (in.have_command) {
      ++summary.commands;
      if (std::isfinite(in.linear_x) && std::isfinite(in.angular_z)) {
        command = {in.linear_x, in.angular_z};
      }
    }
    if (in.resets > 0) {
      summary.resets += in.resets;
      reset_pending = true;
    }

    const sim::StepEvents& events = sim.Step(command);
    if (const auto* e = events.Get<base::EncoderSample>()) {
      base::Pose2 pose = odometry.Update(*e);
      if (reset_pending) {
        firmware.Reset(*e);
        odometry.ResetPose({});
        pose = {};
        reset_pending = false;
      }
      // The truth sample is taken at the encoder's instant (sim/truth_sensor.h).
      const auto* t = events.Get<sim::TruthSample>();
      firmware.Publish(*e, options.odom == OdomSource::kGazebo && t != nullptr ? t->pose : pose);
    }
    if (const auto* t = events.Get<sim::TruthSample>()) {
      PublishTruth(sink, *t, have_truth ? &last_truth : nullptr);
      last_truth = *t;
      have_truth = true;
    }
    if (const auto* r = events.Get<sim::LidarRevolution>()) {
      sink.LaserScan("/scan", ScanMessage(*r->scan));
      ++summary.scans;
    }
    while (static_cast<double>(clock_ticks) * clock_period <= sim.time_s() + 1e-9) {
      sink.Clock("/clock", static_cast<double>(clock_ticks) * clock_period);
      ++clock_ticks;
    }
    if (options.rate > 0.0) {
      // Real time times the rate: sleep while the simulation is ahead of the wall clock.
      const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(sim.time_s() / options.rate));
      if (due > std::chrono::steady_clock::now()) std::this_thread::sleep_until(due);
    }
  }
  finish();
  return summary;
}

}  // namespace odolab::tools
