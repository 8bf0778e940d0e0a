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
    const sim::StepEvents& events = sim.Step(command);
    const base::EncoderSample* encoder = nullptr;
    base::Pose2 estimate;
    for (const sim::StepEvents::Entry& entry : events.entries()) {
      if (entry.type == sim::MessageTypeOf<base::EncoderSample>()) {
        if (IsCancelled(cancel)) {
          char where[64];
          std::snprintf(where, sizeof where, "at simulated t = %.2f s", sim.time_s());
          throw Cancelled(where);
        }
        encoder = static_cast<const base::EncoderSample*>(entry.message);
        estimate = odometry.Update(*encoder);
        sinks.Deliver(entry);
        sinks.Deliver(OdometrySample{encoder->stamp_s, estimate});
      } else {
        sinks.Deliver(entry);
      }
    }
    if (encoder != nullptr) {
      const sim::TruthSample* truth = events.Get<sim::TruthSample>();
      command = controller.Command({encoder->stamp_s, estimate, truth->pose});
    }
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
