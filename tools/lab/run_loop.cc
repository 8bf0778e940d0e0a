#include "tools/lab/run_loop.h"

#include <cstdio>

namespace odolab::tools {

mapper::OdometryOptions NominalOdometry(const sim::RobotSpec& robot,
                                        mapper::Integration integration) {
  mapper::OdometryOptions options;
  options.wheel_radius_left_m = robot.nominal.wheel_radius_left;
  options.wheel_radius_right_m = robot.nominal.wheel_radius_right;
  options.wheel_separation_m = robot.nominal.wheel_separation;
  options.ticks_per_rev = robot.encoder.ticks_per_rev;
  options.integration = integration;
  return options;
}

RunResult RunController(sim::Simulator& sim, Controller& controller, mapper::Odometry& odometry,
                        const RunSinks& sinks, double max_duration_s, const CancelToken* cancel) {
  RunResult result;
  const double start_s = sim.time_s();
  result.start_truth = sim.pose();
  const std::int64_t left0 = odometry.left_ticks();
  const std::int64_t right0 = odometry.right_ticks();
  base::Twist command = controller.Command({sim.time_s(), odometry.pose(), sim.pose()});
  while (!controller.Done() && sim.time_s() - start_s < max_duration_s) {
    const sim::StepEvents events = sim.Step(command);
    if (events.encoder) {
      if (IsCancelled(cancel)) {
        char where[64];
        std::snprintf(where, sizeof where, "at simulated t = %.2f s", sim.time_s());
        throw Cancelled(where);
      }
      const base::Pose2& estimate = odometry.Update(*events.encoder);
      if (sinks.encoder) sinks.encoder(*events.encoder);
      if (sinks.odometry) sinks.odometry(events.encoder->stamp_s, estimate);
      if (sinks.truth && events.truth) sinks.truth(*events.truth);
      command = controller.Command({events.encoder->stamp_s, estimate, events.truth->pose});
    }
    if (events.scan != nullptr && sinks.scan) sinks.scan(*events.scan, events.scan_start_pose);
  }
  result.completed = controller.Done();
  result.duration_s = sim.time_s() - start_s;
  result.end_truth = sim.pose();
  result.end_odometry = odometry.pose();
  result.left_ticks = odometry.left_ticks() - left0;
  result.right_ticks = odometry.right_ticks() - right0;
  return result;
}

}  // namespace odolab::tools
