#include "tools/lab/control/waypoint_follower.h"

#include <cmath>

#include "tools/lab/control/speed_profile.h"

namespace odolab::tools {

WaypointFollower::WaypointFollower(const WaypointFollowerOptions& options)
    : options_(options),
      linear_(options.acceleration_mps2),
      angular_(options.angular_acceleration_radps2) {}

base::Twist WaypointFollower::Command(const ControlInput& input) {
  const base::Pose2& pose = Select(input, options_.steer_by);
  // Skip the waypoints already within reach.
  while (next_ < options_.waypoints.size() &&
         std::hypot(options_.waypoints[next_].x() - pose.x_m,
                    options_.waypoints[next_].y() - pose.y_m) < options_.reached_m) {
    ++next_;
  }
  double v = 0.0;
  double w = 0.0;
  if (next_ < options_.waypoints.size()) {
    const sim::Vec2& goal = options_.waypoints[next_];
    const double dx = goal.x() - pose.x_m;
    const double dy = goal.y() - pose.y_m;
    const double distance = std::hypot(dx, dy);
    const double error = base::WrapAngle(std::atan2(dy, dx) - pose.yaw_rad);
    w = std::clamp(options_.heading_gain * error, -options_.yaw_rate_radps,
                   options_.yaw_rate_radps);
    if (std::abs(error) < kTurnFirstRad) {
      const bool last = next_ + 1 == options_.waypoints.size();
      v = last ? StoppingSpeed(distance, options_.speed_mps, options_.acceleration_mps2)
               : options_.speed_mps;
      v *= std::cos(error);  // less forward speed while still turning
    }
  } else if (finished_at_s_ < 0.0) {
    finished_at_s_ = input.t_s;
  }
  if (finished_at_s_ >= 0.0 && input.t_s - finished_at_s_ >= kSettleS) done_ = true;
  return {linear_.Next(input.t_s, v, /*limit_decrease=*/false), angular_.Next(input.t_s, w)};
}

}  // namespace odolab::tools
