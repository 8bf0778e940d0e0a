#include "tools/lab/control/rotate_in_place.h"

#include <cmath>
#include <numbers>

#include "tools/lab/control/speed_profile.h"

namespace odolab::tools {

RotateInPlace::RotateInPlace(const RotateInPlaceOptions& options)
    : options_(options), ramp_(options.angular_acceleration_radps2) {}

base::Twist RotateInPlace::Command(const ControlInput& input) {
  const double yaw = (options_.stop_by == StopBy::kOdometry ? input.odometry : input.truth).yaw_rad;
  if (!started_) {
    started_ = true;
    start_s_ = input.t_s;
    last_yaw_ = yaw;
  }
  turned_ += base::WrapAngle(yaw - last_yaw_);
  last_yaw_ = yaw;

  const double goal = std::abs(options_.turns) * 2.0 * std::numbers::pi;
  const double direction = options_.turns < 0.0 ? -1.0 : 1.0;
  const double w_max = options_.yaw_rate_radps;
  const double alpha = options_.angular_acceleration_radps2;
  double target = 0.0;
  if (stopped_at_s_ < 0.0) {
    double left = 0.0;
    if (options_.stop_by == StopBy::kTime) {
      const ProfilePoint profile = TimedTrapezoid(goal, w_max, alpha, input.t_s - start_s_);
      target = profile.speed;
      left = profile.left_s;
    } else {
      left = goal - direction * turned_;
      target = StoppingSpeed(left, w_max, alpha);
      if (left <= options_.tolerance_rad) left = 0.0;
    }
    if (left <= 0.0) stopped_at_s_ = input.t_s;
  }
  if (stopped_at_s_ >= 0.0) {
    target = 0.0;
    if (input.t_s - stopped_at_s_ >= kSettleS) done_ = true;
  }
  const double w = ramp_.Next(input.t_s, target, /*limit_decrease=*/false);
  return {0.0, direction * w};
}

}  // namespace odolab::tools
