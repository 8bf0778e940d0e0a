// Controller: the robot software's motion commands, as plain objects. Each is asked for a twist
// at the motor-control rate with what the robot knows (its odometry) and, for the experiments'
// "tape measure" and "laser pointer" stops, the ground truth.
#ifndef ODOLAB_TOOLS_LAB_CONTROL_CONTROLLER_H_
#define ODOLAB_TOOLS_LAB_CONTROL_CONTROLLER_H_

#include <algorithm>
#include <cmath>

#include "mapper/base/messages.h"

namespace odolab::tools {

struct ControlInput {
  double t_s = 0.0;
  base::Pose2 odometry;  // the robot's own estimate (what a real robot steers by)
  base::Pose2 truth;     // the true pose (what a tape measure or a laser pointer sees)
};

// Which pose a controller judges progress or steers by.
enum class PoseSource { kOdometry, kTruth };

class Controller {
 public:
  virtual ~Controller() = default;
  // Returns the twist to command now.
  virtual base::Twist Command(const ControlInput& input) = 0;
  // True once the motion is over (the robot commanded to rest and given time to settle).
  virtual bool Done() const = 0;
};

// Limits how fast a commanded speed may change: the acceleration-limited ramp every controller
// puts its output through.
class Ramp {
 public:
  explicit Ramp(double max_rate) : max_rate_(max_rate) {}
  // Returns 'target' moved from the last output by at most max_rate * (t - last t).
  // The first call starts from rest. With 'limit_decrease' false, a target nearer zero is taken
  // at once (a controller that plans its own deceleration).
  double Next(double t_s, double target, bool limit_decrease = true) {
    if (has_last_) {
      const double step = max_rate_ * std::max(0.0, t_s - last_t_);
      const bool decrease = std::abs(target) < std::abs(value_) && target * value_ >= 0.0;
      value_ = (decrease && !limit_decrease) ? target
                                             : value_ + std::clamp(target - value_, -step, step);
    }
    has_last_ = true;
    last_t_ = t_s;
    return value_;
  }
  double value() const { return value_; }

 private:
  double max_rate_;
  double value_ = 0.0;
  double last_t_ = 0.0;
  bool has_last_ = false;
};

// How long a controller keeps commanding rest after its motion before it reports Done: the
// servos' lag, so that the next step (or the measurement) starts from standstill.
inline constexpr double kSettleS = 0.5;

inline const base::Pose2& Select(const ControlInput& input, PoseSource source) {
  return source == PoseSource::kTruth ? input.truth : input.odometry;
}

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CONTROL_CONTROLLER_H_
