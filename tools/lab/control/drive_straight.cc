#include "tools/lab/control/drive_straight.h"

#include <cmath>

#include "tools/lab/control/speed_profile.h"

namespace odolab::tools {
namespace {

// Distance from 'start' along its heading to 'now'.
double Progress(const base::Pose2& start, const base::Pose2& now) {
  return start.ToLocal(now.translation()).x();
}

}  // namespace

DriveStraight::DriveStraight(const DriveStraightOptions& options)
    : options_(options), ramp_(options.acceleration_mps2) {}

base::Twist DriveStraight::Command(const ControlInput& input) {
  if (!started_) {
    started_ = true;
    start_s_ = input.t_s;
    start_odometry_ = input.odometry;
    start_truth_ = input.truth;
  }
  const double goal = std::abs(options_.distance_m);
  const double direction = options_.distance_m < 0.0 ? -1.0 : 1.0;
  const double v_max = options_.speed_mps;
  const double a = options_.acceleration_mps2;
  double target = 0.0;
  if (stopped_at_s_ < 0.0) {
    double left = 0.0;
    switch (options_.stop_by) {
      case StopBy::kTime: {
        const ProfilePoint profile = TimedTrapezoid(goal, v_max, a, input.t_s - start_s_);
        target = profile.speed;
        left = profile.left_s;
        break;
      }
      case StopBy::kOdometry:
      case StopBy::kTruth: {
        const base::Pose2& start =
            options_.stop_by == StopBy::kTruth ? start_truth_ : start_odometry_;
        const base::Pose2& now = options_.stop_by == StopBy::kTruth ? input.truth : input.odometry;
        left = goal - direction * Progress(start, now);
        target = StoppingSpeed(left, v_max, a);
        break;
      }
    }
    if (left <= 0.0) stopped_at_s_ = input.t_s;
  }
  if (stopped_at_s_ >= 0.0) {
    target = 0.0;
    if (input.t_s - stopped_at_s_ >= kSettleS) done_ = true;
  }
  // Speed-ups are ramped at the acceleration limit; the deceleration profile is followed as is.
  const double v = ramp_.Next(input.t_s, target, /*limit_decrease=*/false);
  return {direction * v, 0.0};
}

}  // namespace odolab::tools
