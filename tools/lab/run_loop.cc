#include "tools/lab/run_loop.h"

#include <cmath>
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

void RunIncidents::Merge(const RunIncidents& other) {
  contact_steps += other.contact_steps;
  contact_s += other.contact_s;
  if (!first_contact) first_contact = other.first_contact;
  if (!stuck) stuck = other.stuck;
  if (!time_limit && other.time_limit) {
    time_limit = true;
    time_limit_s = other.time_limit_s;
  }
}

std::string DescribeIncidents(const RunIncidents& incidents) {
  std::string text;
  char part[256];
  const auto add = [&] {
    if (!text.empty()) text += "; ";
    text += part;
  };
  if (incidents.first_contact) {
    const sim::ContactEvent& c = *incidents.first_contact;
    std::snprintf(part, sizeof part,
                  "touched a solid at (%.3f, %.3f) m at t = %.2f s (the robot at (%.3f, %.3f, "
                  "%.3f)), %lld steps (%.2f s) in contact",
                  c.point.x(), c.point.y(), c.t_s, c.pose.x_m, c.pose.y_m, c.pose.yaw_rad,
                  static_cast<long long>(incidents.contact_steps), incidents.contact_s);
    add();
  }
  if (incidents.stuck) {
    const StuckEvent& s = *incidents.stuck;
    std::snprintf(part, sizeof part,
                  "stuck: no progress (< %.0f cm, < %.1f deg) in %.0f s of commanded motion since "
                  "t = %.2f s, at (%.3f, %.3f, %.3f); the run ended at t = %.2f s",
                  kStuckProgressM * 100, kStuckTurnRad * 180 / 3.141592653589793, kStuckWindowS,
                  s.since_s, s.pose.x_m, s.pose.y_m, s.pose.yaw_rad, s.t_s);
    add();
  }
  if (incidents.time_limit) {
    std::snprintf(part, sizeof part, "the time limit (%.0f s) ended the run unfinished",
                  incidents.time_limit_s);
    add();
  }
  return text;
}

std::string IncidentCode(const RunIncidents& incidents) {
  std::string code;
  const auto add = [&](const char* word) {
    if (!code.empty()) code += '+';
    code += word;
  };
  if (incidents.contact_steps > 0) add("contact");
  if (incidents.stuck) add("stuck");
  if (incidents.time_limit) add("time_limit");
  return code;
}

RunResult RunController(sim::Simulator& sim, Controller& controller, mapper::Odometry& odometry,
                        const RunSinks& sinks, double max_duration_s, const CancelToken* cancel) {
  RunResult result;
  const double start_s = sim.time_s();
  result.start_truth = sim.pose();
  const std::int64_t left0 = odometry.left_ticks();
  const std::int64_t right0 = odometry.right_ticks();
  base::Twist command = controller.Command({sim.time_s(), odometry.pose(), sim.pose()});
  sinks.Deliver(CommandSample{sim.time_s(), command});
  RunIncidents& incidents = result.incidents;
  const std::int64_t contacts0 = sim.contact_steps();
  // The window of commanded motion in which the robot must make progress.
  bool window_open = false;
  double window_s = 0.0;
  base::Pose2 window_pose;
  while (!controller.Done() && sim.time_s() - start_s < max_duration_s) {
    const double dt = sim.options().dt_s;
    const std::int64_t contacts = sim.contact_steps();
    const sim::StepEvents& events = sim.Step(command);
    if (sim.contact_steps() > contacts) {
      incidents.contact_s += dt;
      if (!incidents.first_contact) incidents.first_contact = sim.last_contact();
    }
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
      sinks.Deliver(CommandSample{encoder->stamp_s, command});
      // Progress: the window restarts whenever the robot has moved, or is not asked to.
      const base::Pose2 now = sim.pose();
      const bool moving = std::abs(command.linear_mps) >= kStuckMinSpeedMps ||
                          std::abs(command.angular_radps) >= kStuckMinTurnRadps;
      if (!moving) {
        window_open = false;
      } else if (!window_open ||
                 std::hypot(now.x_m - window_pose.x_m, now.y_m - window_pose.y_m) >
                     kStuckProgressM ||
                 std::abs(base::WrapAngle(now.yaw_rad - window_pose.yaw_rad)) > kStuckTurnRad) {
        window_open = true;
        window_s = sim.time_s();
        window_pose = now;
      } else if (sim.time_s() - window_s >= kStuckWindowS) {
        incidents.stuck = StuckEvent{window_s, sim.time_s(), now};
        break;
      }
    }
  }
  incidents.contact_steps = sim.contact_steps() - contacts0;
  result.completed = controller.Done();
  if (!result.completed && !incidents.stuck) {
    incidents.time_limit = true;
    incidents.time_limit_s = max_duration_s;
  }
  result.duration_s = sim.time_s() - start_s;
  result.end_truth = sim.pose();
  result.end_odometry = odometry.pose();
  result.left_ticks = odometry.left_ticks() - left0;
  result.right_ticks = odometry.right_ticks() - right0;
  return result;
}

}  // namespace odolab::tools
