// WaypointFollower: visit world-frame waypoints in order, steering by the odometry estimate (as a
// real robot must) or by the truth. Turn in place toward a waypoint that lies more than
// kTurnFirstRad off the heading, otherwise drive at the cruise speed with a proportional heading
// correction, slowing on sqrt(2 a d) for the last one.
#ifndef ODOLAB_TOOLS_LAB_CONTROL_WAYPOINT_FOLLOWER_H_
#define ODOLAB_TOOLS_LAB_CONTROL_WAYPOINT_FOLLOWER_H_

#include <vector>

#include "sim/geometry.h"
#include "tools/lab/control/controller.h"

namespace odolab::tools {

struct WaypointFollowerOptions {
  std::vector<sim::Vec2> waypoints;
  double speed_mps = 0.2;
  double yaw_rate_radps = 1.0;  // the largest commanded turn rate
  double acceleration_mps2 = 0.2;
  double angular_acceleration_radps2 = 2.0;
  double heading_gain = 2.0;  // rad/s of turn per rad of heading error
  double reached_m = 0.05;    // a waypoint counts as reached this close
  PoseSource steer_by = PoseSource::kOdometry;
};

class WaypointFollower : public Controller {
 public:
  static constexpr double kTurnFirstRad = 0.35;  // 20 degrees

  explicit WaypointFollower(const WaypointFollowerOptions& options);
  base::Twist Command(const ControlInput& input) override;
  bool Done() const override { return done_; }
  std::size_t next_waypoint() const { return next_; }

 private:
  WaypointFollowerOptions options_;
  Ramp linear_;
  Ramp angular_;
  std::size_t next_ = 0;
  double finished_at_s_ = -1.0;
  bool done_ = false;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CONTROL_WAYPOINT_FOLLOWER_H_
